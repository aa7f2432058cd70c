// The PNG encoder's deflate for sequences (run-only deflate, media/run_deflate.h, what
// PngEncoding::kPaethRuns runs) side by side with the baseline it replaced, libdeflate at level 1 (its
// fastest), on the same bytes: the PAETH-filtered rows of reviewed golden frames (real lavapipe renders
// of the demo: t2, the skull far away, and t6, close, at 400x300; t7_compare, the six-cell compare grid
// at 480x360), built by media::encode_frame_png exactly as for a sequence's frame. Every row is
// compressed anew in each iteration (the encoder's reuse of unchanged rows would only favour run-only
// deflate further). Counters: the zlib stream's size in bytes (out_bytes) next to the input (in_bytes).
// QS_MEDIA_BENCH_PNG=FILE adds one more frame as case 3 (e.g. an 800x600 `quatskull render` output, the
// size a default sequence writes).
//
//   build/bench/media_bench --benchmark_repetitions=5 --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <libdeflate.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "assets/image.h"
#include "media/png_encode.h"
#include "media/run_deflate.h"

namespace {

const char* const kFrames[] = {"t2", "t6", "t7_compare", "QS_MEDIA_BENCH_PNG"};
constexpr int kGoldenFrames = 3;

const char* extra_png() {
  return std::getenv("QS_MEDIA_BENCH_PNG");
}

struct Rows {
  std::vector<std::uint8_t> bytes;  // per row a filter byte and the filtered pixels (RGB)
  std::size_t row_bytes = 0, rows = 0;
};

Rows paeth_rows(const std::string& path) {
  const qs::assets::Image image = qs::assets::load_png(path);
  qs::media::PngScratch scratch;
  scratch.remember = false;
  qs::media::encode_frame_png(image, qs::media::PngEncoding::kPaethRuns, scratch);
  return {scratch.rows, scratch.rows.size() / image.height, image.height};
}

const Rows& frame_rows(std::int64_t i) {
  static const std::vector<Rows> rows = [] {
    std::vector<Rows> v;
    for (int i = 0; i < kGoldenFrames; ++i)
      v.push_back(paeth_rows(std::string(QS_BENCH_FRAME_DIR "/") + kFrames[i] + ".png"));
    if (extra_png()) v.push_back(paeth_rows(extra_png()));
    return v;
  }();
  return rows[static_cast<std::size_t>(i)];
}

// Both streams must inflate (libdeflate's decoder) to the very rows: a benchmark of a wrong encoder
// would measure nothing.
bool inflates_to(const std::vector<std::uint8_t>& z, const Rows& r) {
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  std::vector<std::uint8_t> back(r.bytes.size());
  std::size_t n = 0;
  const libdeflate_result res =
      libdeflate_zlib_decompress(d, z.data(), z.size(), back.data(), back.size(), &n);
  libdeflate_free_decompressor(d);
  return res == LIBDEFLATE_SUCCESS && n == r.bytes.size() && back == r.bytes;
}

void report(benchmark::State& state, const Rows& r, const std::vector<std::uint8_t>& z) {
  if (!inflates_to(z, r)) state.SkipWithError("the stream does not inflate to the rows");
  state.SetLabel(kFrames[state.range(0)]);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * r.bytes.size()));
  state.counters["in_bytes"] = static_cast<double>(r.bytes.size());
  state.counters["out_bytes"] = static_cast<double>(z.size());
}

// What a sequence's PNG worker runs: one RunDeflater kept from frame to frame, every row scanned.
void BM_RunOnlyDeflate(benchmark::State& state) {
  const Rows& r = frame_rows(state.range(0));
  qs::media::RunDeflater deflater;
  const std::vector<std::uint8_t> changed(r.rows, 1);
  std::vector<std::uint8_t> z;
  for (auto _ : state) {
    z.clear();
    deflater.append_zlib(r.bytes.data(), r.row_bytes, r.rows, changed, z);
    benchmark::DoNotOptimize(z.data());
  }
  report(state, r, z);
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// The baseline: libdeflate's zlib stream at level 1, its compressor allocated once.
void BM_Libdeflate1(benchmark::State& state) {
  const Rows& r = frame_rows(state.range(0));
  const std::unique_ptr<libdeflate_compressor, CompressorDeleter> c(libdeflate_alloc_compressor(1));
  std::vector<std::uint8_t> z(libdeflate_zlib_compress_bound(c.get(), r.bytes.size()));
  std::size_t size = 0;
  for (auto _ : state) {
    size = libdeflate_zlib_compress(c.get(), r.bytes.data(), r.bytes.size(), z.data(), z.size());
    benchmark::DoNotOptimize(z.data());
  }
  z.resize(size);
  report(state, r, z);
}

}  // namespace

int main(int argc, char** argv) {
  const int last = extra_png() ? kGoldenFrames : kGoldenFrames - 1;
  benchmark::RegisterBenchmark("BM_RunOnlyDeflate", BM_RunOnlyDeflate)
      ->DenseRange(0, last)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Libdeflate1", BM_Libdeflate1)
      ->DenseRange(0, last)
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
