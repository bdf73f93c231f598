#include "hairgan/orient/orientation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A bank of kernel spectra for one padded size P: kernel i flipped and placed in the top-left
// corner of a P×P plane, transformed with cv::dft (CCS packing). Convolving the padded input with
// it and cropping at (kernel_size − 1, kernel_size − 1) gives the correlation with kernel i.
class GaborSpectra {
 public:
  GaborSpectra(const OrientOptions& options, int padded) : options_(options), padded_(padded) {
    const int n = options.orientations;
    const int64_t bytes = int64_t{n} * padded * padded * static_cast<int64_t>(sizeof(float));
    cached_ = bytes <= options.spectra_cache_bytes;
    if (cached_) {
      spectra_.resize(n);
      ParallelFor(0, n, [&](int64_t i) { spectra_[i] = Compute(static_cast<int>(i)); });
    }
  }
  // The spectrum of kernel i (computed now when not cached).
  cv::Mat Get(int i) const { return cached_ ? spectra_[i] : Compute(i); }

 private:
  cv::Mat Compute(int i) const {
    const int k = options_.kernel_size;
    const std::vector<float> taps = GaborKernel(options_, kPi * i / options_.orientations);
    cv::Mat plane = cv::Mat::zeros(padded_, padded_, CV_32F);
    for (int r = 0; r < k; ++r) {
      for (int c = 0; c < k; ++c) plane.at<float>(k - 1 - r, k - 1 - c) = taps[r * k + c];
    }
    cv::Mat spectrum;
    cv::dft(plane, spectrum, 0, k);  // only the first k rows are non-zero
    return spectrum;
  }

  OrientOptions options_;
  int padded_;
  bool cached_ = false;
  std::vector<cv::Mat> spectra_;
};

// Responses F_i (raw, before clamping) of the bank to `input` (CV_32F, H×W).
void FilterBank(const OrientOptions& options, const GaborSpectra& spectra, int padded,
                const cv::Mat& input, std::vector<cv::Mat>& responses) {
  const int k = options.kernel_size;
  const int half = k / 2;
  const int h = input.rows, w = input.cols;
  cv::Mat padded_input;
  cv::copyMakeBorder(input, padded_input, half, padded - h - half, half, padded - w - half,
                     cv::BORDER_REFLECT_101);
  cv::Mat input_spectrum;
  cv::dft(padded_input, input_spectrum, 0);
  responses.resize(options.orientations);
  ParallelFor(0, options.orientations, [&](int64_t i) {
    cv::Mat product, out;
    cv::mulSpectrums(input_spectrum, spectra.Get(static_cast<int>(i)), product, 0);
    cv::dft(product, out, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT, h + k - 1);
    responses[i] = out(cv::Rect(k - 1, k - 1, w, h)).clone();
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
  CheckArgument(dog_sigma_fine > 0 && dog_sigma_coarse > dog_sigma_fine,
                "orient: need 0 < dog_sigma_fine < dog_sigma_coarse");
  CheckArgument(iterations >= 1 && iterations <= 10,
                "orient: iterations must be in [1, 10], got " + std::to_string(iterations));
  CheckArgument(confidence_low >= 0 && confidence_low < confidence_high && confidence_high <= 1,
                "orient: need 0 <= confidence_low < confidence_high <= 1");
  CheckArgument(spectra_cache_bytes >= 0, "orient: spectra_cache_bytes must be >= 0");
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
  const int n = options.orientations;
  const int k = options.kernel_size;

  // DoG pre-filter.
  cv::Mat grey_mat(height, width, CV_32F, const_cast<float*>(grey.data()));
  cv::Mat fine, coarse;
  cv::GaussianBlur(grey_mat, fine, cv::Size(0, 0), options.dog_sigma_fine, 0,
                   cv::BORDER_REFLECT_101);
  cv::GaussianBlur(grey_mat, coarse, cv::Size(0, 0), options.dog_sigma_coarse, 0,
                   cv::BORDER_REFLECT_101);
  cv::Mat input = fine - coarse;

  const int padded = cv::getOptimalDFTSize(std::max(width, height) + k - 1);
  const GaborSpectra spectra(options, padded);

  // Angular distance between bins, in radians.
  std::vector<float> bin_distance(static_cast<size_t>(n) * n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      bin_distance[a * n + b] =
          static_cast<float>(UndirectedAngleDifference(kPi * a / n, kPi * b / n));
    }
  }

  OrientationField field;
  field.width = width;
  field.height = height;
  field.angle.assign(pixels, 0.0f);
  field.confidence.assign(pixels, 0.0f);
  std::vector<float> variance(pixels);
  OrientationField best = field;
  std::vector<cv::Mat> responses;
  const double bin = kPi / n;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    FilterBank(options, spectra, padded, input, responses);
    ParallelFor(0, height, [&](int64_t v) {
      std::vector<const float*> rows(n);
      for (int i = 0; i < n; ++i) rows[i] = responses[i].ptr<float>(static_cast<int>(v));
      for (int u = 0; u < width; ++u) {
        int best = 0;
        float best_response = rows[0][u];
        for (int i = 1; i < n; ++i) {
          if (rows[i][u] > best_response) {
            best_response = rows[i][u];
            best = i;
          }
        }
        const float f_max = std::max(best_response, 0.0f);
        const float* distance = &bin_distance[static_cast<size_t>(best) * n];
        double sum = 0;
        for (int i = 0; i < n; ++i) {
          const float diff = std::max(rows[i][u], 0.0f) - f_max;
          sum += distance[i] * diff * diff;
        }
        double theta = best * bin;
        if (options.refine_peak) {
          const double left = rows[(best + n - 1) % n][u], right = rows[(best + 1) % n][u];
          const double curvature = left - 2.0 * best_response + right;
          if (curvature < 0) {
            const double offset = std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
            theta += offset * bin;
          }
        }
        theta = std::fmod(theta + kPi, kPi);
        const size_t index = static_cast<size_t>(v) * width + u;
        field.angle[index] = static_cast<float>(theta >= kPi ? 0.0 : theta);
        variance[index] = static_cast<float>(std::sqrt(sum));
      }
    });
    float max_variance = 0.0f;
    for (size_t i = 0; i < pixels; ++i) {
      if (mask.empty() || mask[i]) max_variance = std::max(max_variance, variance[i]);
    }
    const float scale = max_variance > 0 ? 1.0f / max_variance : 0.0f;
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
