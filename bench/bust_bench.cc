// Benchmarks of the bust layer: signed-distance queries (the collision workload of hairgen), ray
// casts, the 1024² depth map, and building the procedural bust. Run on one thread:
//   build/bench/hairgan_bust_bench --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/random.h"
#include "hairgan/core/threads.h"

namespace hairgan {
namespace {

// Strand-like query points: 100-point polylines falling from scalp roots (coherent in memory).
std::vector<Eigen::Vector3d> StrandPoints(const Bust& bust, int strands) {
  std::vector<Eigen::Vector3d> points;
  Rng rng(1);
  for (const ScalpPoint& root : bust.SampleScalp(strands, 1)) {
    Eigen::Vector3d p = root.position, d = root.normal;
    for (int i = 0; i < 100; ++i) {
      points.push_back(p);
      d = (d + Eigen::Vector3d(0, -0.3, 0) + 0.1 * rng.UnitVector()).normalized();
      p += 0.004 * d;
    }
  }
  return points;
}

void BM_SignedDistanceStrands(benchmark::State& state) {
  SetThreadCount(1);
  const Bust bust = Bust::Procedural();
  const auto points = StrandPoints(bust, 1000);
  for (auto _ : state) {
    double sum = 0;
    for (const auto& p : points) sum += bust.SignedDistance(p);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * points.size());
}
BENCHMARK(BM_SignedDistanceStrands)->Unit(benchmark::kMillisecond);

void BM_SignedDistanceRandom(benchmark::State& state) {
  SetThreadCount(1);
  const Bust bust = Bust::Procedural();
  Rng rng(2);
  std::vector<Eigen::Vector3d> points(100000);
  for (auto& p : points)
    p = Eigen::Vector3d(rng.Uniform(-0.3, 0.3), rng.Uniform(1.4, 1.95), rng.Uniform(-0.15, 0.2));
  for (auto _ : state) {
    double sum = 0;
    for (const auto& p : points) sum += bust.SignedDistance(p);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * points.size());
}
BENCHMARK(BM_SignedDistanceRandom)->Unit(benchmark::kMillisecond);

void BM_PushOutsideStrands(benchmark::State& state) {
  SetThreadCount(1);
  const Bust bust = Bust::Procedural();
  const auto points = StrandPoints(bust, 1000);
  for (auto _ : state) {
    double sum = 0;
    for (const auto& p : points) sum += bust.PushOutside(p, 0.002).y();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * points.size());
}
BENCHMARK(BM_PushOutsideStrands)->Unit(benchmark::kMillisecond);

void BM_DepthMap1024(benchmark::State& state) {
  SetThreadCount(static_cast<int>(state.range(0)));
  const Bust bust = Bust::Procedural();
  for (auto _ : state) benchmark::DoNotOptimize(BustDepthMap(bust, 1024));
}
BENCHMARK(BM_DepthMap1024)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_BuildProcedural(benchmark::State& state) {
  SetThreadCount(1);
  int k = 0;
  for (auto _ : state) {
    BustOptions o;
    o.head_top_y += 1e-6 * ++k;  // a new option set each time: no cache hit
    benchmark::DoNotOptimize(Bust::Procedural(o));
  }
}
BENCHMARK(BM_BuildProcedural)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace hairgan

BENCHMARK_MAIN();
