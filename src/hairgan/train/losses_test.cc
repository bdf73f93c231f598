#include "hairgan/train/losses.h"

#include <gtest/gtest.h>

#include "hairgan/core/model_space.h"

namespace hairgan::train {
namespace {

TEST(Losses, ContentAtLayerZeroIsHalfSquaredDistancePerSample) {
  torch::manual_seed(1);
  const torch::Tensor y = torch::randn({1, 3, 4, 5, 5}), f = torch::randn({1, 3, 4, 5, 5});
  const double expected = 0.5 * (y - f).pow(2).sum().item<double>();
  EXPECT_NEAR(ContentLoss(y, f).item<double>(), expected, 1e-4 * expected);
  // Per-sample normalisation: a batch of two copies has the same loss.
  EXPECT_NEAR(ContentLoss(torch::cat({y, y}), torch::cat({f, f})).item<double>(), expected,
              1e-4 * expected);
}

TEST(Losses, GramAndStyleByHand) {
  // One sample, N = 2 feature maps of M = 3 elements.
  const torch::Tensor f = torch::tensor({1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f}).reshape({1, 2, 3});
  const torch::Tensor a = GramMatrix(f);
  EXPECT_FLOAT_EQ(a[0][0][0].item<float>(), 14);
  EXPECT_FLOAT_EQ(a[0][0][1].item<float>(), 32);
  EXPECT_FLOAT_EQ(a[0][1][0].item<float>(), 32);
  EXPECT_FLOAT_EQ(a[0][1][1].item<float>(), 77);
  // Against zero features: Σ A² / (4 N² M²) = (14² + 2·32² + 77²) / (4·4·9).
  const double expected = (196.0 + 2 * 1024 + 5929) / 144.0;
  EXPECT_NEAR(StyleLoss(f, torch::zeros_like(f)).item<double>(), expected, 1e-4);
  EXPECT_NEAR(StyleLoss(f, f).item<double>(), 0.0, 1e-9);
}

TEST(Losses, GradientPenaltyMatchesFiniteDifferences) {
  torch::manual_seed(3);
  const Preset& preset = GetPreset("tiny");
  net::Discriminator d(preset);
  d->to(torch::kDouble);
  const torch::Tensor maps =
      torch::rand({1, 4, preset.image_size, preset.image_size}, torch::kDouble);
  const torch::Tensor real =
      torch::randn({1, 3, preset.depth, preset.height, preset.width}, torch::kDouble);
  const torch::Tensor fake = torch::randn_like(real);
  const double eps = 0.3;
  const torch::Tensor mixed = eps * real + (1 - eps) * fake;
  const torch::Tensor gp =
      GradientPenalty(d, maps, real, fake, torch::tensor({eps}, torch::kDouble));
  // Gradient by finite differences along 3 random unit directions u:
  // (D(x+hu) − D(x−hu)) / 2h = g·u.
  torch::Tensor x = mixed.clone().requires_grad_(true);
  const torch::Tensor g = torch::autograd::grad({d->forward(maps, x).sum()}, {x})[0];
  torch::NoGradGuard no_grad;
  for (int k = 0; k < 3; ++k) {
    torch::Tensor u = torch::randn_like(mixed);
    u /= u.norm();
    const double h = 1e-5;
    const double fd =
        (d->forward(maps, mixed + h * u) - d->forward(maps, mixed - h * u)).item<double>() /
        (2 * h);
    EXPECT_NEAR(fd, (g * u).sum().item<double>(), 1e-6 + 1e-4 * std::abs(fd));
  }
  // The penalty is (‖g‖ − 1)² of that gradient.
  const double norm = g.norm().item<double>();
  EXPECT_NEAR(gp.item<double>(), (norm - 1) * (norm - 1), 1e-9 + 1e-7 * gp.item<double>());
  EXPECT_GT(norm, 0.0);
}

TEST(Losses, GeneratorLossGradientsReachTheGenerator) {
  torch::manual_seed(4);
  const Preset& preset = GetPreset("tiny");
  net::Generator g(preset);
  net::Discriminator d(preset);
  const torch::Tensor maps = torch::rand({2, 4, preset.image_size, preset.image_size});
  const torch::Tensor real = torch::randn({2, 3, preset.depth, preset.height, preset.width});
  const torch::Tensor fake = g->forward(maps);
  const GeneratorLoss l = ComputeGeneratorLoss(LossOptions{}, d, maps, real, fake);
  l.total.backward();
  // Every generator parameter gets a gradient (not only some: a detached head would show here).
  int reached = 0, total = 0;
  for (const auto& p : g->named_parameters()) {
    ++total;
    const bool got = p.value().grad().defined() && p.value().grad().norm().item<double>() > 0;
    reached += got;
    EXPECT_TRUE(got) << p.key() << " got no gradient";
  }
  EXPECT_GT(total, 10);
  EXPECT_EQ(reached, total);
  EXPECT_GT(l.content, 0.0);
  EXPECT_GT(l.style, 0.0);
  // α·content + β·style is the total when the adversarial term is off.
  EXPECT_NEAR(l.total.item<double>(), 1e-2 * l.content + 5 * l.style,
              1e-4 * l.total.item<double>());
}

}  // namespace
}  // namespace hairgan::train
