#include "hairgan/photo/evaluate_masks.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/eval/reference_mask.h"
#include "hairgan/io/png.h"
#include "hairgan/photo/face.h"
#include "hairgan/photo/person_matte.h"
#include "hairgan/photo/read_photo.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

const std::string kAstronaut = std::string(HAIRGAN_EXAMPLES_DIR) + "/astronaut.png";
const std::string kMasks = HAIRGAN_HAIR_MASKS_DIR;

int64_t Count(const std::vector<uint8_t>& mask) {
  return std::accumulate(mask.begin(), mask.end(), int64_t{0});
}

EvaluateMasksOptions Tiny() {
  EvaluateMasksOptions o;
  o.photo.preset = "tiny";
  return o;
}

class EvaluateMasksDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("hairgan_evaluate_masks_" + std::to_string(getpid()));
    fs::create_directories(dir_ / "photos");
    fs::create_directories(dir_ / "masks");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Photos() const { return (dir_ / "photos").string(); }
  std::string Masks() const { return (dir_ / "masks").string(); }
  fs::path dir_;
};

TEST(MaskToPhoto, InverseOfTheAlignment) {
  // photo q ↦ model 0.5 q + (10, 20) at S = 64; model pixels [20, 40) × [30, 50) set. Bilinear
  // sampling at the centres' model positions, threshold ½: photo pixels [20, 60) × [20, 60).
  Alignment a;
  a.size = 64;
  a.scale = 0.5;
  a.translation = Eigen::Vector2d(10, 20);
  std::vector<uint8_t> mask(64 * 64, 0);
  for (int v = 30; v < 50; ++v)
    for (int u = 20; u < 40; ++u) mask[v * 64 + u] = 1;
  const std::vector<uint8_t> photo = MaskToPhoto(mask, 64, a, 150, 140);
  ASSERT_EQ(photo.size(), 150u * 140u);
  EXPECT_EQ(Count(photo), 40 * 40);
  for (int v = 0; v < 140; ++v)
    for (int u = 0; u < 150; ++u)
      ASSERT_EQ(photo[v * 150 + u], (u >= 20 && u < 60 && v >= 20 && v < 60) ? 1 : 0)
          << u << "," << v;
  // A full mask covers only the photo pixels that fall inside the S × S window: model x in
  // [0, 64) ⇔ photo x in [−20, 108), model y in [0, 64) ⇔ photo y in [−40, 88).
  const std::vector<uint8_t> full = MaskToPhoto(std::vector<uint8_t>(64 * 64, 1), 64, a, 150, 140);
  EXPECT_EQ(Count(full), 108 * 88);
  // The alignment may be of another size: the same warp at S = 128 maps onto a mask twice as fine.
  std::vector<uint8_t> fine(128 * 128, 0);
  for (int v = 60; v < 100; ++v)
    for (int u = 40; u < 80; ++u) fine[v * 128 + u] = 1;
  EXPECT_EQ(MaskToPhoto(fine, 128, a, 150, 140), photo);
  EXPECT_THROW(MaskToPhoto(mask, 63, a, 10, 10), InvalidArgument);
}

TEST(MaskToPhoto, RoundTripThroughWarpMaskToModelSpace) {
  Alignment a;
  a.size = 128;
  a.scale = 1.3;
  a.translation = Eigen::Vector2d(-20, -15);
  const int w = 120, h = 100;
  std::vector<uint8_t> disk(w * h, 0);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      disk[v * w + u] = std::hypot(u + 0.5 - 60, v + 0.5 - 55) < 30 ? 1 : 0;
  const std::vector<uint8_t> model = WarpMaskToModelSpace(disk, w, h, a, 128);
  const MaskMetrics m = CompareMasks(disk, MaskToPhoto(model, 128, a, w, h));
  EXPECT_GT(m.iou, 0.97);
}

TEST_F(EvaluateMasksDir, PngAndJsonReferences) {
  Image png(6, 4, 3, 0.0f);
  for (int c = 0; c < 3; ++c) {
    png.at(1, 1, c) = 1.0f;   // white: hair
    png.at(2, 1, c) = 0.49f;  // 125: not hair
    png.at(3, 1, c) = 0.51f;  // 130: hair
  }
  const std::string path = Masks() + "/ref.png";
  WritePng(path, png);
  const std::vector<uint8_t> m = ReadReferenceForPhoto(path, 6, 4);
  EXPECT_EQ(Count(m), 2);
  EXPECT_EQ(m[1 * 6 + 1], 1);
  EXPECT_EQ(m[1 * 6 + 3], 1);
  try {
    ReadReferenceForPhoto(path, 8, 4);
    ADD_FAILURE() << "no error for a wrong size";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("6 x 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("8 x 4"), std::string::npos) << e.what();
  }
  const std::string json = Masks() + "/ref.json";
  std::ofstream(json) << R"({"photo": "ref.jpg", "width": 6, "height": 4,
                             "hair": [[[0, 0], [3, 0], [3, 4], [0, 4]]]})";
  EXPECT_EQ(Count(ReadReferenceForPhoto(json, 6, 4)), 12);
  EXPECT_THROW(ReadReferenceForPhoto(json, 6, 5), InvalidArgument);
}

// The example photo against its hand-drawn reference at the tiny preset (S = 128; measured IoU
// 0.929, precision 0.968, recall 0.958; 0.914 / 0.948 / 0.962 at the cpu preset).
TEST(EvaluateMask, AstronautAgainstItsReference) {
  const MaskEvaluation e =
      EvaluateMask(Tiny(), kAstronaut, kMasks + "/astronaut.json", Bust::Procedural());
  ASSERT_TRUE(e.evaluated) << e.error;
  EXPECT_EQ(e.width, 512);
  EXPECT_EQ(e.height, 512);
  EXPECT_EQ(e.face_count, 1);
  EXPECT_GT(e.metrics.reference_pixels, 9000);
  EXPECT_GT(e.metrics.iou, 0.90);
  EXPECT_LT(e.metrics.iou, 0.96);
  EXPECT_GT(e.metrics.recall, 0.93);
  EXPECT_GT(e.metrics.precision, 0.94);
  EXPECT_GT(e.seconds, 0.0);
  EXPECT_GT(e.mask_seconds, 0.0);
  EXPECT_LE(e.mask_seconds, e.seconds);
}

TEST_F(EvaluateMasksDir, RowsForEveryPairAndNoFaceIsARow) {
  fs::copy_file(kAstronaut, Photos() + "/astronaut.png");
  fs::copy_file(kMasks + "/astronaut.json", Masks() + "/astronaut.json");
  // A smooth gradient: no face; its reference is a PNG of its size.
  Image gradient(200, 160, 3);
  for (int v = 0; v < 160; ++v)
    for (int u = 0; u < 200; ++u)
      for (int c = 0; c < 3; ++c) gradient.at(u, v, c) = (u + v) / 360.0f;
  WritePng(Photos() + "/gradient.png", gradient);
  WritePng(Masks() + "/gradient.png", Image(200, 160, 1, 0.0f));
  WritePng(Photos() + "/unmarked.png", gradient);  // no reference: skipped
  std::ofstream(Photos() + "/notes.txt") << "not a photo";
  const MaskEvaluationSummary s = EvaluateMasks(Tiny(), Photos(), Masks());
  ASSERT_EQ(s.photos.size(), 2u);
  EXPECT_EQ(fs::path(s.photos[0].photo_path).filename(), "astronaut.png");
  EXPECT_EQ(fs::path(s.photos[1].photo_path).filename(), "gradient.png");
  EXPECT_TRUE(s.photos[0].evaluated);
  EXPECT_FALSE(s.photos[1].evaluated);
  EXPECT_NE(s.photos[1].error.find("no face"), std::string::npos) << s.photos[1].error;
  EXPECT_EQ(s.evaluated, 1);
  EXPECT_DOUBLE_EQ(s.mean_iou, s.photos[0].metrics.iou);
  EXPECT_DOUBLE_EQ(s.min_iou, s.photos[0].metrics.iou);
  ASSERT_EQ(s.without_reference.size(), 1u);
  EXPECT_EQ(s.without_reference[0], "unmarked.png");
}

TEST_F(EvaluateMasksDir, ErrorsNameTheFolderOrFile) {
  std::ofstream(Photos() + "/lonely.jpg") << "x";
  try {
    EvaluateMasks(Tiny(), Photos(), Masks());
    ADD_FAILURE() << "no error without any pair";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("no photo in " + Photos()), std::string::npos) << e.what();
  }
  EXPECT_THROW(EvaluateMasks(Tiny(), Photos(), Masks() + "/absent"), IoError);
  EXPECT_THROW(EvaluateMasks(Tiny(), Photos() + "/absent", Masks()), IoError);
  // An unreadable photo with a reference is an error naming the photo, not a row.
  std::ofstream(Masks() + "/lonely.json") << R"({"photo": "lonely.jpg", "width": 4, "height": 4,
                                                 "hair": [[[0, 0], [4, 0], [4, 4]]]})";
  try {
    EvaluateMasks(Tiny(), Photos(), Masks());
    ADD_FAILURE() << "no error for an unreadable photo";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.path(), Photos() + "/lonely.jpg");
  }
  EvaluateMasksOptions with_mask = Tiny();
  with_mask.photo.mask_path = "m.png";
  EXPECT_THROW(with_mask.Check(), InvalidArgument);
}

// The development set (tests/data/hair_masks/README.md) from the Debian packages that setup
// installs, at the cpu preset the commands use: the automatic mask (person matte + GrabCut,
// hair_mask.h) must keep its measured IoU (bands a little below the measurement of docs/photo.md;
// a better mask raises them), and the doubtful ones must say so: grace_hopper's cap is found as
// headwear (a warning) and left out; astronaut has no warning. facereg's IoU has two outcomes
// under small changes of its input (0.50 at the cpu preset, 0.37 at paper, 0.12 when GrabCut
// gives its long black hair to the background): its band keeps the better two.
TEST(DevelopmentSet, MaskWithinBands) {
  // Lower bound on the IoU per photo.
  const std::map<std::string, double> bands = {
      {"astronaut", 0.92},   {"grace_hopper", 0.20}, {"face_swapped", 0.80}, {"227943776_1", 0.81},
      {"230501201_1", 0.87}, {"ab", 0.75},           {"ab-1", 0.67},         {"facereg", 0.35},
  };
  EvaluateMasksOptions options;
  options.photo.preset = "cpu";
  const Bust bust = Bust::Procedural();
  std::vector<MaskEvaluation> rows;
  std::map<std::string, std::string> warnings;
  for (const auto& [stem, band] : bands) {
    const std::string reference_path = kMasks + "/" + stem + ".json";
    const ReferenceMask reference = ReadReferenceMask(reference_path);
    ASSERT_TRUE(fs::exists(reference.path)) << reference.path << " is missing: install "
                                            << reference.package << " (bash scripts/setup.sh)";
    const MaskEvaluation e = EvaluateMask(options, reference.path, reference_path, bust);
    ASSERT_TRUE(e.evaluated) << stem << ": " << e.error;
    EXPECT_GE(e.metrics.iou, band) << stem;
    for (const std::string& w : e.warnings) warnings[stem] += w + "\n";
    std::printf("%-14s IoU %.3f precision %.3f recall %.3f  %.2f s (mask %.2f s, matte %.3f s)\n",
                stem.c_str(), e.metrics.iou, e.metrics.precision, e.metrics.recall, e.seconds,
                e.mask_seconds, e.matte_seconds);
    rows.push_back(e);
  }
  const MaskEvaluationSummary s = SummarizeMaskEvaluations(rows);
  std::printf("mean IoU %.3f, min %.3f over %d photos\n", s.mean_iou, s.min_iou, s.evaluated);
  EXPECT_EQ(s.evaluated, 8);
  EXPECT_GE(s.mean_iou, 0.70);
  EXPECT_NE(warnings["grace_hopper"].find("headwear suspected"), std::string::npos)
      << warnings["grace_hopper"];
  EXPECT_NE(warnings["grace_hopper"].find("it is left out and the hair sought beside the face"),
            std::string::npos)
      << warnings["grace_hopper"];
  EXPECT_EQ(warnings["astronaut"], "");
}

// Hair below the chin is kept only when it continues the hair above it in colour: the long black
// hair of facereg beside her neck (ΔE 2.6 from the hair above the chin) is kept at the default ΔE
// (the same mask as with the check off), and with a ΔE of 0 (all of it dropped) the recall falls.
TEST(DevelopmentSet, LongHairBelowTheChinKeptWhenItContinuesTheHair) {
  const std::string reference_path = kMasks + "/facereg.json";
  const ReferenceMask reference = ReadReferenceMask(reference_path);
  ASSERT_TRUE(fs::exists(reference.path)) << reference.path << ": bash scripts/setup.sh";
  const Bust bust = Bust::Procedural();
  auto evaluate = [&](double delta_e) {
    EvaluateMasksOptions options;
    options.photo.preset = "cpu";
    options.photo.mask.long_hair_delta_e = delta_e;
    const MaskEvaluation e = EvaluateMask(options, reference.path, reference_path, bust);
    EXPECT_TRUE(e.evaluated) << e.error;
    return e.metrics;
  };
  const auto standard = evaluate(HairMaskOptions().long_hair_delta_e), off = evaluate(1e9),
             none_below = evaluate(0);
  EXPECT_NEAR(standard.iou, off.iou, 1e-9);
  EXPECT_LT(none_below.recall, standard.recall - 0.02)
      << "recall " << none_below.recall << " vs " << standard.recall;
}

// A person small in a large photo: the astronaut shrunk to 0.45 (her face some 45 px wide) on a
// 1024 × 768 grey canvas, against her reference moved with her. The selfie model sees the whole
// photo as 256² input pixels, where her head is a dozen pixels: the matte is a blur and the mask
// loses the hair (measured IoU 0.000 with face_crop_widths 0; 0.466 with the shrunk photo
// resampled by PIL's Lanczos instead). Run on the square of 5 face widths around her face
// (ComputeFaceMatte), it is as good as on the photo itself (0.938; the astronaut alone: 0.939).
TEST(DevelopmentSet, SmallPersonInALargePhoto) {
  const ReferenceMask reference = ReadReferenceMask(kMasks + "/astronaut.json");
  const double scale = 0.45;
  const int width = 1024, height = 768, left = 300, top = 150;
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("hairgan_small_person_" + std::to_string(getpid()));
  fs::create_directories(dir);
  cv::Mat photo = cv::imread(kAstronaut), small;
  ASSERT_FALSE(photo.empty()) << kAstronaut;
  cv::resize(photo, small, cv::Size(), scale, scale, cv::INTER_AREA);
  cv::Mat canvas(height, width, CV_8UC3, cv::Scalar(130, 110, 90));
  small.copyTo(canvas(cv::Rect(left, top, small.cols, small.rows)));
  const std::string photo_path = (dir / "small.png").string();
  cv::imwrite(photo_path, canvas);
  // The reference moved with her, rasterised at the canvas's size.
  ReferenceMask moved = reference;
  moved.width = width;
  moved.height = height;
  for (std::vector<Polygon2d>* polygons : {&moved.hair, &moved.not_hair})
    for (Polygon2d& polygon : *polygons)
      for (Eigen::Vector2d& p : polygon) p = Eigen::Vector2d(left, top) + scale * p;
  const std::vector<uint8_t> in = RasterizeReferenceMask(moved);
  cv::Mat truth(height, width, CV_8U);
  for (int i = 0; i < width * height; ++i) truth.data[i] = in[i] ? 255 : 0;
  const std::string truth_path = (dir / "small_mask.png").string();
  cv::imwrite(truth_path, truth);
  const Bust bust = Bust::Procedural();
  auto evaluate = [&](double crop_widths) {
    EvaluateMasksOptions options;
    options.photo.preset = "cpu";
    options.photo.matte.face_crop_widths = crop_widths;
    const MaskEvaluation e = EvaluateMask(options, photo_path, truth_path, bust);
    EXPECT_TRUE(e.evaluated) << e.error;
    return e.metrics;
  };
  const MaskMetrics around_face = evaluate(PersonMatteOptions().face_crop_widths);
  const MaskMetrics whole_photo = evaluate(0);
  std::printf("small astronaut: IoU %.3f (recall %.3f) around the face, %.3f (%.3f) whole photo\n",
              around_face.iou, around_face.recall, whole_photo.iou, whole_photo.recall);
  EXPECT_GT(around_face.reference_pixels, 1500);
  EXPECT_GE(around_face.iou, 0.88);
  EXPECT_GE(around_face.recall, 0.9);
  EXPECT_LT(whole_photo.iou, 0.7);
  fs::remove_all(dir);
}

// Small faces: facereg.jpg (200 × 200, a collage whose largest face dlib boxes at 63 px only on
// the photo doubled) is found and its landmarks lie in its box; the astronaut shrunk until her
// face is under 40 px is refused with the sizes; a face above the detector's own 80 px is found
// as before.
TEST(DetectFace, SmallFacesDownTo40Pixels) {
  const ReferenceMask reference = ReadReferenceMask(kMasks + "/facereg.json");
  ASSERT_TRUE(fs::exists(reference.path)) << "install " << reference.package;
  const FaceDetection face = DetectFace({}, ReadPhoto(reference.path), reference.path);
  EXPECT_GE(face.box.Width(), 40);
  EXPECT_LT(face.box.Width(), 80);
  EXPECT_GT(face.box.left, 100);  // the top-right portrait
  EXPECT_LT(face.box.bottom, 100);
  for (const Eigen::Vector2d& p : face.landmarks) {
    EXPECT_GT(p.x(), face.box.left - 10);
    EXPECT_LT(p.x(), face.box.right + 10);
    EXPECT_GT(p.y(), face.box.top - 20);
    EXPECT_LT(p.y(), face.box.bottom + 10);
  }
  const std::string tiny =
      (fs::path(::testing::TempDir()) / ("hairgan_small_face_" + std::to_string(getpid()) + ".png"))
          .string();
  cv::Mat photo = cv::imread(kAstronaut), small;
  for (const int side : {300, 180}) {
    cv::resize(photo, small, cv::Size(side, side), 0, 0, cv::INTER_AREA);
    cv::imwrite(tiny, small);
    std::string message;
    try {
      const FaceDetection f = DetectFace({}, ReadPhoto(tiny), tiny);
      message = "found, " + std::to_string(f.box.Width()) + " px";
    } catch (const InvalidArgument& e) {
      message = std::string("InvalidArgument: ") + e.what();
    } catch (const FaceNotFound& e) {
      message = std::string("FaceNotFound: ") + e.what();
    }
    if (side == 300) {
      EXPECT_EQ(message.rfind("found, ", 0), 0u) << message;  // 88 × 300 / 512 ≈ 52 px
    } else {
      // Found on the doubled photo (37 px) but under min_face_side: refused, with the sizes.
      EXPECT_EQ(message.rfind("InvalidArgument: no face found in " + tiny + " large enough: ", 0),
                0u)
          << message;
      EXPECT_NE(message.find("pixels wide, at least 40 needed"), std::string::npos) << message;
    }
  }
  fs::remove(tiny);
}

}  // namespace
}  // namespace hairgan
