#include "hairgan/net/conv3d_direct.h"

#include <algorithm>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan::net {
namespace {

// acc[x] += w0·row[x−1] + w1·row[x] + w2·row[x+1] for x in [0, n), zero outside the row. Cloned for
// AVX-512 / AVX2 / baseline and picked at load time, so the binary stays portable.
__attribute__((target_clones("avx512f", "avx2", "default"))) void AccumulateRow(
    float* __restrict acc, const float* __restrict row, int n, float w0, float w1, float w2) {
  if (n == 1) {
    acc[0] += w1 * row[0];
    return;
  }
  acc[0] += w1 * row[0] + w2 * row[1];
  for (int x = 1; x < n - 1; ++x) acc[x] += w0 * row[x - 1] + w1 * row[x] + w2 * row[x + 1];
  acc[n - 1] += w0 * row[n - 2] + w1 * row[n - 1];
}

}  // namespace

void Conv3x3x3Direct(const Conv3dShape& s, const float* in, const float* weight, const float* bias,
                     bool relu, const float* residual, float* out) {
  CheckArgument(
      s.in_channels > 0 && s.out_channels > 0 && s.depth > 0 && s.height > 0 && s.width > 0,
      "Conv3x3x3Direct: all sizes must be positive");
  const int D = s.depth, H = s.height, W = s.width;
  const int64_t row_stride = W, slice_stride = int64_t{H} * W, channel_stride = D * slice_stride;
  ParallelFor(0, D, [&](int64_t d) {
    std::vector<float> acc(static_cast<size_t>(s.out_channels) * W);
    for (int h = 0; h < H; ++h) {
      for (int o = 0; o < s.out_channels; ++o)
        std::fill(acc.begin() + int64_t{o} * W, acc.begin() + int64_t{o + 1} * W, bias[o]);
      for (int i = 0; i < s.in_channels; ++i) {
        for (int a = 0; a < 3; ++a) {
          const int64_t dd = d + a - 1;
          if (dd < 0 || dd >= D) continue;
          for (int b = 0; b < 3; ++b) {
            const int hh = h + b - 1;
            if (hh < 0 || hh >= H) continue;
            const float* row = in + i * channel_stride + dd * slice_stride + hh * row_stride;
            for (int o = 0; o < s.out_channels; ++o) {
              const float* w = weight + ((int64_t{o} * s.in_channels + i) * 27 + a * 9 + b * 3);
              AccumulateRow(acc.data() + int64_t{o} * W, row, W, w[0], w[1], w[2]);
            }
          }
        }
      }
      for (int o = 0; o < s.out_channels; ++o) {
        const int64_t offset = o * channel_stride + d * slice_stride + h * row_stride;
        const float* a = acc.data() + int64_t{o} * W;
        float* dst = out + offset;
        const float* res = residual ? residual + offset : nullptr;
        for (int x = 0; x < W; ++x) {
          float v = relu ? std::max(a[x], 0.0f) : a[x];
          dst[x] = res ? v + res[x] : v;
        }
      }
    }
  });
}

}  // namespace hairgan::net
