// Generator and Discriminator of Hair-GANs (paper §5.2, Table 1; DESIGN.md §4, §5).
//
// Notation of Table 1: C2(i, o, s) = 5×5 conv2d, padding 2, stride s, then an activation;
// C3(i, o, s) = 3×3×3 conv3d, padding 1, stride s, then an activation; "a + [b, c]" = a(x) +
// c(b(x)); "I" = identity. Channel counts are the paper's scaled by the preset (Preset::Channels)
// except the 4 input maps, the 3 vector components and the D depth slices, which every preset keeps
// exact.
//
// Tensor layouts (libtorch NCHW / NCDHW, float32):
//   X  maps    [B, 4, S, S]     ch0,1 = 2D direction, ch2 = confidence, ch3 = bust depth (DESIGN
//   §3) trunk      [B, c256, H, W]  H = W = S/8, c256 = Channels(256) head       [B, D, H, W] one
//   per component (x, y, z); channel k = depth slice k ϖ(head)    [B, 1, D, H, W]  ExpandDepth:
//   channel k of the head becomes depth slice k Y  volume  [B, 3, D, H, W]  channel 0,1,2 = x,y,z
//   component in model space; depth 0 nearest the
//                               camera, row 0 at the top (DESIGN §2)
//
// Activations (documented deviations from the table, which ends every C with ReLU):
//   Generator: ReLU everywhere EXCEPT the layers whose outputs are (corrections of) the signed
//   volume components: the last C2(128, D, 1) of each head and the second C3 of both 3D residual
//   branches are linear. With the table's ReLU on those layers every value of Y would be ≥ 0 and a
//   unit direction with a negative component could not be produced; the head's last C2 outputs the
//   x/y/z component slices themselves, and the 3D branches add signed corrections. All hidden
//   layers (every other C2, the first C3 of each 3D branch) keep the table's ReLU. These changes do
//   not alter the parameter count (27 851 680 at the paper preset).
//   Discriminator: leaky ReLU (slope 0.2) after every C2 and C3 (DESIGN §5), the final fully
//   connected layer is linear (a WGAN critic score).
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "hairgan/core/model_space.h"

namespace hairgan::net {

// Which activation follows a conv.
enum class Activation { kNone, kRelu, kLeakyRelu };

// One conv + activation: "C2" (5×5 conv2d, padding 2) or "C3" (3×3×3 conv3d, padding 1).
struct ConvBlockImpl : torch::nn::Module {
  // dims = 2 (C2) or 3 (C3).
  ConvBlockImpl(int dims, int in_channels, int out_channels, int stride, Activation activation);
  torch::Tensor forward(const torch::Tensor& x);

  int dims;
  Activation activation;
  torch::nn::Conv2d conv2{nullptr};  // set when dims == 2
  torch::nn::Conv3d conv3{nullptr};  // set when dims == 3
};
TORCH_MODULE(ConvBlock);

// a + [b, c]: forward(x) = a(x) + c(b(x)), a = identity when `shortcut` is empty.
struct ResidualBlockImpl : torch::nn::Module {
  ResidualBlockImpl(ConvBlock shortcut, ConvBlock first, ConvBlock second);
  torch::Tensor forward(const torch::Tensor& x);

  ConvBlock shortcut{nullptr};  // "a"; nullptr = identity
  ConvBlock first{nullptr};     // "b"
  ConvBlock second{nullptr};    // "c"
};
TORCH_MODULE(ResidualBlock);

// ϖ, the dimension expansion: [B, D, H, W] → [B, 1, D, H, W], channel k → depth slice k (a view).
torch::Tensor ExpandDepth(const torch::Tensor& head);

// X, Y or Z head: 2× I+[C2(256,256,1), C2(256,256,1)] → C2(256,128,1) → C2(128,D,1) (linear).
// [B, c256, H, W] → [B, D, H, W] (before ϖ).
struct HeadImpl : torch::nn::Module {
  explicit HeadImpl(const Preset& preset);
  torch::Tensor forward(const torch::Tensor& trunk);

  ResidualBlock res1{nullptr}, res2{nullptr};
  ConvBlock reduce{nullptr};  // C2(256, 128, 1)
  ConvBlock slices{nullptr};  // C2(128, D, 1), linear
};
TORCH_MODULE(Head);

// G: maps X [B, 4, S, S] → volume Y [B, 3, D, H, W].
struct GeneratorImpl : torch::nn::Module {
  explicit GeneratorImpl(const Preset& preset);
  // [B, 4, S, S] → [B, 3, D, H, W].
  torch::Tensor forward(const torch::Tensor& maps);
  // The 2D part: [B, 4, S, S] → trunk features [B, c256, H, W].
  torch::Tensor Trunk(const torch::Tensor& maps);
  // ϖ of the three heads, concatenated: [B, c256, H, W] → [B, 3, D, H, W] (before the 3D blocks).
  torch::Tensor Heads(const torch::Tensor& trunk);
  // The 3D part: 2× I+[C3(3,3,1) ReLU, C3(3,3,1) linear]: [B, 3, D, H, W] → [B, 3, D, H, W].
  torch::Tensor Refine(const torch::Tensor& volume);

  Preset preset;
  // Trunk, S → S/8.
  ResidualBlock down1{nullptr}, down2{nullptr}, down3{nullptr}, trunk_res{nullptr};
  Head head_x{nullptr}, head_y{nullptr}, head_z{nullptr};
  ResidualBlock refine1{nullptr}, refine2{nullptr};
};
TORCH_MODULE(Generator);

// Discriminator features for the generator losses (paper §5.1): f[0] = Y [B, 3, D, H, W],
// f[1..5] = outputs of the five C3 layers (after the activation), f[6] = score [B, 1].
using DiscriminatorFeatures = std::vector<torch::Tensor>;

// D: (maps X [B, 4, S, S], volume Y [B, 3, D, H, W]) → score [B, 1] (WGAN critic, higher = real).
// P(X): C2(4,32,2) → C2(32,64,2) → C2(64,128,2) → C2(128,D,1) → ϖ → [B, 1, D, H, W];
// input of the 3D part = cat(Y, P(X)) along channels: channels 0..2 = Y, channel 3 = P(X).
// 3D part: C3(4,32,2) → C3(32,64,2) → C3(64,128,2) → C3(128,256,2) → C3(256,512,2) → flatten →
// fully connected → 1.
struct DiscriminatorImpl : torch::nn::Module {
  explicit DiscriminatorImpl(const Preset& preset);
  torch::Tensor forward(const torch::Tensor& maps, const torch::Tensor& volume);
  DiscriminatorFeatures forward_features(const torch::Tensor& maps, const torch::Tensor& volume);
  // P(X): [B, 4, S, S] → [B, 1, D, H, W].
  torch::Tensor ProjectMaps(const torch::Tensor& maps);

  Preset preset;
  torch::nn::Sequential project{nullptr};  // the four C2 of P(X)
  std::vector<ConvBlock> features;         // the five C3
  torch::nn::Linear score{nullptr};
};
TORCH_MODULE(Discriminator);

// Number of scalar parameters (weights + biases) of a module.
int64_t CountParameters(const torch::nn::Module& module);

// One row of the analytic layer table (computed from the preset, no forward pass needed).
struct LayerInfo {
  std::string name;            // module path, e.g. "head_x.res1.first"
  std::string kind;            // "C2", "C3", "FC", "exp" (ϖ), "+", "cat"
  std::vector<int64_t> shape;  // output shape for batch 1, e.g. {1, 256, 128, 128}
  int64_t parameters = 0;      // weights + biases
  int64_t macs = 0;            // multiply-accumulates for batch 1 (convolutions and FC only)
};

// Layer tables of G and D at a preset, in forward order. Sum of `parameters` equals
// CountParameters of the module built from the same preset (tested).
std::vector<LayerInfo> DescribeGenerator(const Preset& preset);
std::vector<LayerInfo> DescribeDiscriminator(const Preset& preset);

}  // namespace hairgan::net
