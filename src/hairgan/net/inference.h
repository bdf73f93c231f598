// Fast inference of the generator on CPU.
//
// FastGeneratorForward computes the same function as `generator->forward(maps)` (to float rounding,
// tested at 1e-4) without autograd, with
//   - the 2D part in channels-last (NHWC) memory format, oneDNN's fast layout for 5×5 convs,
//   - in-place ReLU and residual sums (no extra activations kept alive),
//   - the ϖ + concatenation written straight into one [B, 3, D, H, W] volume,
//   - the 3-channel 3D refinement by the direct convolution of conv3d_direct.h (fused bias, ReLU
//   and
//     residual), instead of libtorch's conv3d.
// Threads: libtorch uses at::get_num_threads(); call at::set_num_threads(hairgan::ThreadCount())
// first (the default on the development machines is 1). The direct 3D convolution uses
// hairgan::ParallelFor (ThreadCount()).
#pragma once

#include <torch/torch.h>

#include "hairgan/core/types.h"
#include "hairgan/net/networks.h"

namespace hairgan::net {

struct FastForwardOptions {
  bool channels_last = true;  // run the 2D convs on NHWC tensors (false: NCHW as given)
  bool direct_conv3d = true;  // 3D refinement by Conv3x3x3Direct (false: libtorch conv3d)
  // Run the 2D part (trunk and heads, > 99 % of the FLOPs) in bfloat16 through libtorch's CPU
  // autocast: oneDNN uses the AVX512-BF16 instructions where the CPU has them (else it emulates
  // them, slowly). Weights are cast per call; the output and the 3D refinement stay float32.
  // Accuracy cost: see bench/net_bench.cc and docs/net.md.
  bool bfloat16 = false;
};

// Inference forward: maps [B, 4, S, S] float32 → volume [B, 3, D, H, W] float32 (contiguous).
torch::Tensor FastGeneratorForward(Generator& generator, const torch::Tensor& maps,
                                   const FastForwardOptions& options = {});

// The two parts, for benchmarks: the 2D part (trunk, heads, ϖ, concatenation):
// [B, 4, S, S] → [B, 3, D, H, W] contiguous float32; and the 3D refinement [B, 3, D, H, W] →
// [B, 3, D, H, W].
torch::Tensor FastGeneratorHeads(Generator& generator, const torch::Tensor& maps,
                                 const FastForwardOptions& options = {});
torch::Tensor FastGeneratorRefine(Generator& generator, const torch::Tensor& volume,
                                  const FastForwardOptions& options = {});

// Maps X (core Maps [C, S, S], e.g. [4, S, S]) as a one-sample batch [1, C, S, S] float32 on the
// CPU: a copy, so the tensor owns its memory and `maps` may go away.
torch::Tensor TensorFromMaps(const Maps& maps);

// One sample of a volume batch as a core Volume: `volumes` [B, 3, D, H, W] (any device, float32),
// sample `index` copied to the CPU.
Volume VolumeFromTensor(const torch::Tensor& volumes, int64_t index = 0);

}  // namespace hairgan::net
