// 2D hair orientation and confidence from an image (DESIGN.md §7; paper §4.2 after Chai et al.
// 2012).
//
// Pipeline of EstimateOrientation, for an image of W × H pixels:
//   1. grey = luminance 0.299 R + 0.587 G + 0.114 B (RGB order, values in [0, 1]); with a mask and
//      mask_fill_sigma > 0, grey outside the mask ← Gauss_σ(grey·M) / Gauss_σ(M) (an addition to
//      the authors' method: the hair's outline against skin or background then gives no response;
//      measured in docs/orient.md);
//   2. DoG pre-filter: I_0 = Gauss(grey, dog_sigma_fine) − Gauss(grey, dog_sigma_coarse);
//   3. for k = 0 .. iterations−1:
//        F_i = max(0, Gabor_i ⋆ I_k)  for the N orientations θ_i = π·i/N, i = 0 .. N−1;
//        θ* = argmax_i F_i (refined to sub-bin precision when refine_peak, see below);
//        V  = sqrt(Σ_i d(θ_i, θ*)·(F_i − F_max)²), d = undirected angular distance in radians;
//        V ← V / V_q, V_q = the normalize_quantile-quantile of V over the mask (the whole image
//        without a mask). The authors normalise by max V (q = 1); on rendered strands a few
//        high-contrast strand edges and highlights then push most of the hair below the clamp's
//        low end, and the confidence is bright only on isolated strands (measured on cpu-preset
//        pairs: most of the mask dark for black hair). q = 0.9 keeps the confidence in proportion
//        to the image's own contrast, so dark and fair hair, renders and photos, look alike;
//        values above V_q saturate at C = 1. (V and θ* of the next iteration do not depend on
//        this scale: the Gabor responses are linear in the input.)
//        C_k = clamp((V − confidence_low) / (confidence_high − confidence_low), 0, 1);
//        "feeding back" (feedback = kVariance, the default): the next input is the normalised
//        confidence measure BEFORE the clamp, I_{k+1} = V / V_q (no DoG). feedback = kConfidence
//        feeds the clamped C_k instead, as the authors' code does; its saturation adds harmonics
//        that alias on fine regular patterns (measured on gratings of period 4.5 px after 3
//        iterations: mean error 9.2° at 20 angles, against 0.35° with kVariance and 0.65° after 1
//        iteration). The result is θ*, C of the LAST iteration, or per pixel of the iteration with
//        the highest C when keep_best_iteration.
//   4. confidence is set to 0 outside the mask (when a mask is given); angles are kept everywhere
//      they were computed (see restrict_to_mask).
// With a mask and restrict_to_mask (the default), FFT tiles whose pixels are all farther than
// iterations·⌊kernel_size/2⌋ pixels from the mask are skipped: angle and confidence there are 0.
// Inside the mask the result is the same as without skipping (pass k's response at a pixel
// depends on pass k−1 only within ⌊kernel_size/2⌋ pixels), and a photo's hair covers a fraction of
// the image (measured on examples/astronaut.png at 1024²: see bench/orient_bench.cc).
//
// Angle convention (used everywhere in orient/): θ ∈ [0, π) is an UNDIRECTED line orientation whose
// direction vector is (cos θ, sin θ) in model-space image axes, x right and **y up** (image rows go
// down, so a line running towards row+1 at column+1 has θ = 135°). θ = 0 is horizontal, θ = π/2
// vertical.
//
// Gabor kernel i (real, size kernel_size², centre at the middle tap): for a tap at pixel offset
// (du right, dv down) let a = offset·n (across the strand, n = (−sin θ_i, cos θ_i) in y-up axes)
// and b = offset·t (along the strand, t = (cos θ_i, sin θ_i)); then
//   k_i = exp(−½ (a²/σx² + b²/σy²)) · cos(2π a/λ + phase),
// so the stripes of the kernel run along θ_i: it responds most to strands of orientation θ_i.
// Low-rank bank (basis_tolerance > 0, the default): the N × kernel_size² matrix of taps is factored
// by SVD and only the r leading singular vectors are filtered; F_i is a linear combination of those
// r responses. For the default Gabor the dropped energy is 4·10⁻⁷ at r = 17 and the relative tap
// error about 6·10⁻⁴, independent of N (so N = 180 costs hardly more than N = 32).
// Filtering is correlation (like cv::filter2D) with mirrored borders, computed by overlap-save FFT
// convolution on tiles of T × T pixels (T chosen to minimise the padded area, at most 320, or
// tile_size; with a mask, the size whose computed tiles cover the least area): each tile is
// transformed once (OpenCV's real DFT), multiplied by the N cached kernel spectra and transformed
// back; the argmax and V of the tile's valid part are computed while its N responses are still in
// cache. Tiles run in parallel (core ParallelFor, --threads). Kernel spectra are cached
// process-wide per (options, T), at most 8 sets.
//
// Quadrature (quadrature = true; an addition to the authors' method): a single real kernel's
// response to strands of its own orientation swings with their phase: max(0, even ⋆ I) is largest
// on a bright strand's centre line and 0 a quarter period beside it, so on fine strand texture the
// argmax there is picked from noise and θ*, C come out striped across the hair every λ/2 pixels
// (seen on a 512² render of long straight hair: 88° on the strands, random angles at C < 0.1
// between them). The energy sqrt(even² + odd²) does not depend on the phase. The bank then holds
// 2N kernels (factored together, so r roughly doubles and so does the time). Measured on that
// render against the front-most strand's direction (dataset/pairs_test.cc, with hairgen's former
// point-to-point frizz; that test holds today's figures):
// 1 iteration, C ≥ 0.5 on 69 % of the mask instead of 42 %, and within 5° on 56 % of those instead
// of 40 % (even, 3 iterations). Feeding V back helps the rectified responses (it fills the stripes)
// but not the energy, whose V has no stripes to fill: use iterations = 1 with quadrature.
//
// Sub-bin refinement (refine_peak, on by default; an addition to the authors' method): a parabola
// through the raw responses of bins m−1, m, m+1 (circular) moves θ* by at most half a bin; it
// removes the quantisation error of π/(2N) (2.8° for N = 32). With refine_peak = false θ* = θ_m
// exactly.
//
// Memory: per worker thread N responses of one tile (N·T²·4 bytes: 10 MiB for N = 32, T = 288),
// plus a few W·H float planes.
#pragma once

#include <cstdint>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

struct OrientOptions {
  // Number of Gabor orientations over [0, π); ≥ 4. The paper uses 32, later codes 180.
  int orientations = 32;
  // Gabor kernel size in pixels (odd, 3 .. 63).
  int kernel_size = 17;
  // Gaussian width across the stripes (along the wave), pixels, > 0.
  double sigma_x = 1.8;
  // Gaussian width along the stripes (along the strand), pixels, > 0.
  double sigma_y = 2.4;
  // Wavelength of the cosine, pixels, > 0.
  double wavelength = 4.0;
  // Phase of the cosine, radians (0 = even, symmetric kernel).
  double phase = 0.0;
  // Quadrature (phase-invariant) responses: F_i = sqrt(even_i² + odd_i²) of the kernels of phase
  // and phase + π/2 (the local energy), instead of the authors' rectified F_i = max(0, even_i). See
  // the header comment; off by default because the shipped model was trained on the authors' maps.
  bool quadrature = false;
  // With a mask: before the DoG, pixels outside it are replaced by the local mean of the hair
  // around them, Gauss_σ(grey·M) / Gauss_σ(M) with σ = mask_fill_sigma pixels (normalised
  // convolution), so the outline where hair meets the face, shoulders or background gives no
  // Gabor response of its own (see the header comment). 0 = off (the authors' method), [0, 100].
  double mask_fill_sigma = 0.0;
  // DoG pre-filter: fine and coarse Gaussian σ in pixels (0 < fine < coarse).
  double dog_sigma_fine = 0.4;
  double dog_sigma_coarse = 10.0;
  // Iterations of estimation with confidence feedback (1 .. 10; the paper uses 3 to 5).
  int iterations = 3;
  // Confidence clamp: C = clamp((V − low) / (high − low), 0, 1), 0 ≤ low < high ≤ 1.
  double confidence_low = 0.01;
  double confidence_high = 0.4;
  // V is normalised by its q-quantile over the mask (the whole image without a mask), q in (0, 1];
  // 1 = the maximum, as in the authors' code. See the header comment.
  double normalize_quantile = 0.9;
  // What is fed back as the next iteration's input (see the header comment).
  enum class Feedback { kConfidence, kVariance };
  Feedback feedback = Feedback::kVariance;
  // Keep, per pixel, the angle and confidence of the iteration with the highest confidence (the
  // authors' code) instead of those of the last iteration.
  bool keep_best_iteration = false;
  // Refine the argmax to sub-bin precision with a parabola (see the header comment).
  bool refine_peak = true;
  // The N kernels are replaced by r SVD basis kernels whose dropped energy is at most this fraction
  // (see the header comment); 0 = filter with the N kernels themselves.
  double basis_tolerance = 1e-7;
  // FFT tile size in pixels (0 = automatic; else ≥ 2·kernel_size, ≤ 4096).
  int tile_size = 0;
  // With a mask, skip the tiles far from it (see the header comment).
  bool restrict_to_mask = true;

  // Throws InvalidArgument naming the field when a value is out of range.
  void Check() const;
};

// Undirected orientation per pixel, index [v·width + u], row 0 at the top.
struct OrientationField {
  int width = 0, height = 0;
  // θ ∈ [0, π) radians; line direction (cos θ, sin θ) in x right, y up (see the header comment).
  std::vector<float> angle;
  // Confidence in [0, 1] (0 outside the mask).
  std::vector<float> confidence;
};

// Luminance of an image with 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA) channels, [v·W + u].
std::vector<float> Luminance(const Image& image);

// The estimator of the header comment. `mask` is empty or holds width·height bytes (non-zero =
// hair, index [v·width + u]); throws InvalidArgument for a wrong mask size or an image under 2×2
// pixels.
OrientationField EstimateOrientation(const OrientOptions& options, const Image& image,
                                     const std::vector<uint8_t>& mask = {});
// Same on a grey image given as width·height luminance values in [0, 1].
OrientationField EstimateOrientation(const OrientOptions& options, int width, int height,
                                     const std::vector<float>& grey,
                                     const std::vector<uint8_t>& mask = {});

// The Gabor kernel of orientation θ (radians, y-up convention), kernel_size² taps, row-major with
// row 0 at the top (pixel offsets du right, dv down). For tests and inspection.
std::vector<float> GaborKernel(const OrientOptions& options, double theta);

// Undirected angular difference |θa − θb| folded into [0, π/2] (radians).
double UndirectedAngleDifference(double theta_a, double theta_b);

}  // namespace hairgan
