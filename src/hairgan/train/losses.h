// Losses of Hair-GANs training (paper §5.1, §5.3; DESIGN.md §6).
//
// Shapes: maps X [B, 4, S, S]; volumes Y (real) and Ỹ (fake) [B, 3, D, H, W]; discriminator
// features f^l as returned by DiscriminatorImpl::forward_features (f^0 = the volume itself,
// f^1..f^5 = the C3 outputs [B, N_l, D_l, H_l, W_l], f^6 = the score [B, 1]).
//
// Normalisation: every loss is a SUM over the elements of one sample and a MEAN over the samples of
// the batch, so its scale does not depend on the batch size. For B = 1 the content loss of layer 0
// is exactly ½‖Y − Ỹ‖².
#pragma once

#include <torch/torch.h>

#include <vector>

#include "hairgan/net/networks.h"

namespace hairgan::train {

// Content loss of one feature layer: mean over b of ½ Σ (real_b − fake_b)². real, fake: [B, ...].
torch::Tensor ContentLoss(const torch::Tensor& real, const torch::Tensor& fake);

// Gram matrices of features [B, N, ...] (N channels, M = product of the remaining sizes):
// A_b = F_b F_bᵀ with F_b the [N, M] matrix of sample b. Returns [B, N, N].
torch::Tensor GramMatrices(const torch::Tensor& features);

// Style loss of one layer: mean over b of 1/(4 N² M²) Σ_{i,j} (A_b(real) − A_b(fake))²_{ij}.
torch::Tensor StyleLoss(const torch::Tensor& real, const torch::Tensor& fake);

// WGAN-GP penalty E_b[(‖∇_Ŷ D(X, Ŷ)_b‖₂ − 1)²] at Ŷ_b = ε_b Y_b + (1 − ε_b) Ỹ_b, without λ.
// `epsilon` [B] in [0, 1]. The gradient is built with create_graph, so the penalty can be
// back-propagated into D's parameters (double back-propagation).
torch::Tensor GradientPenalty(net::Discriminator& discriminator, const torch::Tensor& maps,
                              const torch::Tensor& real, const torch::Tensor& fake,
                              const torch::Tensor& epsilon);

struct DiscriminatorLossOptions {
  double gradient_penalty_weight = 10;  // λ, ≥ 0
  void Check() const;
};

struct DiscriminatorLossTerms {
  torch::Tensor total;        // wasserstein + λ · penalty (scalar)
  torch::Tensor wasserstein;  // E[D(X, Ỹ)] − E[D(X, Y)]
  torch::Tensor penalty;      // GradientPenalty (without λ)
};

// L_D of DESIGN §6. `fake` should be detached from the generator by the caller. ε ~ U[0, 1] per
// sample is drawn from torch's default generator (seed it with torch::manual_seed), or given.
DiscriminatorLossTerms DiscriminatorLoss(net::Discriminator& discriminator,
                                         const torch::Tensor& maps, const torch::Tensor& real,
                                         const torch::Tensor& fake,
                                         const DiscriminatorLossOptions& options = {},
                                         const torch::Tensor& epsilon = {});

struct GeneratorLossOptions {
  double content_weight = 1e-2;                     // α, ≥ 0
  double style_weight = 5;                          // β, ≥ 0
  std::vector<int> content_layers = {0, 3, 6};      // indices into the features, each in [0, 6]
  std::vector<int> style_layers = {0, 1, 2, 3, 4};  // each in [0, 5]
  double adversarial_weight = 0;  // weight of −E[D(X, Ỹ)], ≥ 0 (off by default)
  void Check() const;
};

struct GeneratorLossTerms {
  torch::Tensor total;        // α·content + β·style + adversarial_weight·adversarial
  torch::Tensor content;      // Σ over content layers of ContentLoss
  torch::Tensor style;        // Σ over style layers of StyleLoss
  torch::Tensor adversarial;  // −E[D(X, Ỹ)]
};

// L*_G of DESIGN §6 on the discriminator's features. Real features carry no gradient; fake ones
// carry it back into `fake` (and the generator).
GeneratorLossTerms GeneratorLoss(net::Discriminator& discriminator, const torch::Tensor& maps,
                                 const torch::Tensor& real, const torch::Tensor& fake,
                                 const GeneratorLossOptions& options = {});

}  // namespace hairgan::train
