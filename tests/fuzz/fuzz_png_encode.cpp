// The frame PNG encoder (media/png_encode.h, with run-only deflate for sequences): any pixels, any
// size from the input, both efforts, decode back (through libspng, the project's reader) to exactly
// the pixels, alone and in a sequence through one PngScratch (the same file as alone); and run-only
// deflate of the raw input inflates (libdeflate) to the input.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <libdeflate.h>

#include "assets/image.h"
#include "fuzz_util.h"
#include "media/png_encode.h"
#include "media/run_deflate.h"

namespace {

void check_run_deflate(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> z = qs::media::zlib_compress_runs(data, size);
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  qs::fuzz::require(d != nullptr);
  std::vector<std::uint8_t> back(size);
  std::size_t n = 0;
  const libdeflate_result r = libdeflate_zlib_decompress(d, z.data(), z.size(), back.data(), size, &n);
  libdeflate_free_decompressor(d);
  qs::fuzz::require(r == LIBDEFLATE_SUCCESS && n == size);
  for (std::size_t i = 0; i < size; ++i) qs::fuzz::require(back[i] == data[i]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check_run_deflate(data, size);
  if (size < 2) return 0;
  // First byte: width 1-64 and whether alpha is kept (opaque images are written as RGB); the rest, as
  // many whole rows of RGBA as there are.
  const std::uint32_t width = 1u + (data[0] & 63u);
  const bool opaque = (data[0] & 64u) != 0;
  const std::uint32_t height = static_cast<std::uint32_t>((size - 1) / (std::size_t(width) * 4));
  if (height == 0) return 0;
  qs::assets::Image img{width, height,
                        std::vector<std::uint8_t>(data + 1, data + 1 + std::size_t(width) * height * 4)};
  if (opaque)
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  const auto check = [](const std::vector<std::uint8_t>& png, const qs::assets::Image& expected) {
    const qs::assets::Image back =
        qs::assets::decode_png(qs::fuzz::bytes(png.data(), png.size()), "fuzz.png");
    qs::fuzz::require(back.width == expected.width && back.height == expected.height &&
                      back.rgba == expected.rgba);
  };
  for (const auto effort : {qs::media::PngEncoding::kPaethRuns, qs::media::PngEncoding::kBestFilterLevel6})
    check(qs::media::encode_frame_png(img, effort), img);
  // A sequence through one scratch (the capture worker's path, which re-encodes only changed rows):
  // the image, then the same with its rows rotated by one (every row whose bytes differ changes).
  qs::assets::Image next = img;
  const std::size_t stride = std::size_t(width) * 4;
  std::rotate(next.rgba.begin(), next.rgba.begin() + static_cast<std::ptrdiff_t>(stride), next.rgba.end());
  qs::media::PngScratch scratch;
  for (const qs::assets::Image* frame : {&img, &next, &img}) {
    const std::vector<std::uint8_t>& png =
        qs::media::encode_frame_png(*frame, qs::media::PngEncoding::kPaethRuns, scratch);
    check(png, *frame);
    qs::fuzz::require(png == qs::media::encode_frame_png(*frame, qs::media::PngEncoding::kPaethRuns));
  }
  return 0;
}
