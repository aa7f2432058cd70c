// PNG encoding of rendered frames, in one of two ways (PngEncoding), as colour type RGB when every
// pixel is opaque (the renderer's frames always are: a quarter fewer bytes to filter and compress), else
// RGBA. Reading PNGs, and the tools' own PNGs, stay with libspng (assets/image.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "assets/image.h"
#include "media/run_deflate.h"

namespace qs::media {

// How a frame is encoded; each name says what it does.
enum class PngEncoding {
  // Single images, where size matters more than a few milliseconds: the filter chosen per row by
  // libpng's heuristic (smallest sum of absolute signed bytes), then libdeflate at level 6.
  kBestFilterLevel6,
  // Frame sequences, where encoding must keep up with the render loop: the PAETH filter on every row,
  // then run-only deflate (media/run_deflate.h); with a PngScratch kept from frame to frame, rows equal
  // to the last frame's reuse their filtered bytes and tokens. Files a few per cent larger.
  kPaethRuns,
};

// Buffers an encoder keeps from one frame to the next (a sequence's worker keeps one): after the
// first frame of a size, encoding allocates no image-sized buffer, and kPaethRuns encodes only the rows
// that differ from the last kPaethRuns frame's (in a sequence the static scene's rows mostly do not), reusing
// the others' filtered bytes and tokens. The file is the same whichever frames came before.
struct PngScratch {
  std::vector<std::uint8_t> rows;               // the filtered rows (the zlib stream's input)
  std::vector<std::uint8_t> cur, prev, filter;  // the row being filtered, the one above, a trial filter's
  std::vector<std::uint8_t> changed;            // per row: filtered anew for this frame
  std::vector<std::uint8_t> last;               // the last kPaethRuns frame's RGBA
  std::uint32_t last_width = 0, last_height = 0;
  std::size_t last_bpp = 0;       // 0: no last frame
  bool remember = true;           // keep `last` (false: one frame only)
  std::vector<std::uint8_t> png;  // the file
  RunDeflater deflater;
};

// The PNG file of `image` (width x height x 4 bytes, both sides >= 1, else std::invalid_argument).
std::vector<std::uint8_t> encode_frame_png(const assets::Image& image,
                                           PngEncoding encoding = PngEncoding::kBestFilterLevel6);
// The same bytes in scratch.png (returned), with scratch's buffers reused.
const std::vector<std::uint8_t>& encode_frame_png(const assets::Image& image, PngEncoding encoding,
                                                  PngScratch& scratch);
// Writes it atomically (base/atomic_file.h, no fsync: frames are regenerable). Throws
// std::runtime_error naming the file.
void save_frame_png(const std::filesystem::path& path, const assets::Image& image,
                    PngEncoding encoding = PngEncoding::kBestFilterLevel6);
void save_frame_png(const std::filesystem::path& path, const assets::Image& image, PngEncoding encoding,
                    PngScratch& scratch);

}  // namespace qs::media
