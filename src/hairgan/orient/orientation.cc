#include "hairgan/orient/orientation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <list>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Overlap-save tiling: tiles of size × size input pixels overlap by kernel_size − 1 and each yields
// `valid` × `valid` output pixels.
struct Tiling {
  int size = 0, valid = 0, tiles_x = 0, tiles_y = 0;
};

// Summed-area table of a mask, (height + 1) × (width + 1); empty for "no mask" (every pixel
// counts as hair).
class MaskTable {
 public:
  MaskTable(int width, int height, const std::vector<uint8_t>& mask)
      : width_(width), height_(height) {
    if (mask.empty()) return;
    const int w1 = width + 1;
    sat_.assign(static_cast<size_t>(w1) * (height + 1), 0);
    for (int v = 0; v < height; ++v) {
      int32_t row = 0;
      for (int u = 0; u < width; ++u) {
        row += mask[static_cast<size_t>(v) * width + u] != 0;
        sat_[static_cast<size_t>(v + 1) * w1 + u + 1] =
            sat_[static_cast<size_t>(v) * w1 + u + 1] + row;
      }
    }
  }
  bool empty() const { return sat_.empty(); }
  // Whether the rectangle [u0, u1) × [v0, v1), grown by `margin` and clipped to the image, holds a
  // mask pixel (always true without a mask).
  bool AnyNear(int u0, int v0, int u1, int v1, int margin) const {
    if (sat_.empty()) return true;
    u0 = std::max(0, u0 - margin), v0 = std::max(0, v0 - margin);
    u1 = std::min(width_, u1 + margin), v1 = std::min(height_, v1 + margin);
    if (u0 >= u1 || v0 >= v1) return false;
    const size_t w1 = width_ + 1;
    return int64_t{sat_[v1 * w1 + u1]} - sat_[v0 * w1 + u1] - sat_[v1 * w1 + u0] +
               sat_[v0 * w1 + u0] >
           0;
  }

 private:
  int width_, height_;
  std::vector<int32_t> sat_;
};

// The tiles to compute (indices ty·tiles_x + tx): those whose valid rectangle comes within
// `margin` pixels of a mask pixel; all of them without a mask.
std::vector<int64_t> ActiveTiles(const Tiling& tiling, int width, int height, const MaskTable& mask,
                                 int margin) {
  std::vector<int64_t> active;
  const int64_t tiles = int64_t{tiling.tiles_x} * tiling.tiles_y;
  active.reserve(tiles);
  for (int64_t t = 0; t < tiles; ++t) {
    const int x0 = static_cast<int>(t % tiling.tiles_x) * tiling.valid;
    const int y0 = static_cast<int>(t / tiling.tiles_x) * tiling.valid;
    if (mask.AnyNear(x0, y0, std::min(width, x0 + tiling.valid),
                     std::min(height, y0 + tiling.valid), margin))
      active.push_back(t);
  }
  return active;
}

// Tile size: the requested one, else the DFT-friendly size (≤ 320: larger tiles leave the cache)
// whose computed tiles (ActiveTiles with `mask`) cover the smallest padded area, or one tile over
// the whole image when that is smaller.
Tiling ChooseTiling(int width, int height, int kernel_size, int requested, const MaskTable& mask,
                    int margin) {
  auto make = [&](int size) {
    Tiling t;
    t.size = size;
    t.valid = size - (kernel_size - 1);
    t.tiles_x = (width + t.valid - 1) / t.valid;
    t.tiles_y = (height + t.valid - 1) / t.valid;
    return t;
  };
  if (requested > 0) return make(requested);
  Tiling best;
  int64_t best_area = -1;
  const int largest =
      std::max(cv::getOptimalDFTSize(std::max(width, height) + kernel_size - 1), 2 * kernel_size);
  for (int size = 2 * kernel_size; size <= std::min(320, largest); ++size) {
    if (cv::getOptimalDFTSize(size) != size) continue;
    const Tiling t = make(size);
    const int64_t computed =
        mask.empty() ? int64_t{t.tiles_x} * t.tiles_y
                     : static_cast<int64_t>(ActiveTiles(t, width, height, mask, margin).size());
    const int64_t area = computed * size * size;
    if (best_area < 0 || area < best_area) {
      best = t;
      best_area = area;
    }
  }
  if (best_area < 0) best = make(largest);
  return best;
}

// The filter bank as r basis kernels: the N × k² matrix of kernel taps is factored by SVD,
// K = U·S·Vᵀ, and truncated to the r leading singular vectors whose dropped energy is at most
// basis_tolerance (relative): F_i = Σ_j coefficients[i·r + j] · (basis_j ⋆ input). With
// basis_tolerance = 0 or r ≥ N the N kernels themselves are used (coefficients = identity).
// Spectra: basis kernel j flipped and placed in the top-left corner of a size × size plane,
// transformed with cv::dft (CCS packing); convolving a tile with it and reading the result from
// (k − 1, k − 1) on gives the correlation with basis kernel j.
// With quadrature the bank holds 2N kernels: rows 0 .. N−1 the kernels of `phase`, rows N .. 2N−1
// those of phase + π/2, factored together.
struct FilterBank {
  int kernels = 0;  // N, or 2N with quadrature
  int basis = 0;
  std::vector<float> coefficients;  // [kernels · basis]
  std::vector<cv::Mat> spectra;     // [basis]
};

FilterBank ComputeBank(const OrientOptions& options, int size) {
  const int k = options.kernel_size;
  const int orientations = options.orientations;
  const int n = options.quadrature ? 2 * orientations : orientations;
  const int taps = k * k;
  cv::Mat kernels(n, taps, CV_64F);
  OrientOptions odd = options;
  odd.phase += kPi / 2;
  for (int i = 0; i < n; ++i) {
    const std::vector<float> t = i < orientations
                                     ? GaborKernel(options, kPi * i / orientations)
                                     : GaborKernel(odd, kPi * (i - orientations) / orientations);
    for (int j = 0; j < taps; ++j) kernels.at<double>(i, j) = t[j];
  }
  FilterBank bank;
  bank.kernels = n;
  cv::Mat basis_taps;  // [basis, taps]
  if (options.basis_tolerance > 0) {
    cv::Mat w, u, vt;
    cv::SVD::compute(kernels, w, u, vt);
    double total = 0;
    for (int j = 0; j < w.rows; ++j) total += w.at<double>(j) * w.at<double>(j);
    double dropped = total;
    int r = 0;
    while (r < w.rows && dropped > options.basis_tolerance * total) {
      dropped -= w.at<double>(r) * w.at<double>(r);
      ++r;
    }
    if (r < n) {
      bank.basis = std::max(r, 1);
      basis_taps = vt.rowRange(0, bank.basis).clone();
      bank.coefficients.resize(static_cast<size_t>(n) * bank.basis);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < bank.basis; ++j) {
          bank.coefficients[i * bank.basis + j] =
              static_cast<float>(u.at<double>(i, j) * w.at<double>(j));
        }
      }
    }
  }
  if (bank.basis == 0) {  // the kernels themselves
    bank.basis = n;
    basis_taps = kernels;
    bank.coefficients.assign(static_cast<size_t>(n) * n, 0.0f);
    for (int i = 0; i < n; ++i) bank.coefficients[i * n + i] = 1.0f;
  }
  bank.spectra.resize(bank.basis);
  ParallelFor(0, bank.basis, [&](int64_t j) {
    cv::Mat plane = cv::Mat::zeros(size, size, CV_32F);
    for (int r = 0; r < k; ++r) {
      for (int c = 0; c < k; ++c) {
        plane.at<float>(k - 1 - r, k - 1 - c) =
            static_cast<float>(basis_taps.at<double>(static_cast<int>(j), r * k + c));
      }
    }
    cv::dft(plane, bank.spectra[j], 0, k);  // only the first k rows are non-zero
  });
  return bank;
}

// Process-wide cache of filter banks (the estimator is called many times with the same options).
std::shared_ptr<const FilterBank> CachedBank(const OrientOptions& options, int size) {
  static std::mutex mutex;
  static std::list<std::pair<std::string, std::shared_ptr<const FilterBank>>> cache;
  char key[256];
  std::snprintf(key, sizeof(key), "%d %d %.17g %.17g %.17g %.17g %.17g %d %d", options.orientations,
                options.kernel_size, options.sigma_x, options.sigma_y, options.wavelength,
                options.phase, options.basis_tolerance, size, options.quadrature ? 1 : 0);
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it) {
      if (it->first == key) {
        cache.splice(cache.begin(), cache, it);
        return cache.front().second;
      }
    }
  }
  auto bank = std::make_shared<const FilterBank>(ComputeBank(options, size));
  std::lock_guard<std::mutex> lock(mutex);
  cache.emplace_front(key, bank);
  if (cache.size() > 8) cache.pop_back();
  return bank;
}

// One estimation pass on `input` (CV_32F, height × width): per pixel the (refined) argmax angle and
// the un-normalised V.
// Only the tiles listed in `active` (indices ty·tiles_x + tx) are computed; the others keep their
// angle and variance values.
void OrientationPass(const OrientOptions& options, const Tiling& tiling, const FilterBank& bank,
                     const std::vector<int64_t>& active, const cv::Mat& input,
                     std::vector<float>& angle, std::vector<float>& variance) {
  const int n = options.orientations;
  const int k = options.kernel_size;
  const int half = k / 2;
  const int width = input.cols, height = input.rows;
  cv::Mat padded;
  cv::copyMakeBorder(input, padded, half, tiling.tiles_y * tiling.valid + k - 1 - height - half,
                     half, tiling.tiles_x * tiling.valid + k - 1 - width - half,
                     cv::BORDER_REFLECT_101);
  const double bin = kPi / n;
  // Round-robin over tiles per worker, so that each worker reuses its buffers (no page faults).
  const int64_t tiles = static_cast<int64_t>(active.size());
  const int64_t workers = std::min<int64_t>(ThreadCount(), tiles);
  ParallelFor(0, workers, [&](int64_t worker) {
    cv::Mat tile, tile_spectrum, product;
    const int r = bank.basis;
    const int m = bank.kernels;  // n, or 2n with quadrature
    const bool direct = r == m;  // coefficients = identity: read the responses directly
    std::vector<cv::Mat> responses(r);
    std::vector<float> combined(direct ? 0 : static_cast<size_t>(m) * tiling.valid);
    std::vector<float> energy(options.quadrature ? static_cast<size_t>(n) * tiling.valid : 0);
    std::vector<const float*> rows(m), basis_rows(r);
    std::vector<float> best_value(tiling.valid), sum(tiling.valid), best_index(tiling.valid);
    for (int64_t a = worker; a < tiles; a += workers) {
      const int64_t t = active[a];
      const int x0 = static_cast<int>(t % tiling.tiles_x) * tiling.valid;
      const int y0 = static_cast<int>(t / tiling.tiles_x) * tiling.valid;
      const int valid_w = std::min(tiling.valid, width - x0);
      const int valid_h = std::min(tiling.valid, height - y0);
      padded(cv::Rect(x0, y0, tiling.size, tiling.size)).copyTo(tile);
      cv::dft(tile, tile_spectrum, 0);
      for (int j = 0; j < r; ++j) {
        cv::mulSpectrums(tile_spectrum, bank.spectra[j], product, 0);
        cv::dft(product, responses[j], cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT,
                k - 1 + valid_h);
      }
      for (int v = 0; v < valid_h; ++v) {
        for (int j = 0; j < r; ++j) basis_rows[j] = responses[j].ptr<float>(k - 1 + v) + (k - 1);
        if (direct) {
          for (int i = 0; i < m; ++i) rows[i] = basis_rows[i];
        } else {
          // F_i = Σ_j c_ij B_j on this row.
          for (int i = 0; i < m; ++i) {
            float* out = &combined[static_cast<size_t>(i) * tiling.valid];
            const float* c = &bank.coefficients[static_cast<size_t>(i) * r];
            for (int u = 0; u < valid_w; ++u) out[u] = c[0] * basis_rows[0][u];
            for (int j = 1; j < r; ++j) {
              const float cj = c[j];
              const float* b = basis_rows[j];
              for (int u = 0; u < valid_w; ++u) out[u] += cj * b[u];
            }
            rows[i] = out;
          }
        }
        if (options.quadrature) {  // F_i = sqrt(even_i² + odd_i²), the local energy
          for (int i = 0; i < n; ++i) {
            float* __restrict out = &energy[static_cast<size_t>(i) * tiling.valid];
            const float* __restrict even = rows[i];
            const float* __restrict odd = rows[n + i];
            for (int u = 0; u < valid_w; ++u)
              out[u] = std::sqrt(even[u] * even[u] + odd[u] * odd[u]);
            rows[i] = out;
          }
        }
        // Row-wise (vectorisable over u): argmax, then V² = Σ_i d(i, best)·(max(F_i, 0) − F_max)²
        // with the bin distance d = min(|i − best|, n − |i − best|)·π/n.
        // Branch-free float loops over restrict pointers, so that the compiler vectorises them
        // (the bin index is kept as a float: exact for n ≤ 1024).
        float* __restrict bv = best_value.data();
        float* __restrict bi = best_index.data();
        float* __restrict acc = sum.data();
        for (int u = 0; u < valid_w; ++u) {
          bv[u] = rows[0][u];
          bi[u] = 0.0f;
        }
        for (int i = 1; i < n; ++i) {
          const float* __restrict f = rows[i];
          const float fi = static_cast<float>(i);
          for (int u = 0; u < valid_w; ++u) {
            const bool larger = f[u] > bv[u];
            bv[u] = larger ? f[u] : bv[u];
            bi[u] = larger ? fi : bi[u];
          }
        }
        for (int u = 0; u < valid_w; ++u) acc[u] = 0.0f;
        const float nf = static_cast<float>(n);
        for (int i = 0; i < n; ++i) {
          const float* __restrict f = rows[i];
          const float fi = static_cast<float>(i);
          for (int u = 0; u < valid_w; ++u) {
            const float d = std::fabs(fi - bi[u]);
            const float distance = std::min(d, nf - d);
            const float diff = std::max(f[u], 0.0f) - std::max(bv[u], 0.0f);
            acc[u] += distance * diff * diff;
          }
        }
        const float bin_f = static_cast<float>(bin);
        for (int u = 0; u < valid_w; ++u) {
          const int best = static_cast<int>(bi[u]);
          double theta = best * bin;
          if (options.refine_peak) {
            const double left = rows[best == 0 ? n - 1 : best - 1][u];
            const double right = rows[best == n - 1 ? 0 : best + 1][u];
            const double curvature = left - 2.0 * best_value[u] + right;
            if (curvature < 0) {
              theta += std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5) * bin;
            }
          }
          if (theta < 0) theta += kPi;
          if (theta >= kPi) theta -= kPi;
          const size_t index = static_cast<size_t>(y0 + v) * width + x0 + u;
          angle[index] = static_cast<float>(theta >= kPi ? 0.0 : theta);
          variance[index] = std::sqrt(sum[u] * bin_f);
        }
      }
    }
  });
}

}  // namespace

void OrientOptions::Check() const {
  CheckArgument(orientations >= 4 && orientations <= 1024,
                "orient: orientations must be in [4, 1024], got " + std::to_string(orientations));
  CheckArgument(kernel_size >= 3 && kernel_size <= 63 && kernel_size % 2 == 1,
                "orient: kernel_size must be odd in [3, 63], got " + std::to_string(kernel_size));
  CheckArgument(sigma_x > 0 && sigma_y > 0, "orient: sigma_x and sigma_y must be > 0");
  CheckArgument(wavelength > 0, "orient: wavelength must be > 0");
  CheckArgument(mask_fill_sigma >= 0 && mask_fill_sigma <= 100,
                "orient: mask_fill_sigma must lie in [0, 100] pixels");
  CheckArgument(dog_sigma_fine > 0 && dog_sigma_coarse > dog_sigma_fine,
                "orient: need 0 < dog_sigma_fine < dog_sigma_coarse");
  CheckArgument(iterations >= 1 && iterations <= 10,
                "orient: iterations must be in [1, 10], got " + std::to_string(iterations));
  CheckArgument(confidence_low >= 0 && confidence_low < confidence_high && confidence_high <= 1,
                "orient: need 0 <= confidence_low < confidence_high <= 1");
  CheckArgument(
      normalize_quantile > 0 && normalize_quantile <= 1,
      "orient: normalize_quantile must be in (0, 1], got " + std::to_string(normalize_quantile));
  CheckArgument(
      tile_size == 0 || (tile_size >= 2 * kernel_size && tile_size <= 4096),
      "orient: tile_size must be 0 or in [2 kernel_size, 4096], got " + std::to_string(tile_size));
}

double UndirectedAngleDifference(double theta_a, double theta_b) {
  double d = std::fmod(std::fabs(theta_a - theta_b), kPi);
  return std::min(d, kPi - d);
}

std::vector<float> Luminance(const Image& image) {
  const size_t n = static_cast<size_t>(image.width) * image.height;
  std::vector<float> grey(n);
  const int c = image.channels;
  CheckArgument(c >= 1 && c <= 4, "Luminance: unsupported channel count " + std::to_string(c));
  for (size_t i = 0; i < n; ++i) {
    const float* p = &image.pixels[i * c];
    grey[i] = c >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
  }
  return grey;
}

std::vector<float> GaborKernel(const OrientOptions& options, double theta) {
  const int k = options.kernel_size;
  const int half = k / 2;
  const double s = std::sin(theta), c = std::cos(theta);
  std::vector<float> taps(static_cast<size_t>(k) * k);
  for (int r = 0; r < k; ++r) {
    for (int col = 0; col < k; ++col) {
      // Offset in y-up axes: (du, −dv).
      const double x = col - half, y = -(r - half);
      const double along = x * c + y * s;
      const double across = -x * s + y * c;
      const double envelope =
          std::exp(-0.5 * (across * across / (options.sigma_x * options.sigma_x) +
                           along * along / (options.sigma_y * options.sigma_y)));
      taps[r * k + col] = static_cast<float>(
          envelope * std::cos(2 * kPi * across / options.wavelength + options.phase));
    }
  }
  return taps;
}

namespace {

// The q-quantile of V over the mask (the whole image when the mask is empty); q = 1 is the maximum.
float VarianceQuantile(const std::vector<float>& variance, const std::vector<uint8_t>& mask,
                       double q) {
  std::vector<float> values;
  values.reserve(variance.size());
  for (size_t i = 0; i < variance.size(); ++i) {
    if (mask.empty() || mask[i]) values.push_back(variance[i]);
  }
  if (values.empty()) return 0.0f;
  const size_t rank =
      std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  return values[rank];
}

// grey inside the mask; outside, Gauss_σ(grey·M) / Gauss_σ(M) where that weight is above 1e-3,
// else the mean grey of the mask (M = the mask as 0/1).
std::vector<float> FillOutsideMask(int width, int height, const std::vector<float>& grey,
                                   const std::vector<uint8_t>& mask, double sigma) {
  const size_t pixels = grey.size();
  cv::Mat weight(height, width, CV_32F), weighted(height, width, CV_32F);
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < pixels; ++i) {
    const bool in = mask[i] != 0;
    weight.ptr<float>()[i] = in ? 1.0f : 0.0f;
    weighted.ptr<float>()[i] = in ? grey[i] : 0.0f;
    sum += in ? grey[i] : 0.0;
    count += in;
  }
  const float mean = count > 0 ? static_cast<float>(sum / count) : 0.0f;
  cv::GaussianBlur(weight, weight, cv::Size(0, 0), sigma, 0, cv::BORDER_REFLECT_101);
  cv::GaussianBlur(weighted, weighted, cv::Size(0, 0), sigma, 0, cv::BORDER_REFLECT_101);
  std::vector<float> out(grey);
  for (size_t i = 0; i < pixels; ++i) {
    if (mask[i]) continue;
    const float w = weight.ptr<float>()[i];
    out[i] = w > 1e-3f ? weighted.ptr<float>()[i] / w : mean;
  }
  return out;
}

}  // namespace

OrientationField EstimateOrientation(const OrientOptions& options, const Image& image,
                                     const std::vector<uint8_t>& mask) {
  return EstimateOrientation(options, image.width, image.height, Luminance(image), mask);
}

OrientationField EstimateOrientation(const OrientOptions& options, int width, int height,
                                     const std::vector<float>& grey,
                                     const std::vector<uint8_t>& mask) {
  options.Check();
  CheckArgument(width >= 2 && height >= 2, "EstimateOrientation: image must be at least 2x2, got " +
                                               std::to_string(width) + "x" +
                                               std::to_string(height));
  const size_t pixels = static_cast<size_t>(width) * height;
  CheckArgument(grey.size() == pixels, "EstimateOrientation: grey has " +
                                           std::to_string(grey.size()) + " values, expected " +
                                           std::to_string(pixels));
  CheckArgument(mask.empty() || mask.size() == pixels,
                "EstimateOrientation: mask has " + std::to_string(mask.size()) +
                    " values, expected " + std::to_string(pixels));
  const int k = options.kernel_size;

  // Outside the mask, the hair's own local mean (normalised convolution), so that edges where
  // the hair meets skin, clothes or background do not respond.
  std::vector<float> filled;
  const float* source = grey.data();
  if (options.mask_fill_sigma > 0 && !mask.empty()) {
    filled = FillOutsideMask(width, height, grey, mask, options.mask_fill_sigma);
    source = filled.data();
  }
  // DoG pre-filter.
  cv::Mat grey_mat(height, width, CV_32F, const_cast<float*>(source));
  cv::Mat fine, coarse;
  cv::GaussianBlur(grey_mat, fine, cv::Size(0, 0), options.dog_sigma_fine, 0,
                   cv::BORDER_REFLECT_101);
  cv::GaussianBlur(grey_mat, coarse, cv::Size(0, 0), options.dog_sigma_coarse, 0,
                   cv::BORDER_REFLECT_101);
  cv::Mat input = fine - coarse;

  // Pass k's response at a pixel depends on pass k−1 within ⌊k/2⌋ pixels: tiles farther than
  // iterations·⌊k/2⌋ from the mask cannot change the result inside it.
  static const std::vector<uint8_t> kNoMask;
  const MaskTable table(width, height, options.restrict_to_mask ? mask : kNoMask);
  const int margin = options.iterations * (k / 2);
  const Tiling tiling = ChooseTiling(width, height, k, options.tile_size, table, margin);
  const std::shared_ptr<const FilterBank> bank = CachedBank(options, tiling.size);
  const std::vector<int64_t> active = ActiveTiles(tiling, width, height, table, margin);

  OrientationField field;
  field.width = width;
  field.height = height;
  field.angle.assign(pixels, 0.0f);
  field.confidence.assign(pixels, 0.0f);
  std::vector<float> variance(pixels);
  OrientationField best = field;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    OrientationPass(options, tiling, *bank, active, input, field.angle, variance);
    const float reference = VarianceQuantile(variance, mask, options.normalize_quantile);
    const float scale = reference > 0 ? 1.0f / reference : 0.0f;
    const float low = static_cast<float>(options.confidence_low);
    const float range = static_cast<float>(options.confidence_high - options.confidence_low);
    for (size_t i = 0; i < pixels; ++i) {
      const float c = std::clamp((variance[i] * scale - low) / range, 0.0f, 1.0f);
      if (!options.keep_best_iteration || iteration == 0 || c > best.confidence[i]) {
        best.confidence[i] = c;
        best.angle[i] = field.angle[i];
      }
      field.confidence[i] = c;
      variance[i] *= scale;
    }
    if (iteration + 1 < options.iterations) {
      input =
          cv::Mat(height, width, CV_32F,
                  options.feedback == OrientOptions::Feedback::kConfidence ? field.confidence.data()
                                                                           : variance.data())
              .clone();
    }
  }
  field.angle.swap(best.angle);
  field.confidence.swap(best.confidence);
  if (!mask.empty()) {
    for (size_t i = 0; i < pixels; ++i) {
      if (!mask[i]) field.confidence[i] = 0.0f;
    }
  }
  return field;
}

}  // namespace hairgan
