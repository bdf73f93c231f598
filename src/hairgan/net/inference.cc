#include "hairgan/net/inference.h"

#include <ATen/autocast_mode.h>

#include <cstring>

#include "hairgan/core/errors.h"
#include "hairgan/net/conv3d_direct.h"

namespace hairgan::net {
namespace {

torch::Tensor RunConv(ConvBlock& block, const torch::Tensor& x) {
  torch::Tensor y = block->conv2->forward(x);
  switch (block->activation) {
    case Activation::kRelu:
      y.relu_();
      break;
    case Activation::kLeakyRelu:
      y = torch::leaky_relu_(y, 0.2);
      break;
    case Activation::kNone:
      break;
  }
  return y;
}

// a + [b, c] with in-place sums; 2D blocks only.
torch::Tensor RunResidual(ResidualBlock& block, const torch::Tensor& x) {
  torch::Tensor y = RunConv(block->second, RunConv(block->first, x));
  if (block->shortcut.is_empty()) return y.add_(x);
  return y.add_(RunConv(block->shortcut, x));
}

torch::Tensor RunHead(Head& head, const torch::Tensor& trunk) {
  torch::Tensor y = RunResidual(head->res2, RunResidual(head->res1, trunk));
  return RunConv(head->slices, RunConv(head->reduce, y));
}

// One C3 of the 3D refinement by the direct convolution, for every sample of `x` [B, C, D, H, W].
torch::Tensor RunDirectConv3d(ConvBlock& block, const torch::Tensor& x,
                              const torch::Tensor* residual) {
  const torch::Tensor w = block->conv3->weight.contiguous();
  const torch::Tensor b = block->conv3->bias.contiguous();
  const Conv3dShape shape{static_cast<int>(x.size(1)), static_cast<int>(w.size(0)),
                          static_cast<int>(x.size(2)), static_cast<int>(x.size(3)),
                          static_cast<int>(x.size(4))};
  torch::Tensor out =
      torch::empty({x.size(0), shape.out_channels, x.size(2), x.size(3), x.size(4)}, x.options());
  const int64_t in_sample = x[0].numel(), out_sample = out[0].numel();
  for (int64_t n = 0; n < x.size(0); ++n) {
    Conv3x3x3Direct(shape, x.data_ptr<float>() + n * in_sample, w.data_ptr<float>(),
                    b.data_ptr<float>(), block->activation == Activation::kRelu,
                    residual ? residual->data_ptr<float>() + n * out_sample : nullptr,
                    out.data_ptr<float>() + n * out_sample);
  }
  return out;
}

// CPU autocast to bfloat16 for a scope (restores the previous state and drops the cast weights).
class BFloat16Scope {
 public:
  explicit BFloat16Scope(bool enabled) : enabled_(enabled) {
    if (!enabled_) return;
    was_enabled_ = at::autocast::is_cpu_enabled();
    was_dtype_ = at::autocast::get_autocast_cpu_dtype();
    at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
    at::autocast::set_cpu_enabled(true);
  }
  ~BFloat16Scope() {
    if (!enabled_) return;
    at::autocast::set_cpu_enabled(was_enabled_);
    at::autocast::set_autocast_cpu_dtype(was_dtype_);
    at::autocast::clear_cache();
  }
  BFloat16Scope(const BFloat16Scope&) = delete;
  BFloat16Scope& operator=(const BFloat16Scope&) = delete;

 private:
  bool enabled_, was_enabled_ = false;
  at::ScalarType was_dtype_ = at::kBFloat16;
};

}  // namespace

torch::Tensor FastGeneratorHeads(Generator& g, const torch::Tensor& maps,
                                 const FastForwardOptions& options) {
  torch::InferenceMode guard;
  BFloat16Scope bf16(options.bfloat16);
  const Preset& p = g->preset;
  CheckArgument(maps.dim() == 4 && maps.size(1) == 4 && maps.size(2) == p.image_size &&
                    maps.size(3) == p.image_size && maps.scalar_type() == torch::kFloat,
                "FastGeneratorForward: expected float32 maps [B, 4, " +
                    std::to_string(p.image_size) + ", " + std::to_string(p.image_size) +
                    "] for preset '" + p.name + "'");
  torch::Tensor x = maps;
  if (options.channels_last) x = x.contiguous(at::MemoryFormat::ChannelsLast);
  Generator& run = g;
  x = RunResidual(run->down1, x);
  x = RunResidual(run->down2, x);
  x = RunResidual(run->down3, x);
  x = RunResidual(run->trunk_res, x);
  torch::Tensor volume =
      torch::empty({maps.size(0), 3, p.depth, p.height, p.width}, maps.options());
  Head* heads[3] = {&run->head_x, &run->head_y, &run->head_z};
  for (int k = 0; k < 3; ++k) volume.select(1, k).copy_(RunHead(*heads[k], x));  // ϖ + concat
  return volume;
}

torch::Tensor FastGeneratorRefine(Generator& g, const torch::Tensor& volume,
                                  const FastForwardOptions& options) {
  torch::InferenceMode guard;
  if (!options.direct_conv3d) return g->Refine(volume);
  CheckArgument(volume.dim() == 5 && volume.size(1) == 3 && volume.scalar_type() == torch::kFloat,
                "FastGeneratorRefine: expected a float32 volume [B, 3, D, H, W]");
  torch::Tensor v = volume.contiguous();
  for (ResidualBlock* block : {&g->refine1, &g->refine2}) {
    torch::Tensor t = RunDirectConv3d((*block)->first, v, nullptr);
    v = RunDirectConv3d((*block)->second, t, &v);
  }
  return v;
}

torch::Tensor FastGeneratorForward(Generator& g, const torch::Tensor& maps,
                                   const FastForwardOptions& options) {
  return FastGeneratorRefine(g, FastGeneratorHeads(g, maps, options), options);
}

torch::Tensor TensorFromMaps(const Maps& maps) {
  torch::Tensor out = torch::empty({1, maps.channels, maps.height, maps.width}, torch::kFloat);
  std::memcpy(out.data_ptr<float>(), maps.data.data(), maps.data.size() * sizeof(float));
  return out;
}

Volume VolumeFromTensor(const torch::Tensor& volumes, int64_t index) {
  const torch::Tensor v = volumes[index].to(torch::kCPU, torch::kFloat).contiguous();
  Volume out(static_cast<int>(v.size(0)), static_cast<int>(v.size(1)), static_cast<int>(v.size(2)),
             static_cast<int>(v.size(3)));
  std::memcpy(out.data.data(), v.data_ptr<float>(), out.data.size() * sizeof(float));
  return out;
}

}  // namespace hairgan::net
