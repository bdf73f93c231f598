#include "hairgan/train/losses.h"

#include "hairgan/core/errors.h"

namespace hairgan::train {
namespace {

void CheckPair(const torch::Tensor& real, const torch::Tensor& fake, const char* what) {
  CheckArgument(real.sizes() == fake.sizes() && real.dim() >= 2,
                std::string(what) + ": real and fake must have the same shape [B, ...]");
}

}  // namespace

torch::Tensor ContentLoss(const torch::Tensor& real, const torch::Tensor& fake) {
  CheckPair(real, fake, "ContentLoss");
  return 0.5 * (real - fake).square().sum() / real.size(0);
}

torch::Tensor GramMatrices(const torch::Tensor& features) {
  CheckArgument(features.dim() >= 2, "GramMatrices: expected features [B, N, ...]");
  const torch::Tensor f = features.reshape({features.size(0), features.size(1), -1});
  return torch::bmm(f, f.transpose(1, 2));
}

torch::Tensor StyleLoss(const torch::Tensor& real, const torch::Tensor& fake) {
  CheckPair(real, fake, "StyleLoss");
  const double n = real.size(1);
  const double m = real.numel() / (real.size(0) * real.size(1));
  const torch::Tensor diff = GramMatrices(real) - GramMatrices(fake);
  return diff.square().sum() / (4.0 * n * n * m * m * real.size(0));
}

torch::Tensor GradientPenalty(net::Discriminator& d, const torch::Tensor& maps,
                              const torch::Tensor& real, const torch::Tensor& fake,
                              const torch::Tensor& epsilon) {
  CheckPair(real, fake, "GradientPenalty");
  CheckArgument(epsilon.dim() == 1 && epsilon.size(0) == real.size(0),
                "GradientPenalty: epsilon must be [B]");
  const torch::Tensor e = epsilon.to(real.options()).view({-1, 1, 1, 1, 1});
  const torch::Tensor mixed = (e * real.detach() + (1 - e) * fake.detach()).requires_grad_(true);
  const torch::Tensor score = d->forward(maps, mixed);
  const torch::Tensor grad = torch::autograd::grad({score.sum()}, {mixed}, /*grad_outputs=*/{},
                                                   /*retain_graph=*/true, /*create_graph=*/true)[0];
  const torch::Tensor norm = grad.reshape({grad.size(0), -1}).norm(2, 1);
  return (norm - 1).square().mean();
}

void DiscriminatorLossOptions::Check() const {
  CheckArgument(gradient_penalty_weight >= 0, "gradient_penalty_weight must be ≥ 0");
}

DiscriminatorLossTerms DiscriminatorLoss(net::Discriminator& d, const torch::Tensor& maps,
                                         const torch::Tensor& real, const torch::Tensor& fake,
                                         const DiscriminatorLossOptions& options,
                                         const torch::Tensor& epsilon) {
  options.Check();
  DiscriminatorLossTerms t;
  t.wasserstein = d->forward(maps, fake).mean() - d->forward(maps, real).mean();
  const torch::Tensor e = epsilon.defined() ? epsilon : torch::rand({real.size(0)}, real.options());
  t.penalty = GradientPenalty(d, maps, real, fake, e);
  t.total = t.wasserstein + options.gradient_penalty_weight * t.penalty;
  return t;
}

void GeneratorLossOptions::Check() const {
  CheckArgument(content_weight >= 0 && style_weight >= 0 && adversarial_weight >= 0,
                "generator loss weights must be ≥ 0");
  for (int l : content_layers)
    CheckArgument(l >= 0 && l <= 6, "content layer " + std::to_string(l) + " not in [0, 6]");
  for (int l : style_layers)
    CheckArgument(l >= 0 && l <= 5, "style layer " + std::to_string(l) + " not in [0, 5]");
}

GeneratorLossTerms GeneratorLoss(net::Discriminator& d, const torch::Tensor& maps,
                                 const torch::Tensor& real, const torch::Tensor& fake,
                                 const GeneratorLossOptions& options) {
  options.Check();
  net::DiscriminatorFeatures real_f;
  {
    torch::NoGradGuard no_grad;
    real_f = d->forward_features(maps, real);
  }
  const net::DiscriminatorFeatures fake_f = d->forward_features(maps, fake);
  GeneratorLossTerms t;
  t.content = torch::zeros({}, fake.options());
  t.style = torch::zeros({}, fake.options());
  for (int l : options.content_layers) t.content = t.content + ContentLoss(real_f[l], fake_f[l]);
  for (int l : options.style_layers) t.style = t.style + StyleLoss(real_f[l], fake_f[l]);
  t.adversarial = -fake_f.back().mean();
  t.total = options.content_weight * t.content + options.style_weight * t.style +
            options.adversarial_weight * t.adversarial;
  return t;
}

}  // namespace hairgan::train
