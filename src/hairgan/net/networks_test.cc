#include "hairgan/net/networks.h"

#include <ATen/autocast_mode.h>
#include <gtest/gtest.h>

#include <memory>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"
#include "hairgan/net/inference.h"

namespace hairgan::net {
namespace {

using Shape = std::vector<int64_t>;

Shape ShapeOf(const torch::Tensor& t) { return t.sizes().vec(); }

class NetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    at::set_num_threads(ThreadCount());
    torch::manual_seed(7);
  }
  const Preset& tiny = GetPreset("tiny");
};

TEST_F(NetTest, GeneratorBlockShapesAtTiny) {
  Generator g(tiny);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::rand({2, 4, 128, 128});
  torch::Tensor d1 = g->down1->forward(x);
  EXPECT_EQ(ShapeOf(d1), (Shape{2, 1, 64, 64}));  // 16/16 = 1 channel
  torch::Tensor d2 = g->down2->forward(d1);
  EXPECT_EQ(ShapeOf(d2), (Shape{2, 4, 32, 32}));
  torch::Tensor trunk = g->Trunk(x);
  EXPECT_EQ(ShapeOf(trunk), (Shape{2, 16, 16, 16}));
  torch::Tensor head = g->head_x->forward(trunk);
  EXPECT_EQ(ShapeOf(head), (Shape{2, 12, 16, 16}));
  EXPECT_EQ(ShapeOf(ExpandDepth(head)), (Shape{2, 1, 12, 16, 16}));
  EXPECT_EQ(ShapeOf(g->Heads(trunk)), (Shape{2, 3, 12, 16, 16}));
  EXPECT_EQ(ShapeOf(g->forward(x)), (Shape{2, 3, 12, 16, 16}));
  EXPECT_THROW(g->forward(torch::rand({1, 4, 64, 64})), InvalidArgument);
}

TEST_F(NetTest, TableShapesMatchForward) {
  // Every row of the analytic table of the tiny G whose module is reachable by name must give the
  // same shape as the module run on a batch of 1.
  Generator g(tiny);
  torch::NoGradGuard no_grad;
  torch::Tensor y = g->forward(torch::rand({1, 4, 128, 128}));
  const auto rows = DescribeGenerator(tiny);
  EXPECT_EQ(rows.back().shape, ShapeOf(y));
  const auto d_rows = DescribeDiscriminator(tiny);
  Discriminator d(tiny);
  auto f = d->forward_features(torch::rand({1, 4, 128, 128}), y);
  int feature = 1;
  for (const auto& row : d_rows)
    if (row.kind == "C3") {
      EXPECT_EQ(row.shape, ShapeOf(f[feature++])) << row.name;
    }
  EXPECT_EQ(feature, 6);
}

TEST(VolumeFromTensor, CopiesOneSampleInCOrder) {
  const torch::Tensor t = torch::arange(2 * 3 * 2 * 3 * 4, torch::kFloat).reshape({2, 3, 2, 3, 4});
  const Volume v = VolumeFromTensor(t, 1);
  ASSERT_EQ(v.channels, 3);
  ASSERT_EQ(v.depth, 2);
  ASSERT_EQ(v.height, 3);
  ASSERT_EQ(v.width, 4);
  EXPECT_EQ(v.at(0, 0, 0, 0), 72.0f);  // sample 1 starts after 3·2·3·4 = 72 values
  EXPECT_EQ(v.at(2, 1, 2, 3), t[1][2][1][2][3].item<float>());
  // A non-contiguous view is copied in logical order.
  const Volume p =
      VolumeFromTensor(t.permute({0, 1, 2, 4, 3}).contiguous().permute({0, 1, 2, 4, 3}), 1);
  EXPECT_EQ(p.data, v.data);
}

TEST(TensorFromMaps, OneSampleBatchThatOwnsItsCopy) {
  auto maps = std::make_unique<Maps>(4, 3, 2);
  for (size_t i = 0; i < maps->data.size(); ++i) maps->data[i] = 0.5f * i;
  const torch::Tensor t = TensorFromMaps(*maps);
  maps.reset();  // the tensor keeps its own copy
  ASSERT_EQ(ShapeOf(t), (Shape{1, 4, 3, 2}));
  EXPECT_EQ(t.scalar_type(), torch::kFloat);
  EXPECT_EQ(t[0][2][1][0].item<float>(), 0.5f * ((2 * 3 + 1) * 2 + 0));  // data[(c·H + v)·W + u]
  EXPECT_EQ(t[0][3][2][1].item<float>(), 0.5f * 23);
}

TEST_F(NetTest, ExpandDepthPutsChannelKIntoSliceK) {
  torch::Tensor head = torch::zeros({2, 5, 3, 4});
  for (int k = 0; k < 5; ++k) head.select(1, k).fill_(10.0 * k);
  head[1][2][1][3] = -7;
  torch::Tensor v = ExpandDepth(head);
  ASSERT_EQ(ShapeOf(v), (Shape{2, 1, 5, 3, 4}));
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(v[0][0][k][2][1].item<float>(), 10.0f * k);
    EXPECT_EQ(v[1][0][k][0][0].item<float>(), 10.0f * k);
  }
  EXPECT_EQ(v[1][0][2][1][3].item<float>(), -7.0f);
}

TEST_F(NetTest, GeneratorHeadsGoToTheirComponents) {
  // Heads(): channel 0 of the volume is the X head, 1 the Y head, 2 the Z head.
  Generator g(tiny);
  torch::NoGradGuard no_grad;
  torch::Tensor trunk = torch::rand({1, 16, 16, 16});
  torch::Tensor v = g->Heads(trunk);
  EXPECT_TRUE(torch::equal(v.select(1, 0), g->head_x->forward(trunk)));
  EXPECT_TRUE(torch::equal(v.select(1, 1), g->head_y->forward(trunk)));
  EXPECT_TRUE(torch::equal(v.select(1, 2), g->head_z->forward(trunk)));
}

TEST_F(NetTest, GeneratorOutputCanBeNegative) {
  Generator g(tiny);
  torch::NoGradGuard no_grad;
  torch::Tensor y = g->forward(torch::rand({2, 4, 128, 128}));
  EXPECT_LT(y.min().item<float>(), 0.0f);  // the output is linear (documented deviation)
  EXPECT_GT(y.max().item<float>(), 0.0f);
}

TEST_F(NetTest, DiscriminatorFeatures) {
  Discriminator d(tiny);
  const torch::Tensor x = torch::rand({2, 4, 128, 128});
  const torch::Tensor y = torch::randn({2, 3, 12, 16, 16});
  EXPECT_EQ(ShapeOf(d->ProjectMaps(x)), (Shape{2, 1, 12, 16, 16}));
  auto f = d->forward_features(x, y);
  ASSERT_EQ(f.size(), 7u);
  EXPECT_TRUE(torch::equal(f[0], y));
  EXPECT_EQ(ShapeOf(f[1]), (Shape{2, 2, 6, 8, 8}));
  EXPECT_EQ(ShapeOf(f[2]), (Shape{2, 4, 3, 4, 4}));
  EXPECT_EQ(ShapeOf(f[3]), (Shape{2, 8, 2, 2, 2}));
  EXPECT_EQ(ShapeOf(f[4]), (Shape{2, 16, 1, 1, 1}));
  EXPECT_EQ(ShapeOf(f[5]), (Shape{2, 32, 1, 1, 1}));
  EXPECT_EQ(ShapeOf(f[6]), (Shape{2, 1}));
  EXPECT_TRUE(torch::allclose(d->forward(x, y), f[6]));
  // The score depends on both inputs and gradients reach Y (needed by the gradient penalty).
  torch::Tensor yg = y.clone().requires_grad_(true);
  d->forward(x, yg).sum().backward();
  EXPECT_GT(yg.grad().abs().sum().item<float>(), 0.0f);
  EXPECT_GT((d->forward(x, y) - d->forward(torch::rand_like(x), y)).abs().max().item<float>(),
            0.0f);
  EXPECT_GT((d->forward(x, y) - d->forward(x, torch::randn_like(y))).abs().max().item<float>(),
            0.0f);
  EXPECT_THROW(d->forward(x, torch::zeros({2, 3, 12, 16, 8})), InvalidArgument);
}

TEST_F(NetTest, PaperGeneratorHas27_85MParameters) {
  // Weights + biases of Table 1 with the stride fix: counted by hand in the test below and from
  // the module (built, never run).
  Generator g(GetPreset("paper"));
  const int64_t n = CountParameters(*g);
  EXPECT_EQ(n, 27851680);
  EXPECT_NEAR(n / 1e6, 27.85, 0.005);
  int64_t table = 0;
  for (const auto& row : DescribeGenerator(GetPreset("paper"))) table += row.parameters;
  EXPECT_EQ(table, n);
}

TEST_F(NetTest, PaperCountByHand) {
  auto c2 = [](int64_t i, int64_t o) { return i * o * 25 + o; };
  const int64_t trunk = c2(4, 16) + c2(4, 8) + c2(8, 16) + c2(16, 64) + c2(16, 32) + c2(32, 64) +
                        c2(64, 256) + c2(64, 128) + c2(128, 256) + 2 * c2(256, 256);
  const int64_t head = 4 * c2(256, 256) + c2(256, 128) + c2(128, 96);
  const int64_t refine = 4 * (3 * 3 * 27 + 3);
  EXPECT_EQ(trunk + 3 * head + refine, 27851680);
}

TEST_F(NetTest, TableParametersMatchModulesAtEveryPreset) {
  for (const std::string name : {"tiny", "cpu", "paper"}) {
    const Preset& p = GetPreset(name);
    int64_t g_rows = 0, d_rows = 0;
    for (const auto& row : DescribeGenerator(p)) g_rows += row.parameters;
    for (const auto& row : DescribeDiscriminator(p)) d_rows += row.parameters;
    EXPECT_EQ(g_rows, CountParameters(*Generator(p))) << name;
    EXPECT_EQ(d_rows, CountParameters(*Discriminator(p))) << name;
  }
}

TEST_F(NetTest, FastForwardEqualsModule) {
  Generator g(tiny);
  // Random biases so that every ReLU sees both signs.
  torch::NoGradGuard no_grad;
  for (auto& p : g->parameters()) p.uniform_(-0.3, 0.3);
  const torch::Tensor x = torch::rand({2, 4, 128, 128});
  const torch::Tensor plain = g->forward(x);
  for (bool channels_last : {false, true}) {
    for (bool direct : {false, true}) {
      FastForwardOptions options;
      options.channels_last = channels_last;
      options.direct_conv3d = direct;
      const torch::Tensor fast = FastGeneratorForward(g, x, options);
      ASSERT_EQ(ShapeOf(fast), ShapeOf(plain));
      const float scale = plain.abs().max().item<float>();
      EXPECT_LT((fast - plain).abs().max().item<float>(), 1e-4 * std::max(1.0f, scale))
          << "channels_last=" << channels_last << " direct=" << direct;
    }
  }
}

TEST_F(NetTest, BFloat16ForwardIsCloseToFloat) {
  Generator g(tiny);
  torch::NoGradGuard no_grad;
  for (auto& p : g->parameters()) p.uniform_(-0.3, 0.3);
  const torch::Tensor x = torch::rand({1, 4, 128, 128});
  const torch::Tensor plain = FastGeneratorForward(g, x);
  FastForwardOptions options;
  options.bfloat16 = true;
  const torch::Tensor half = FastGeneratorForward(g, x, options);
  EXPECT_FALSE(at::autocast::is_cpu_enabled()) << "autocast state restored";
  ASSERT_EQ(half.scalar_type(), torch::kFloat);
  ASSERT_EQ(ShapeOf(half), ShapeOf(plain));
  const double relative =
      (half - plain).abs().mean().item<double>() / plain.abs().mean().item<double>();
  std::printf("bfloat16: mean relative difference %.4f\n", relative);
  EXPECT_GT(relative, 0.0) << "bfloat16 must actually have run";
  EXPECT_LT(relative, 0.05);
}

}  // namespace
}  // namespace hairgan::net
