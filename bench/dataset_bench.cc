// Benchmarks of the dataset layer: voxelising a 10k-strand × 100-point hairstyle.
//   build/bench/hairgan_dataset_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "hairgan/core/pose.h"
#include "hairgan/core/threads.h"
#include "hairgan/dataset/test_hair.h"
#include "hairgan/dataset/voxelize.h"

namespace hairgan {
namespace {

const HairModel& Hairstyle() {
  static const HairModel hair = testing::SyntheticHairstyle({}, 10000, 100, 3);
  return hair;
}

// Arguments: preset index (0 paper, 1 cpu, 2 tiny), thread count (0 = all cores).
void BM_VoxelizeStrands(benchmark::State& state) {
  const std::string preset = PresetNames()[state.range(0)];
  SetThreadCount(static_cast<int>(state.range(1)));
  const VoxelGrid grid(GetPreset(preset));
  const testing::SyntheticHead head;
  const VoxelMask excluded = testing::SphereMask(grid, head.centre, head.radius);
  const HairModel& hair = Hairstyle();
  VoxelizeStats stats;
  for (auto _ : state) {
    Volume v = VoxelizeStrandsExcluding({}, hair, grid, excluded, &stats);
    benchmark::DoNotOptimize(v.data.data());
  }
  state.SetLabel(preset + " threads=" + std::to_string(ThreadCount()) +
                 " occupied=" + std::to_string(stats.occupied));
}
BENCHMARK(BM_VoxelizeStrands)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ApplyPoseVolume(benchmark::State& state) {
  const std::string preset = PresetNames()[state.range(0)];
  SetThreadCount(0);
  const VoxelGrid grid(GetPreset(preset));
  const Volume v = VoxelizeStrandsExcluding({}, Hairstyle(), grid,
                                            VoxelMask(grid.depth(), grid.height(), grid.width()));
  Pose pose;
  pose.angle_x_deg = 10;
  pose.angle_y_deg = -20;
  pose.angle_z_deg = 5;
  pose.mirror = true;
  for (auto _ : state) {
    Volume u = ApplyPose(pose, v);
    benchmark::DoNotOptimize(u.data.data());
  }
  state.SetLabel(preset);
}
BENCHMARK(BM_ApplyPoseVolume)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hairgan

BENCHMARK_MAIN();
