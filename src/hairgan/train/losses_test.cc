#include "hairgan/train/losses.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan::train {
namespace {

class LossTest : public ::testing::Test {
 protected:
  void SetUp() override {
    at::set_num_threads(ThreadCount());
    torch::manual_seed(5);
  }
  const Preset& tiny = GetPreset("tiny");
};

TEST_F(LossTest, ContentLayerZeroIsHalfSquaredDistance) {
  const torch::Tensor y = torch::randn({1, 3, 12, 16, 16});
  const torch::Tensor f = torch::randn({1, 3, 12, 16, 16});
  double expected = 0;
  auto a = y.accessor<float, 5>();
  auto b = f.accessor<float, 5>();
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 12; ++d)
      for (int h = 0; h < 16; ++h)
        for (int w = 0; w < 16; ++w)
          expected += 0.5 * std::pow(a[0][c][d][h][w] - b[0][c][d][h][w], 2);
  EXPECT_NEAR(ContentLoss(y, f).item<double>(), expected, 1e-4 * expected);
  // Per-sample normalisation: a batch of two copies has the same loss as one.
  EXPECT_NEAR(ContentLoss(torch::cat({y, y}), torch::cat({f, f})).item<double>(), expected,
              1e-4 * expected);
  EXPECT_THROW(ContentLoss(y, f.slice(2, 0, 6)), InvalidArgument);
}

TEST_F(LossTest, StyleLossHandExample) {
  // F = [[1, 2, 3], [0, 1, −1]] (N = 2, M = 3): A = F Fᵀ = [[14, −1], [−1, 2]]; against zero
  // features the loss is (14² + 1 + 1 + 2²) / (4 · 2² · 3²) = 202 / 144.
  const torch::Tensor f = torch::tensor({1.f, 2.f, 3.f, 0.f, 1.f, -1.f}).view({1, 2, 1, 1, 3});
  const torch::Tensor gram = GramMatrices(f);
  EXPECT_TRUE(torch::equal(gram, torch::tensor({14.f, -1.f, -1.f, 2.f}).view({1, 2, 2})));
  EXPECT_NEAR(StyleLoss(f, torch::zeros_like(f)).item<double>(), 202.0 / 144.0, 1e-6);
  // Per sample: the same pair twice in a batch gives the same loss; Gram is per sample.
  const torch::Tensor g = torch::tensor({0.f, 1.f, 0.f, 2.f, 0.f, 0.f}).view({1, 2, 1, 1, 3});
  // A(g) = [[1, 0], [0, 4]]; A(f) − A(g) = [[13, −1], [−1, −2]] → (169 + 1 + 1 + 4) / 144.
  EXPECT_NEAR(StyleLoss(f, g).item<double>(), 175.0 / 144.0, 1e-6);
  EXPECT_NEAR(StyleLoss(torch::cat({f, f}), torch::cat({g, g})).item<double>(), 175.0 / 144.0,
              1e-6);
  // Style is invariant to permuting positions (it only sees correlations); content is not.
  const torch::Tensor shuffled = f.flip(4);
  EXPECT_NEAR(StyleLoss(f, shuffled).item<double>(), 0.0, 1e-9);
  EXPECT_GT(ContentLoss(f, shuffled).item<double>(), 1.0);
}

// The penalty equals (‖∇‖ − 1)² with ‖∇‖ measured by a central finite difference of D along the
// gradient direction; the gradient also matches finite differences along random directions, and
// the penalty's own gradient wrt a D weight (double back-propagation) matches a finite difference.
TEST_F(LossTest, GradientPenaltyMatchesFiniteDifferences) {
  net::Discriminator d(tiny);
  d->to(torch::kDouble);
  const auto opt = torch::TensorOptions().dtype(torch::kDouble);
  const torch::Tensor x = torch::rand({2, 4, 128, 128}, opt);
  const torch::Tensor real = torch::randn({2, 3, 12, 16, 16}, opt);
  const torch::Tensor fake = torch::randn({2, 3, 12, 16, 16}, opt);
  const torch::Tensor eps = torch::tensor({0.3, 0.8}, opt);
  const torch::Tensor gp = GradientPenalty(d, x, real, fake, eps);

  torch::NoGradGuard no_grad;
  const torch::Tensor mixed =
      eps.view({-1, 1, 1, 1, 1}) * real + (1 - eps.view({-1, 1, 1, 1, 1})) * fake;
  torch::Tensor grad;
  {
    torch::AutoGradMode enable(true);
    torch::Tensor m = mixed.clone().requires_grad_(true);
    grad = torch::autograd::grad({d->forward(x, m).sum()}, {m})[0];
  }
  const double h = 1e-5;
  double expected = 0;
  for (int b = 0; b < 2; ++b) {
    const torch::Tensor g = grad[b];
    const double norm = g.norm().item<double>();
    ASSERT_GT(norm, 0);
    auto fd = [&](const torch::Tensor& dir) {
      torch::Tensor plus = mixed.clone(), minus = mixed.clone();
      plus[b] += h * dir;
      minus[b] -= h * dir;
      return (d->forward(x, plus)[b][0].item<double>() -
              d->forward(x, minus)[b][0].item<double>()) /
             (2 * h);
    };
    const double fd_norm = fd(g / norm);
    EXPECT_NEAR(fd_norm, norm, 1e-6 * (1 + norm));
    expected += 0.5 * std::pow(fd_norm - 1, 2);
    const torch::Tensor u = torch::randn(g.sizes(), opt);
    EXPECT_NEAR(fd(u), (g * u).sum().item<double>(), 1e-6 * (1 + norm));
  }
  EXPECT_NEAR(gp.item<double>(), expected, 1e-6 * (1 + expected));

  // Double back-propagation: d gp / d w for one weight of the first C3.
  torch::Tensor w = d->features[0]->conv3->weight;
  torch::Tensor dgp;
  {
    torch::AutoGradMode enable(true);
    dgp = torch::autograd::grad({GradientPenalty(d, x, real, fake, eps)}, {w})[0];
  }
  const double hw = 1e-6;
  const double w0 = w[0][0][1][1][1].item<double>();
  w[0][0][1][1][1] = w0 + hw;
  double gp_plus, gp_minus;
  {
    torch::AutoGradMode enable(true);
    gp_plus = GradientPenalty(d, x, real, fake, eps).item<double>();
  }
  w[0][0][1][1][1] = w0 - hw;
  {
    torch::AutoGradMode enable(true);
    gp_minus = GradientPenalty(d, x, real, fake, eps).item<double>();
  }
  w[0][0][1][1][1] = w0;
  const double analytic = dgp[0][0][1][1][1].item<double>();
  EXPECT_GT(std::abs(analytic), 1e-8);
  EXPECT_NEAR((gp_plus - gp_minus) / (2 * hw), analytic, 1e-5 * (1 + std::abs(analytic)));
}

TEST_F(LossTest, DiscriminatorAndGeneratorLosses) {
  net::Discriminator d(tiny);
  const torch::Tensor x = torch::rand({2, 4, 128, 128});
  const torch::Tensor real = torch::randn({2, 3, 12, 16, 16});
  torch::Tensor fake = torch::randn({2, 3, 12, 16, 16}).requires_grad_(true);
  const torch::Tensor eps = torch::tensor({0.25f, 0.5f});
  DiscriminatorLossTerms dl = DiscriminatorLoss(d, x, real, fake.detach(), {}, eps);
  EXPECT_NEAR(
      dl.total.item<double>(),
      (dl.wasserstein + 10 * GradientPenalty(d, x, real, fake.detach(), eps)).item<double>(), 1e-5);
  EXPECT_NEAR(dl.wasserstein.item<double>(),
              (d->forward(x, fake).mean() - d->forward(x, real).mean()).item<double>(), 1e-6);

  GeneratorLossTerms gl = GeneratorLoss(d, x, real, fake);
  auto fr = d->forward_features(x, real);
  auto ff = d->forward_features(x, fake);
  double content = 0, style = 0;
  for (int l : {0, 3, 6}) content += ContentLoss(fr[l], ff[l]).item<double>();
  for (int l : {0, 1, 2, 3, 4}) style += StyleLoss(fr[l], ff[l]).item<double>();
  EXPECT_NEAR(gl.content.item<double>(), content, 1e-4 * content);
  EXPECT_NEAR(gl.style.item<double>(), style, 1e-4 * style + 1e-9);
  EXPECT_NEAR(gl.total.item<double>(), 1e-2 * content + 5 * style,
              1e-4 * (1e-2 * content + 5 * style));
  gl.total.backward();
  EXPECT_GT(fake.grad().abs().sum().item<double>(), 0);
  // Identical volumes: zero loss.
  GeneratorLossTerms same = GeneratorLoss(d, x, real, real.clone().requires_grad_(true));
  EXPECT_NEAR(same.total.item<double>(), 0, 1e-9);
  GeneratorLossOptions bad;
  bad.content_layers = {7};
  EXPECT_THROW(GeneratorLoss(d, x, real, fake, bad), InvalidArgument);
}

}  // namespace
}  // namespace hairgan::train
