// Keyframes JSON parsing on the large and hostile inputs of tests/io/keyframes_limits_test.cpp, which
// check what they return; how long they take is measured here, not asserted there.
//
//   build/bench/io_bench --benchmark_counters_tabular=true
//
// Each case parses text already in memory (parse_keyframes, the step load_keyframes runs after
// reading the file), so the figure is the reader's and the validator's, not the disk's; bytes_per_second
// counts the whole input, read or not.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "io/keyframes_json.h"

namespace {

void parse(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    qs::io::LoadResult r = qs::io::parse_keyframes(text, "bench.json");
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

// Refused at the 65th level (the reader's depth limit); the brackets after it are never read.
void open_brackets_100000(benchmark::State& state) {
  parse(state, "{\"a\":" + std::string(100000, '['));
}

// 10 MiB of whitespace and then nothing: an error positioned at line 1, column 10 485 761.
void spaces_10mib(benchmark::State& state) {
  parse(state, std::string(10u << 20, ' '));
}

// A valid clip of 3000 keys, every one with translation, scale and an axis-angle rotation.
void keys_3000(benchmark::State& state) {
  std::string text = "{\"version\": 1, \"loop\": false, \"keyframes\": [\n";
  for (int i = 0; i < 3000; ++i)
    text += (i ? ",\n" : "") + std::string("{\"time\": ") + std::to_string(i) +
            ", \"translation\": [1, 2, 3], \"scale\": [1, 2, 3], \"rotation\": {\"axis\": [1, 1, 0], "
            "\"degrees\": " +
            std::to_string(i % 360) + "}}";
  text += "\n]}\n";
  parse(state, text);
}

}  // namespace

BENCHMARK(open_brackets_100000);
BENCHMARK(spaces_10mib)->Unit(benchmark::kMillisecond);
BENCHMARK(keys_3000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
