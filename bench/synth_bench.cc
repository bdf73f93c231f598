// Synthesis time from a paper-preset volume: `hairgan_synth_bench` (Google Benchmark).
// The volume is the voxelised synthetic hairstyle of the synth tests (6000 draping strands,
// 15–35 cm), so the benchmark needs no data files.
#include <benchmark/benchmark.h>

#include "hairgan/synth/synth_test_util.h"
#include "hairgan/synth/synthesize.h"

namespace hairgan {
namespace {

const Volume& PaperVolume() {
  static const Volume volume = [] {
    const Bust bust = Bust::Procedural();
    return synth_test::VoxelizeForTest(
        synth_test::SyntheticHairstyle(bust, 6000, 0.15, 0.35, 0.01, 3), GetPreset("paper"));
  }();
  return volume;
}

void BM_SynthesizePaperVolume(benchmark::State& state) {
  const Bust bust = Bust::Procedural();
  const Volume& volume = PaperVolume();
  SynthesisOptions options;
  options.growth.strand_count = static_cast<int>(state.range(0));
  options.growth.points_per_strand = 100;
  size_t strands = 0;
  for (auto _ : state) {
    const SynthesisResult result = SynthesizeHair(options, volume, bust);
    strands = result.hair.strands.size();
    benchmark::DoNotOptimize(strands);
  }
  state.counters["strands"] = static_cast<double>(strands);
}
BENCHMARK(BM_SynthesizePaperVolume)
    ->Arg(10000)
    ->Arg(30000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace hairgan

BENCHMARK_MAIN();
