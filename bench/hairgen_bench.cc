// Hairstyle generation speed at the default size (10,000 strands × 100 points).
// Run: build/bench/hairgan_hairgen_bench --benchmark_repetitions=3
// Reports seconds per hairstyle per family; hairstyles/minute = 60 / time.
#include <benchmark/benchmark.h>

#include "hairgan/hairgen/generate_hairstyle.h"

namespace {

void BM_GenerateHairstyle(benchmark::State& state) {
  const hairgan::Bust bust = hairgan::Bust::Procedural();
  hairgan::Rng rng(7);
  const auto family = static_cast<hairgan::Family>(state.range(0));
  hairgan::HairstyleParams params = hairgan::RandomHairstyleParams(family, rng);
  params.strand_count = 10000;
  params.points_per_strand = 100;
  for (auto _ : state) {
    hairgan::HairModel model = hairgan::GenerateHairstyle(params, bust);
    benchmark::DoNotOptimize(model.strands.data());
  }
  state.SetLabel(hairgan::FamilyName(family));
  state.counters["hairstyles_per_min"] =
      benchmark::Counter(60.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GenerateHairstyle)
    ->DenseRange(0, hairgan::kFamilyCount - 1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
