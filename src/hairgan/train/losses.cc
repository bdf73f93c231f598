#include "hairgan/train/losses.h"

#include "hairgan/core/errors.h"

namespace hairgan::train {

void LossOptions::Check() const {
  CheckArgument(lambda_gp >= 0 && alpha >= 0 && beta >= 0 && adversarial >= 0,
                "loss weights must be non-negative");
  for (int l : content_layers) CheckArgument(l >= 0 && l <= 6, "content layers must be in 0..6");
  for (int l : style_layers) CheckArgument(l >= 0 && l <= 5, "style layers must be in 0..5");
}

torch::Tensor ContentLoss(const torch::Tensor& real, const torch::Tensor& fake) {
  const int64_t b = fake.size(0);
  return 0.5 * (real - fake).pow(2).reshape({b, -1}).sum(1).mean();
}

torch::Tensor GramMatrix(const torch::Tensor& features) {
  const int64_t b = features.size(0), n = features.size(1);
  const torch::Tensor f = features.reshape({b, n, -1});
  return torch::bmm(f, f.transpose(1, 2));
}

torch::Tensor StyleLoss(const torch::Tensor& real, const torch::Tensor& fake) {
  const int64_t b = fake.size(0), n = fake.size(1);
  const double m = static_cast<double>(fake.numel() / (b * n));
  const torch::Tensor diff = GramMatrix(real) - GramMatrix(fake);
  return diff.pow(2).reshape({b, -1}).sum(1).mean() / (4.0 * n * n * m * m);
}

torch::Tensor GradientPenalty(net::Discriminator& d, const torch::Tensor& maps,
                              const torch::Tensor& real, const torch::Tensor& fake,
                              const torch::Tensor& epsilon) {
  const torch::Tensor e = epsilon.reshape({-1, 1, 1, 1, 1}).to(real.dtype());
  const torch::Tensor mixed = (e * real + (1 - e) * fake).detach().requires_grad_(true);
  const torch::Tensor score = d->forward(maps, mixed);
  const torch::Tensor grad = torch::autograd::grad({score.sum()}, {mixed}, /*grad_outputs=*/{},
                                                   /*retain_graph=*/true, /*create_graph=*/true)[0];
  const torch::Tensor norm = grad.reshape({grad.size(0), -1}).norm(2, 1);
  return (norm - 1).pow(2).mean();
}

DiscriminatorLoss ComputeDiscriminatorLoss(const LossOptions& o, net::Discriminator& d,
                                           const torch::Tensor& maps, const torch::Tensor& real,
                                           const torch::Tensor& fake,
                                           const torch::Tensor& epsilon) {
  const torch::Tensor real_score = d->forward(maps, real).mean();
  const torch::Tensor fake_score = d->forward(maps, fake).mean();
  DiscriminatorLoss out;
  torch::Tensor total = fake_score - real_score;
  if (o.lambda_gp > 0) {
    const torch::Tensor gp = GradientPenalty(d, maps, real, fake, epsilon);
    out.gradient_penalty = gp.item<double>();
    total = total + o.lambda_gp * gp;
  }
  out.total = total;
  out.wasserstein = (real_score - fake_score).item<double>();
  return out;
}

GeneratorLoss ComputeGeneratorLoss(const LossOptions& o, net::Discriminator& d,
                                   const torch::Tensor& maps, const torch::Tensor& real,
                                   const torch::Tensor& fake) {
  net::DiscriminatorFeatures fr, ff;
  {
    // The real features are targets only: no graph for them.
    torch::NoGradGuard no_grad;
    fr = d->forward_features(maps, real);
  }
  ff = d->forward_features(maps, fake);
  GeneratorLoss out;
  torch::Tensor content = torch::zeros({}, fake.options());
  for (int l : o.content_layers) content = content + ContentLoss(fr[l], ff[l]);
  torch::Tensor style = torch::zeros({}, fake.options());
  for (int l : o.style_layers) style = style + StyleLoss(fr[l], ff[l]);
  torch::Tensor total = o.alpha * content + o.beta * style;
  const torch::Tensor adversarial = -ff[6].mean();
  if (o.adversarial > 0) total = total + o.adversarial * adversarial;
  out.total = total;
  out.content = content.item<double>();
  out.style = style.item<double>();
  out.adversarial = adversarial.item<double>();
  return out;
}

}  // namespace hairgan::train
