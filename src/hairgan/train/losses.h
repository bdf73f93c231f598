// Hair-GANs losses (paper §5.1, DESIGN.md §6).
//
// Shapes: X maps [B, 4, S, S]; Y (truth) and Ỹ (generated) volumes [B, 3, D, H, W]; discriminator
// features f^0..f^6 as net::DiscriminatorFeatures (f^0 = the volume itself, f^1..f^5 the five C3
// outputs [B, C_l, D_l, H_l, W_l], f^6 the score [B, 1]).
//
// Every loss is normalised per sample: a sum over the elements of one sample, then the mean over
// the batch, so its scale does not depend on the batch size.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "hairgan/net/networks.h"

namespace hairgan::train {

struct LossOptions {
  double lambda_gp = 10.0;  // gradient-penalty weight λ
  double alpha = 1e-2;      // content weight α
  double beta = 5.0;        // style weight β (β/α = 5e2 in the paper)
  double adversarial = 0.0;  // weight of the optional −E[D(Ỹ)] term (off, as in the authors' code)
  std::vector<int> content_layers = {0, 3, 6};
  std::vector<int> style_layers = {0, 1, 2, 3, 4};
  void Check() const;
};

// L^l_content = ½ Σ_{ik} (f_ik(Y) − f_ik(Ỹ))², per sample, averaged over the batch.
torch::Tensor ContentLoss(const torch::Tensor& real_features, const torch::Tensor& fake_features);
// Gram matrix per sample: F [B, N, ...] → A [B, N, N], A_ij = Σ_k F_ik F_jk.
torch::Tensor GramMatrix(const torch::Tensor& features);
// L^l_style = 1/(4 N² M²) Σ_ij (A_ij(Y) − A_ij(Ỹ))², per sample, averaged over the batch;
// N = channels, M = elements per channel.
torch::Tensor StyleLoss(const torch::Tensor& real_features, const torch::Tensor& fake_features);

// E[(‖∇_Ŷ D(Ŷ, P(X))‖₂ − 1)²] at Ŷ = εY + (1 − ε)Ỹ with ε [B] in [0, 1] (one per sample). Built
// with create_graph so that the penalty back-propagates into D's parameters (double backprop).
torch::Tensor GradientPenalty(net::Discriminator& discriminator, const torch::Tensor& maps,
                              const torch::Tensor& real, const torch::Tensor& fake,
                              const torch::Tensor& epsilon);

struct DiscriminatorLoss {
  torch::Tensor total;     // L_D = E[D(Ỹ)] − E[D(Y)] + λ·GP
  double wasserstein = 0;  // E[D(Y)] − E[D(Ỹ)] (the critic's distance estimate)
  double gradient_penalty = 0;
};
// `fake` must be detached from the generator by the caller.
DiscriminatorLoss ComputeDiscriminatorLoss(const LossOptions& options,
                                           net::Discriminator& discriminator,
                                           const torch::Tensor& maps, const torch::Tensor& real,
                                           const torch::Tensor& fake, const torch::Tensor& epsilon);

struct GeneratorLoss {
  torch::Tensor total;     // α Σ content + β Σ style (+ adversarial weight · −E[D(Ỹ)])
  double content = 0;      // Σ_l L^l_content (unweighted)
  double style = 0;        // Σ_l L^l_style (unweighted)
  double adversarial = 0;  // −E[D(Ỹ)]
};
// `fake` carries the generator's graph; gradients flow through D's features into G.
GeneratorLoss ComputeGeneratorLoss(const LossOptions& options, net::Discriminator& discriminator,
                                   const torch::Tensor& maps, const torch::Tensor& real,
                                   const torch::Tensor& fake);

}  // namespace hairgan::train
