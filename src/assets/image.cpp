#include "assets/image.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include <spng.h>

#include "assets/mesh.h"
#include "base/atomic_file.h"
#include "base/read_file.h"

namespace qs::assets {
namespace {

struct CtxDeleter {
  void operator()(spng_ctx* c) const { spng_ctx_free(c); }
};
using Ctx = std::unique_ptr<spng_ctx, CtxDeleter>;

constexpr std::uint32_t kMaxSide = 16384;
constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t(256) << 20;  // 64 megapixels of RGBA8
constexpr std::uintmax_t kMaxPngFileBytes = std::uintmax_t(256) << 20;
// Deflate never expands more than 1032:1 (258-byte matches coded in about 2 bits).
constexpr std::uint64_t kMaxDeflateRatio = 1032;

std::uint64_t bits_per_pixel(const spng_ihdr& h) {
  const std::uint64_t channels = h.color_type == SPNG_COLOR_TYPE_TRUECOLOR         ? 3
                                 : h.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ? 2
                                 : h.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ? 4
                                                                                   : 1;
  return channels * h.bit_depth;
}

// What the header promises, checked before the pixel buffer is allocated: the size limit, and that
// the file's bytes can hold the compressed rows at all (a 69-byte file that claims 16384x16384 is a
// lie, caught here instead of after a 1 GiB allocation).
void check_header(const spng_ihdr& h, std::size_t file_bytes, const std::string& name) {
  const std::string dims = std::to_string(h.width) + "x" + std::to_string(h.height);
  if (std::uint64_t(h.width) * h.height * 4 > kMaxDecodedBytes)
    throw LoadError(name + ": " + dims + " is larger than the 64-megapixel limit");
  const std::uint64_t min_raw = std::uint64_t(h.width) * h.height * bits_per_pixel(h) / 8;
  if (min_raw > std::uint64_t(file_bytes) * kMaxDeflateRatio)
    throw LoadError(name + ": header claims " + dims + ", more than the file's " +
                    std::to_string(file_bytes) + " bytes can hold (truncated or corrupt PNG)");
}

}  // namespace

Image decode_png(std::string_view bytes, const std::string& name) {
  Ctx ctx(spng_ctx_new(0));
  if (!ctx) throw LoadError(name + ": out of memory");
  spng_set_image_limits(ctx.get(), kMaxSide, kMaxSide);
  spng_set_chunk_limits(ctx.get(), 1u << 24, 1u << 26);
  int err = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
  spng_ihdr ihdr{};
  if (!err) err = spng_get_ihdr(ctx.get(), &ihdr);
  if (err) throw LoadError(name + ": not a readable PNG (" + spng_strerror(err) + ")");
  check_header(ihdr, bytes.size(), name);
  std::size_t size = 0;
  err = spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size);
  if (err) throw LoadError(name + ": " + spng_strerror(err));
  Image img;
  img.width = ihdr.width;
  img.height = ihdr.height;
  img.rgba.resize(size);
  err = spng_decode_image(ctx.get(), img.rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
  if (err) throw LoadError(name + ": corrupt PNG data (" + spng_strerror(err) + ")");
  return img;
}

Image load_png(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::string error;
  const std::optional<std::string> bytes = base::read_regular_file(path, kMaxPngFileBytes, error);
  if (!bytes) throw LoadError(name + ": " + error);
  return decode_png(*bytes, name);
}

std::vector<std::uint8_t> encode_png(const Image& image, PngEffort effort) {
  if (image.rgba.size() != std::size_t(image.width) * image.height * 4)
    throw std::invalid_argument("encode_png: pixel buffer does not match width x height x 4");
  Ctx ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) throw std::runtime_error("encode_png: out of memory");
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (effort == PngEffort::Fast) {
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1);
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
  }
  spng_ihdr ihdr{};
  ihdr.width = image.width;
  ihdr.height = image.height;
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  int err = spng_set_ihdr(ctx.get(), &ihdr);
  if (!err)
    err = spng_encode_image(ctx.get(), image.rgba.data(), image.rgba.size(), SPNG_FMT_PNG,
                            SPNG_ENCODE_FINALIZE);
  if (err) throw std::runtime_error(std::string("encode_png: ") + spng_strerror(err));
  std::size_t len = 0;
  void* buf = spng_get_png_buffer(ctx.get(), &len, &err);
  if (!buf || err) throw std::runtime_error(std::string("encode_png: ") + spng_strerror(err));
  std::vector<std::uint8_t> out(static_cast<std::uint8_t*>(buf), static_cast<std::uint8_t*>(buf) + len);
  std::free(buf);
  return out;
}

void save_png(const std::filesystem::path& path, const Image& image, PngEffort effort) {
  const std::vector<std::uint8_t> png = encode_png(image, effort);
  // PNGs are regenerable outputs (frames, screenshots): no fsync, so sequences keep their throughput.
  base::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()),
                              base::Sync::Fast);
}

}  // namespace qs::assets
