#include "hairgan/net/networks.h"

#include "hairgan/core/errors.h"

namespace hairgan::net {
namespace {

constexpr double kLeakySlope = 0.2;

torch::Tensor Activate(const torch::Tensor& x, Activation activation) {
  switch (activation) {
    case Activation::kRelu:
      return torch::relu(x);
    case Activation::kLeakyRelu:
      return torch::leaky_relu(x, kLeakySlope);
    case Activation::kNone:
      break;
  }
  return x;
}

ConvBlock C2(int in, int out, int stride, Activation act = Activation::kRelu) {
  return ConvBlock(2, in, out, stride, act);
}
ConvBlock C3(int in, int out, int stride, Activation act = Activation::kRelu) {
  return ConvBlock(3, in, out, stride, act);
}

void CheckPreset(const Preset& p) {
  CheckArgument(p.image_size > 0 && p.image_size == 8 * p.height && p.height == p.width &&
                    p.depth > 0 && p.channel_divisor >= 1,
                "preset '" + p.name + "': the networks need S = 8·H, H = W, D > 0");
}

}  // namespace

ConvBlockImpl::ConvBlockImpl(int dims, int in_channels, int out_channels, int stride,
                             Activation activation)
    : dims(dims), activation(activation) {
  CheckArgument(dims == 2 || dims == 3, "ConvBlock: dims must be 2 or 3");
  if (dims == 2) {
    conv2 = register_module(
        "conv2",
        torch::nn::Conv2d(
            torch::nn::Conv2dOptions(in_channels, out_channels, 5).stride(stride).padding(2)));
  } else {
    conv3 = register_module(
        "conv3",
        torch::nn::Conv3d(
            torch::nn::Conv3dOptions(in_channels, out_channels, 3).stride(stride).padding(1)));
  }
}

torch::Tensor ConvBlockImpl::forward(const torch::Tensor& x) {
  return Activate(dims == 2 ? conv2->forward(x) : conv3->forward(x), activation);
}

ResidualBlockImpl::ResidualBlockImpl(ConvBlock shortcut_in, ConvBlock first_in,
                                     ConvBlock second_in) {
  if (!shortcut_in.is_empty()) shortcut = register_module("shortcut", shortcut_in);
  first = register_module("first", first_in);
  second = register_module("second", second_in);
}

torch::Tensor ResidualBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor branch = second->forward(first->forward(x));
  return shortcut.is_empty() ? x + branch : shortcut->forward(x) + branch;
}

torch::Tensor ExpandDepth(const torch::Tensor& head) {
  CheckArgument(head.dim() == 4, "ExpandDepth: expected a [B, D, H, W] tensor");
  return head.unsqueeze(1);
}

HeadImpl::HeadImpl(const Preset& p) {
  const int c128 = p.Channels(128), c256 = p.Channels(256);
  res1 = register_module("res1", ResidualBlock(nullptr, C2(c256, c256, 1), C2(c256, c256, 1)));
  res2 = register_module("res2", ResidualBlock(nullptr, C2(c256, c256, 1), C2(c256, c256, 1)));
  reduce = register_module("reduce", C2(c256, c128, 1));
  slices = register_module("slices", C2(c128, p.depth, 1, Activation::kNone));
}

torch::Tensor HeadImpl::forward(const torch::Tensor& trunk) {
  return slices->forward(reduce->forward(res2->forward(res1->forward(trunk))));
}

GeneratorImpl::GeneratorImpl(const Preset& p) : preset(p) {
  CheckPreset(p);
  auto c = [&](int n) { return p.Channels(n); };
  down1 =
      register_module("down1", ResidualBlock(C2(4, c(16), 2), C2(4, c(8), 2), C2(c(8), c(16), 1)));
  down2 = register_module(
      "down2", ResidualBlock(C2(c(16), c(64), 2), C2(c(16), c(32), 2), C2(c(32), c(64), 1)));
  // The table prints this shortcut with stride 1; it must be 2 (DESIGN §5).
  down3 = register_module(
      "down3", ResidualBlock(C2(c(64), c(256), 2), C2(c(64), c(128), 2), C2(c(128), c(256), 1)));
  trunk_res = register_module("trunk_res",
                              ResidualBlock(nullptr, C2(c(256), c(256), 1), C2(c(256), c(256), 1)));
  head_x = register_module("head_x", Head(p));
  head_y = register_module("head_y", Head(p));
  head_z = register_module("head_z", Head(p));
  refine1 = register_module("refine1",
                            ResidualBlock(nullptr, C3(3, 3, 1), C3(3, 3, 1, Activation::kNone)));
  refine2 = register_module("refine2",
                            ResidualBlock(nullptr, C3(3, 3, 1), C3(3, 3, 1, Activation::kNone)));
}

torch::Tensor GeneratorImpl::Trunk(const torch::Tensor& maps) {
  CheckArgument(maps.dim() == 4 && maps.size(1) == 4 && maps.size(2) == preset.image_size &&
                    maps.size(3) == preset.image_size,
                "Generator: expected maps [B, 4, " + std::to_string(preset.image_size) + ", " +
                    std::to_string(preset.image_size) + "] for preset '" + preset.name + "'");
  return trunk_res->forward(down3->forward(down2->forward(down1->forward(maps))));
}

torch::Tensor GeneratorImpl::Heads(const torch::Tensor& trunk) {
  return torch::cat({ExpandDepth(head_x->forward(trunk)), ExpandDepth(head_y->forward(trunk)),
                     ExpandDepth(head_z->forward(trunk))},
                    1);
}

torch::Tensor GeneratorImpl::Refine(const torch::Tensor& volume) {
  return refine2->forward(refine1->forward(volume));
}

torch::Tensor GeneratorImpl::forward(const torch::Tensor& maps) {
  return Refine(Heads(Trunk(maps)));
}

DiscriminatorImpl::DiscriminatorImpl(const Preset& p) : preset(p) {
  CheckPreset(p);
  auto c = [&](int n) { return p.Channels(n); };
  const Activation leaky = Activation::kLeakyRelu;
  project = register_module(
      "project", torch::nn::Sequential(C2(4, c(32), 2, leaky), C2(c(32), c(64), 2, leaky),
                                       C2(c(64), c(128), 2, leaky), C2(c(128), p.depth, 1, leaky)));
  const int channels[6] = {4, c(32), c(64), c(128), c(256), c(512)};
  int64_t d = p.depth, h = p.height, w = p.width;
  for (int i = 0; i < 5; ++i) {
    features.push_back(register_module("features" + std::to_string(i + 1),
                                       C3(channels[i], channels[i + 1], 2, leaky)));
    d = (d - 1) / 2 + 1;  // 3×3×3, stride 2, padding 1
    h = (h - 1) / 2 + 1;
    w = (w - 1) / 2 + 1;
  }
  score = register_module("score", torch::nn::Linear(channels[5] * d * h * w, 1));
}

torch::Tensor DiscriminatorImpl::ProjectMaps(const torch::Tensor& maps) {
  CheckArgument(maps.dim() == 4 && maps.size(1) == 4 && maps.size(2) == preset.image_size &&
                    maps.size(3) == preset.image_size,
                "Discriminator: expected maps [B, 4, " + std::to_string(preset.image_size) + ", " +
                    std::to_string(preset.image_size) + "] for preset '" + preset.name + "'");
  return ExpandDepth(project->forward(maps));
}

DiscriminatorFeatures DiscriminatorImpl::forward_features(const torch::Tensor& maps,
                                                          const torch::Tensor& volume) {
  CheckArgument(volume.dim() == 5 && volume.size(1) == 3 && volume.size(2) == preset.depth &&
                    volume.size(3) == preset.height && volume.size(4) == preset.width,
                "Discriminator: expected a volume [B, 3, D, H, W] of preset '" + preset.name + "'");
  DiscriminatorFeatures f;
  f.push_back(volume);
  torch::Tensor x = torch::cat({volume, ProjectMaps(maps)}, 1);
  for (auto& layer : features) {
    x = layer->forward(x);
    f.push_back(x);
  }
  f.push_back(score->forward(x.flatten(1)));
  return f;
}

torch::Tensor DiscriminatorImpl::forward(const torch::Tensor& maps, const torch::Tensor& volume) {
  return forward_features(maps, volume).back();
}

int64_t CountParameters(const torch::nn::Module& module) {
  int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

// ---- Analytic layer tables ----
namespace {

struct TableBuilder {
  std::vector<LayerInfo> rows;
  // Adds a conv row; `in` is the input shape {1, C, spatial...}; returns the output shape.
  std::vector<int64_t> Conv(const std::string& name, const std::vector<int64_t>& in, int out_c,
                            int stride) {
    const bool is3 = in.size() == 5;
    const int k = is3 ? 3 : 5;
    const int pad = is3 ? 1 : 2;
    std::vector<int64_t> out = {in[0], out_c};
    int64_t kernel = 1, spatial = 1;
    for (size_t i = 2; i < in.size(); ++i) {
      out.push_back((in[i] + 2 * pad - k) / stride + 1);
      kernel *= k;
      spatial *= out.back();
    }
    LayerInfo row{name, is3 ? "C3" : "C2", out, in[1] * kernel * out_c + out_c,
                  in[1] * kernel * out_c * spatial};
    rows.push_back(row);
    return out;
  }
  void Note(const std::string& name, const std::string& kind, const std::vector<int64_t>& shape) {
    rows.push_back({name, kind, shape, 0, 0});
  }
  std::vector<int64_t> Residual(const std::string& name, const std::vector<int64_t>& in,
                                bool has_shortcut, int mid_c, int out_c, int stride) {
    if (has_shortcut) Conv(name + ".shortcut", in, out_c, stride);
    auto mid = Conv(name + ".first", in, mid_c, stride);
    auto out = Conv(name + ".second", mid, out_c, 1);
    Note(name, "+", out);
    return out;
  }
};

}  // namespace

std::vector<LayerInfo> DescribeGenerator(const Preset& p) {
  CheckPreset(p);
  auto c = [&](int n) { return p.Channels(n); };
  TableBuilder t;
  std::vector<int64_t> x = {1, 4, p.image_size, p.image_size};
  x = t.Residual("down1", x, true, c(8), c(16), 2);
  x = t.Residual("down2", x, true, c(32), c(64), 2);
  x = t.Residual("down3", x, true, c(128), c(256), 2);
  x = t.Residual("trunk_res", x, false, c(256), c(256), 1);
  for (const char* head : {"head_x", "head_y", "head_z"}) {
    const std::string h = head;
    auto y = t.Residual(h + ".res1", x, false, c(256), c(256), 1);
    y = t.Residual(h + ".res2", y, false, c(256), c(256), 1);
    y = t.Conv(h + ".reduce", y, c(128), 1);
    y = t.Conv(h + ".slices", y, p.depth, 1);
    t.Note(h + ".expand", "exp", {1, 1, y[1], y[2], y[3]});
  }
  std::vector<int64_t> v = {1, 3, p.depth, p.height, p.width};
  t.Note("cat(x,y,z)", "cat", v);
  v = t.Residual("refine1", v, false, 3, 3, 1);
  v = t.Residual("refine2", v, false, 3, 3, 1);
  return t.rows;
}

std::vector<LayerInfo> DescribeDiscriminator(const Preset& p) {
  CheckPreset(p);
  auto c = [&](int n) { return p.Channels(n); };
  TableBuilder t;
  std::vector<int64_t> x = {1, 4, p.image_size, p.image_size};
  x = t.Conv("project.0", x, c(32), 2);
  x = t.Conv("project.1", x, c(64), 2);
  x = t.Conv("project.2", x, c(128), 2);
  x = t.Conv("project.3", x, p.depth, 1);
  t.Note("project.expand", "exp", {1, 1, x[1], x[2], x[3]});
  std::vector<int64_t> v = {1, 4, p.depth, p.height, p.width};
  t.Note("cat(Y,P(X))", "cat", v);
  const int channels[5] = {c(32), c(64), c(128), c(256), c(512)};
  for (int i = 0; i < 5; ++i) v = t.Conv("features" + std::to_string(i + 1), v, channels[i], 2);
  const int64_t n = v[1] * v[2] * v[3] * v[4];
  t.rows.push_back({"score", "FC", {1, 1}, n + 1, n});
  return t.rows;
}

}  // namespace hairgan::net
