// The best-practices allow-list: the validation messages that remain by design, each with why. Any
// other warning or error under --validate (or --validate=best-practices) fails the command. Entries
// match the end of the layer's message id, so both the 1.3.239 layer's "UNASSIGNED-BestPractices-..."
// and newer layers' "BestPractices-..." ids are recognised.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace qs::gpu {

// When an entry applies.
enum class AllowWhen {
  kAlways,
  kNoMemoryPriority,  // only on a device without VK_EXT_memory_priority (lavapipe)
};

struct AllowedMessage {
  std::string_view id;  // the end of pMessageIdName
  AllowWhen when;
  std::string_view why;
};

inline constexpr std::array kAllowedMessages = {
    AllowedMessage{"BestPractices-vkCreateInstance-specialuse-extension-debugging", AllowWhen::kAlways,
                   "VK_EXT_debug_utils is what reports these messages: it is enabled only under --validate"},
    AllowedMessage{"BestPractices-vkCreateSampler-anisotropy", AllowWhen::kAlways,
                   "[Arm] the anisotropic x8 sampler is the picture (Luna's diffuse-map sampler); 1x1 "
                   "textures already use the trilinear one"},
    AllowedMessage{"BestPractices-AllocateMemory-SetPriority", AllowWhen::kNoMemoryPriority,
                   "[NVIDIA] the device has no VK_EXT_memory_priority, so a block cannot carry a priority; "
                   "where it has it (NVIDIA) every block does and the message does not occur"},
    AllowedMessage{"BestPractices-vkCreateImage-non-transient-ms-image", AllowWhen::kAlways,
                   "[Arm] [IMG] with the static-layer cache the multisampled colour and depth are copied "
                   "into each frame (and the cache's own are copied from), so they cannot be transient; "
                   "--no-static-cache makes them transient"},
    AllowedMessage{"BestPractices-ClearAttachment-FastClearValues", AllowWhen::kAlways,
                   "[AMD] the compare grid clears each cell to the scene's background (the book's "
                   "LightSteelBlue), which is the picture, not one of the fast-clear colours"},
    AllowedMessage{"BestPractices-Pipeline-SortAndBind", AllowWhen::kAlways,
                   "[AMD] [NVIDIA] the layer's frame ends only at vkQueuePresentKHR: an offscreen render of "
                   "N frames is one frame to it, so each later frame's one bind (Renderer::bind_scene, once "
                   "per command buffer) counts as a rebind; a one-frame render has none"},
};

// The entry that allows `message_id` on a device with (or without) memory priority, or nullptr.
const AllowedMessage* find_allowed(std::string_view message_id, bool memory_priority);
// Its index in kAllowedMessages (for per-entry counts).
std::size_t allowed_index(const AllowedMessage& m);

}  // namespace qs::gpu
