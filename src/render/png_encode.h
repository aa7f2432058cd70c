// PNG encoding of rendered frames with libdeflate (faster than zlib at the same or better size) or,
// for sequences, run-only deflate (render/run_deflate.h), as
// colour type RGB when every pixel is opaque (the renderer's frames always are: a quarter fewer bytes to
// filter and compress), else RGBA. Reading PNGs stays with libspng (assets/image.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "assets/image.h"
#include "render/run_deflate.h"

namespace qs::render {

// Buffers an encoder keeps from one frame to the next (a sequence's worker keeps one): after the
// first frame of a size, encoding allocates no image-sized buffer, and Fast encodes only the rows that
// differ from the last Fast frame's (in a sequence the static scene's rows mostly do not), reusing the
// others' filtered bytes and tokens. The file is the same whichever frames came before.
struct PngScratch {
  std::vector<std::uint8_t> rows;               // the filtered rows (the zlib stream's input)
  std::vector<std::uint8_t> cur, prev, filter;  // the row being filtered, the one above, a trial filter's
  std::vector<std::uint8_t> changed;            // per row: filtered anew for this frame
  std::vector<std::uint8_t> last;               // the last Fast frame's RGBA
  std::uint32_t last_width = 0, last_height = 0;
  std::size_t last_bpp = 0;       // 0: no last frame
  bool remember = true;           // keep `last` (false: one frame only)
  std::vector<std::uint8_t> png;  // the file
  RunDeflater deflater;
};

// Fast: the PAETH filter and run-only deflate (frame sequences, where encoding must keep up with the
// render loop). Small: a filter chosen per row and libdeflate level 6 (single images).
std::vector<std::uint8_t> encode_frame_png(const assets::Image& image,
                                           assets::PngEffort effort = assets::PngEffort::Small);
// The same bytes in scratch.png (returned), with scratch's buffers reused.
const std::vector<std::uint8_t>& encode_frame_png(const assets::Image& image, assets::PngEffort effort,
                                                  PngScratch& scratch);
// Writes it atomically (base/atomic_file.h, no fsync: frames are regenerable). Throws
// std::runtime_error naming the file.
void save_frame_png(const std::filesystem::path& path, const assets::Image& image,
                    assets::PngEffort effort = assets::PngEffort::Small);
void save_frame_png(const std::filesystem::path& path, const assets::Image& image, assets::PngEffort effort,
                    PngScratch& scratch);

}  // namespace qs::render
