// Benchmarks of the orientation estimator (orient/orientation.h).
//
//   build/bench/hairgan_orient_bench --benchmark_filter=. (median of 5 repetitions, wall time)
//
// BM_EstimateOrientation/S/iterations: the whole estimator (DoG, DFT Gabor bank of 32 orientations,
// argmax, confidence) on an S×S synthetic strand picture, on ThreadCount() threads.
// BM_Filter2DBank/S/iterations: the baseline of DESIGN.md §8: 32 cv::filter2D calls of 17×17 per
// iteration, parallel over orientations, filtering only (no argmax/confidence), for comparison.
// BM_EstimateOrientationMasked: see below.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "hairgan/core/random.h"
#include "hairgan/core/threads.h"
#include "hairgan/orient/orientation.h"

namespace {

std::vector<float> StrandPicture(int size) {
  hairgan::Rng rng(1);
  std::vector<float> grey(static_cast<size_t>(size) * size);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const double r = std::hypot(u - 0.45 * size, v - 0.55 * size);
      grey[static_cast<size_t>(v) * size + u] =
          static_cast<float>(0.5 + 0.4 * std::cos(r * 1.4) + 0.05 * rng.Normal());
    }
  }
  return grey;
}

void BM_EstimateOrientation(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  hairgan::OrientOptions options;
  options.iterations = static_cast<int>(state.range(1));
  const std::vector<float> grey = StrandPicture(size);
  for (auto _ : state) {
    hairgan::OrientationField field = hairgan::EstimateOrientation(options, size, size, grey);
    benchmark::DoNotOptimize(field.angle.data());
  }
  state.counters["threads"] = hairgan::ThreadCount();
}

// A portrait-like hair mask: an arc around the face, (0.14 .. 0.26)·S from (0.5, 0.42)·S, above
// 0.55·S — about 9 % of the image, like the automatic mask of examples/astronaut.png (7 %).
std::vector<uint8_t> HairArcMask(int size) {
  std::vector<uint8_t> mask(static_cast<size_t>(size) * size, 0);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      const double r = std::hypot(u - 0.5 * size, v - 0.42 * size) / size;
      mask[static_cast<size_t>(v) * size + u] = r > 0.14 && r < 0.26 && v < 0.55 * size;
    }
  return mask;
}

// BM_EstimateOrientationMasked/S/iterations/restrict/quadrature: with the hair-arc mask; restrict =
// 0 computes every tile (the baseline), 1 skips the tiles far from the mask
// (OrientOptions::restrict_to_mask); quadrature = 1 uses the even + odd energy (with 1 iteration,
// as recommended, against the default's 3).
void BM_EstimateOrientationMasked(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  hairgan::OrientOptions options;
  options.iterations = static_cast<int>(state.range(1));
  options.restrict_to_mask = state.range(2) != 0;
  options.quadrature = state.range(3) != 0;
  const std::vector<float> grey = StrandPicture(size);
  const std::vector<uint8_t> mask = HairArcMask(size);
  for (auto _ : state) {
    hairgan::OrientationField field = hairgan::EstimateOrientation(options, size, size, grey, mask);
    benchmark::DoNotOptimize(field.angle.data());
  }
  int64_t hair = 0;
  for (uint8_t m : mask) hair += m;
  state.counters["mask_percent"] = 100.0 * hair / mask.size();
  state.counters["threads"] = hairgan::ThreadCount();
}

void BM_Filter2DBank(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const int iterations = static_cast<int>(state.range(1));
  hairgan::OrientOptions options;
  std::vector<cv::Mat> kernels;
  for (int i = 0; i < options.orientations; ++i) {
    const std::vector<float> taps =
        hairgan::GaborKernel(options, 3.14159265358979 * i / options.orientations);
    kernels.push_back(cv::Mat(options.kernel_size, options.kernel_size, CV_32F).clone());
    std::copy(taps.begin(), taps.end(), kernels.back().ptr<float>());
  }
  std::vector<float> grey = StrandPicture(size);
  const cv::Mat input(size, size, CV_32F, grey.data());
  std::vector<cv::Mat> out(kernels.size());
  for (auto _ : state) {
    for (int it = 0; it < iterations; ++it) {
      hairgan::ParallelFor(0, static_cast<int64_t>(kernels.size()),
                           [&](int64_t i) { cv::filter2D(input, out[i], CV_32F, kernels[i]); });
    }
    benchmark::DoNotOptimize(out[0].data);
  }
}

void Sizes(benchmark::internal::Benchmark* b) {
  b->Args({512, 3})->Args({1024, 3})->Args({1024, 1});
  b->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime()->MeasureProcessCPUTime();
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_EstimateOrientation)->Apply(Sizes);
BENCHMARK(BM_Filter2DBank)->Apply(Sizes);
BENCHMARK(BM_EstimateOrientationMasked)
    ->Args({1024, 3, 0, 0})
    ->Args({1024, 3, 1, 0})
    ->Args({1024, 1, 1, 1})
    ->Args({512, 3, 0, 0})
    ->Args({512, 3, 1, 0})
    ->Args({512, 1, 1, 1})
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
