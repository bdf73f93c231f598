// Render layer benchmark: 10,000 strands × 100 points (a synthetic bob), S = 512 and 1024, on 1 and
// 2 threads. Run: build/bench/hairgan_render_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "hairgan/core/threads.h"
#include "hairgan/render/render.h"
#include "hairgan/render/render_test_util.h"

namespace {

const hairgan::HairModel& Hairdo() {
  static const hairgan::HairModel hair = hairgan::render_testing::SyntheticHairdo(10000, 100, 1);
  return hair;
}

// Args: image size S, thread count.
void BM_RenderStrands(benchmark::State& state) {
  const hairgan::HairModel& hair = Hairdo();
  hairgan::RenderOptions options;
  options.size = static_cast<int>(state.range(0));
  hairgan::SetThreadCount(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    hairgan::RenderResult r = hairgan::RenderStrands(options, hair);
    benchmark::DoNotOptimize(r.color.pixels.data());
  }
  state.counters["strands"] = static_cast<double>(hair.strands.size());
}
BENCHMARK(BM_RenderStrands)
    ->ArgNames({"S", "threads"})
    ->Args({512, 1})
    ->Args({512, 2})
    ->Args({1024, 1})
    ->Args({1024, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Baseline for ratios on a noisy machine: allocating and filling the five output images of size S
// (what any renderer returning these outputs must at least do).
void BM_BaselineAllocateOutputs(benchmark::State& state) {
  const int s = static_cast<int>(state.range(0));
  for (auto _ : state) {
    hairgan::RenderResult r;
    r.color = hairgan::Image(s, s, 3);
    r.mask = hairgan::Image(s, s, 1);
    r.direction = hairgan::Image(s, s, 2);
    r.depth = hairgan::Image(s, s, 1);
    r.bust_mask = hairgan::Image(s, s, 1);
    benchmark::DoNotOptimize(r.color.pixels.data());
  }
}
BENCHMARK(BM_BaselineAllocateOutputs)
    ->ArgNames({"S"})
    ->Arg(512)
    ->Arg(1024)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
