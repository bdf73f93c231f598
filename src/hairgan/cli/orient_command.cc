// `hairgan orient IMAGE --mask MASK -o DIR`: orientation maps of a picture (orient/, DESIGN.md §7).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/picture_size.h"
#include "hairgan/io/png.h"
#include "hairgan/orient/direction.h"
#include "hairgan/orient/lab_maps.h"
#include "hairgan/orient/orientation.h"

namespace hairgan::cli {
namespace {

struct OrientArgs {
  std::string image, mask, output, reference, depth;
  OrientOptions orient;
  DiffuseOptions diffuse;
  std::string feedback = "variance";
  bool quiet = false;
};

// Reads a picture with OpenCV (any format it knows); `flags` as for cv::imread.
cv::Mat ReadPicture(const std::string& path, int flags, const char* what) {
  if (!std::filesystem::exists(path)) throw IoError(path + ": no such file (" + what + ")");
  CheckPictureHeaderSize(ReadFileBytes(path), path);  // IoError for a folder
  cv::Mat picture;
  try {
    picture = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    throw FormatError(path, -1, std::string("cannot decode the ") + what + ": " + e.err);
  }
  if (picture.empty()) throw FormatError(path, -1, std::string("cannot decode the ") + what);
  return picture;
}

void CheckSize(const cv::Mat& picture, const cv::Mat& image, const std::string& path) {
  if (picture.cols != image.cols || picture.rows != image.rows) {
    throw InvalidArgument(path + ": size " + std::to_string(picture.cols) + "x" +
                          std::to_string(picture.rows) + " differs from the image's " +
                          std::to_string(image.cols) + "x" + std::to_string(image.rows));
  }
}

void RunOrient(OrientArgs& args) {
  CheckArgument(args.feedback == "variance" || args.feedback == "confidence",
                "--feedback must be 'variance' or 'confidence', got '" + args.feedback + "'");
  args.orient.feedback = args.feedback == "variance" ? OrientOptions::Feedback::kVariance
                                                     : OrientOptions::Feedback::kConfidence;
  args.orient.Check();
  args.diffuse.Check();
  // The picture, BGR → RGB floats in [0, 1].
  const cv::Mat bgr = ReadPicture(args.image, cv::IMREAD_COLOR, "image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  const int w = rgb.cols, h = rgb.rows;
  const size_t n = static_cast<size_t>(w) * h;
  Image image(w, h, 3);
  for (int v = 0; v < h; ++v) {
    const uint8_t* row = rgb.ptr<uint8_t>(v);
    for (int i = 0; i < w * 3; ++i)
      image.pixels[static_cast<size_t>(v) * w * 3 + i] = row[i] / 255.0f;
  }
  // The hair mask: grey > 127.
  const cv::Mat mask_picture = ReadPicture(args.mask, cv::IMREAD_GRAYSCALE, "mask");
  CheckSize(mask_picture, bgr, args.mask);
  std::vector<uint8_t> mask(n);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u)
      mask[static_cast<size_t>(v) * w + u] = mask_picture.at<uint8_t>(v, u) > 127;
  }
  // The reference growth direction: encoded like Ori.png (R = (dx+1)/2, G = (dy+1)/2, y up);
  // R = G = 0 means none there. Default: hair grows down, (0, −1).
  DirectionField reference(w, h);
  if (!args.reference.empty()) {
    const cv::Mat ref = ReadPicture(args.reference, cv::IMREAD_COLOR, "reference");
    CheckSize(ref, bgr, args.reference);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const cv::Vec3b p = ref.at<cv::Vec3b>(v, u);  // B, G, R
        if (p[2] == 0 && p[1] == 0) continue;
        const size_t i = static_cast<size_t>(v) * w + u;
        reference.dx[i] = 2.0f * p[2] / 255.0f - 1.0f;
        reference.dy[i] = 2.0f * p[1] / 255.0f - 1.0f;
      }
    }
  }
  std::vector<float> depth;
  if (!args.depth.empty()) {
    const cv::Mat depth_picture = ReadPicture(args.depth, cv::IMREAD_GRAYSCALE, "depth");
    CheckSize(depth_picture, bgr, args.depth);
    depth.resize(n);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        depth[static_cast<size_t>(v) * w + u] = depth_picture.at<uint8_t>(v, u) / 255.0f;
      }
    }
  }

  Progress progress("orient", 4, args.quiet);
  const OrientationField field = EstimateOrientation(args.orient, image, mask);
  progress.Advance();
  const DirectionField directed = ResolveAmbiguity(field, reference, 0.0f, -1.0f);
  progress.Advance();
  const DirectionField filled = DiffuseDirections(args.diffuse, directed, mask);
  progress.Advance();
  const Maps x = EncodeMaps(filled, mask, depth);

  MakeDirectories(args.output);
  const std::filesystem::path out(args.output);
  Maps lab = x;
  if (depth.empty()) {  // Ori.png and Conf.png only
    lab.channels = 3;
    lab.data.resize(3 * n);
  }
  WriteLabMaps(args.output, lab);
  WritePng((out / "orientation_view.png").string(), DirectionColorView(filled, mask));
  WritePng((out / "orientation_raw_view.png").string(), OrientationColorView(field, mask));
  WriteMapsNpy((out / "x.npy").string(), x);
  progress.Advance();
  progress.Finish();
  size_t hair = 0;
  double confidence = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!mask[i]) continue;
    ++hair;
    confidence += field.confidence[i];
  }
  std::printf(
      "orient: %dx%d, %zu hair pixels, mean confidence %.3f; wrote %s/{Ori.png, Conf.png%s, "
      "orientation_view.png, orientation_raw_view.png, x.npy}\n",
      w, h, hair, hair ? confidence / hair : 0.0, args.output.c_str(),
      depth.empty() ? "" : ", Depth.png");
}

}  // namespace

void AddOrientCommand(CLI::App& app) {
  auto args = std::make_shared<OrientArgs>();
  CLI::App* cmd = app.add_subcommand(
      "orient",
      "2D hair orientation and confidence of a picture (Gabor filter bank, DESIGN.md 7) -> the "
      "network input X in the lab layout (Ori.png R=(dx+1)/2 G=(dy+1)/2 with y up, Conf.png), "
      "colour views (hue = direction, value = confidence) and x.npy (uint8 [4, H, W])");
  cmd->add_option("image", args->image, "Input picture (any format OpenCV reads; RGB -> luminance)")
      ->required();
  cmd->add_option("--mask", args->mask, "Hair mask picture, same size (grey > 127 = hair)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output folder (created if needed)")->required();
  cmd->add_option("--reference", args->reference,
                  "Reference growth directions, same size, encoded like Ori.png (R=(dx+1)/2, "
                  "G=(dy+1)/2, y up; R=G=0: none). Default: hair grows down (0,-1)");
  cmd->add_option("--depth", args->depth,
                  "Bust depth picture (grey, 0..255 -> X channel 3; also written as Depth.png). "
                  "Default: channel 3 = 0");
  cmd->add_option("--iterations", args->orient.iterations,
                  "Estimation iterations with confidence feedback (1..10)")
      ->capture_default_str();
  cmd->add_option("--orientations", args->orient.orientations,
                  "Gabor orientations over [0, 180 deg) (4..1024)")
      ->capture_default_str();
  cmd->add_option("--kernel-size", args->orient.kernel_size, "Gabor kernel size, pixels (odd)")
      ->capture_default_str();
  cmd->add_option("--sigma-x", args->orient.sigma_x, "Gabor sigma across the stripes, pixels")
      ->capture_default_str();
  cmd->add_option("--sigma-y", args->orient.sigma_y, "Gabor sigma along the stripes, pixels")
      ->capture_default_str();
  cmd->add_option("--wavelength", args->orient.wavelength, "Gabor wavelength, pixels")
      ->capture_default_str();
  cmd->add_option("--dog-fine", args->orient.dog_sigma_fine, "DoG fine sigma, pixels")
      ->capture_default_str();
  cmd->add_option("--dog-coarse", args->orient.dog_sigma_coarse, "DoG coarse sigma, pixels")
      ->capture_default_str();
  cmd->add_option("--confidence-low", args->orient.confidence_low,
                  "Confidence clamp: C = (V - low)/(high - low), low in [0, 1)")
      ->capture_default_str();
  cmd->add_option("--confidence-high", args->orient.confidence_high,
                  "Confidence clamp upper end, (low, 1]")
      ->capture_default_str();
  cmd->add_option("--feedback", args->feedback,
                  "What the next iteration filters: 'variance' (normalised V before the clamp) or "
                  "'confidence' (clamped C, the authors' choice)")
      ->capture_default_str();
  cmd->add_flag(
      "--quadrature", args->orient.quadrature,
      "Phase-invariant Gabor energy sqrt(even^2 + odd^2) instead of max(0, even): no "
      "stripes between strands; use with --iterations 1 (not what the shipped model saw)");
  cmd->add_option("--mask-fill", args->orient.mask_fill_sigma,
                  "With --mask: replace the pixels outside it by the hair's local mean (Gaussian "
                  "of this sigma, pixels) so the hair's outline gives no response; 0 = off (not "
                  "what the shipped model saw)")
      ->capture_default_str();
  cmd->add_flag("--keep-best-iteration", args->orient.keep_best_iteration,
                "Keep per pixel the iteration with the highest confidence (default: the last)");
  cmd->add_option("--min-confidence", args->diffuse.min_confidence,
                  "Hair pixels below this confidence get their direction by diffusion, [0, 1]")
      ->capture_default_str();
  cmd->add_option("--sweeps", args->diffuse.sweeps_per_level,
                  "Diffusion relaxation sweeps per pyramid level")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->callback([args]() { RunOrient(*args); });
}

}  // namespace hairgan::cli
