#include "assets/image.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

#include <spng.h>

#include "assets/mesh.h"
#include "base/atomic_file.h"

namespace qs::assets {
namespace {

struct CtxDeleter {
  void operator()(spng_ctx* c) const { spng_ctx_free(c); }
};
using Ctx = std::unique_ptr<spng_ctx, CtxDeleter>;

constexpr std::uint32_t kMaxSide = 16384;

}  // namespace

Image load_png(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(name + ": cannot open file");
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  Ctx ctx(spng_ctx_new(0));
  if (!ctx) throw LoadError(name + ": out of memory");
  spng_set_image_limits(ctx.get(), kMaxSide, kMaxSide);
  spng_set_chunk_limits(ctx.get(), 1u << 24, 1u << 26);
  int err = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
  spng_ihdr ihdr{};
  if (!err) err = spng_get_ihdr(ctx.get(), &ihdr);
  if (err) throw LoadError(name + ": not a readable PNG (" + spng_strerror(err) + ")");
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
