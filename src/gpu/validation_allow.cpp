#include "gpu/validation_allow.h"

namespace qs::gpu {

const AllowedMessage* find_allowed(std::string_view message_id, bool memory_priority) {
  for (const AllowedMessage& m : kAllowedMessages) {
    const bool ends =
        message_id.size() >= m.id.size() && message_id.substr(message_id.size() - m.id.size()) == m.id;
    if (!ends) continue;
    if (m.when == AllowWhen::kNoMemoryPriority && memory_priority) return nullptr;
    return &m;
  }
  return nullptr;
}

std::size_t allowed_index(const AllowedMessage& m) {
  return static_cast<std::size_t>(&m - kAllowedMessages.data());
}

}  // namespace qs::gpu
