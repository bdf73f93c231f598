// Direct 3×3×3 convolution for few channels (the generator's 3-channel 3D refinement, DESIGN §5).
//
// libtorch's conv3d runs a 3→3-channel convolution at 96×128×128 near 3 GFLOP/s (it is built for
// wide layers); this loop nest computes the same function, vectorised along W and parallel over
// depth slices (hairgan::ParallelFor), with the bias, ReLU and a residual add fused. No torch here.
//
// Semantics (same as torch conv3d, stride 1, zero padding 1, cross-correlation):
//   out[o, d, h, w] = act( bias[o] + Σ_{i, a, b, c} weight[o, i, a, b, c] · in[i, d+a−1, h+b−1,
//   w+c−1] )
//                     + residual[o, d, h, w]        (when `residual` is not null)
// with in[...] = 0 outside the volume, act = ReLU when `relu` else identity.
// Layouts (contiguous, row-major):  in [Cin, D, H, W];  weight [Cout, Cin, 3, 3, 3];  bias [Cout];
// residual and out [Cout, D, H, W]. `out` must not alias `in` (it may alias `residual`).
#pragma once

namespace hairgan::net {

struct Conv3dShape {
  int in_channels = 0;   // Cin ≥ 1
  int out_channels = 0;  // Cout ≥ 1
  int depth = 0;         // D ≥ 1
  int height = 0;        // H ≥ 1
  int width = 0;         // W ≥ 1
};

// Computes one sample; see the header comment. Throws InvalidArgument on a non-positive size.
void Conv3x3x3Direct(const Conv3dShape& shape, const float* in, const float* weight,
                     const float* bias, bool relu, const float* residual, float* out);

}  // namespace hairgan::net
