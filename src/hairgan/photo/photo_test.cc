#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/model_space.h"
#include "hairgan/io/png.h"
#include "hairgan/photo/align.h"
#include "hairgan/photo/face.h"
#include "hairgan/photo/growth_prior.h"
#include "hairgan/photo/photo_to_maps.h"
#include "hairgan/photo/read_photo.h"
#include "hairgan/photo/user_mask.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

const std::string kAstronaut = std::string(HAIRGAN_EXAMPLES_DIR) + "/astronaut.png";

const Bust& TestBust() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "hairgan_photo_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

void WriteBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

template <typename F>
std::string ErrorMessage(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// The whole chain on the astronaut at the cpu preset, once per process.
const PhotoResult& Astronaut() {
  static const PhotoResult result = PhotoToMaps(PhotoOptions{}, kAstronaut, TestBust());
  return result;
}

// The astronaut with `mask` (S × S) as the user's aligned-space mask file `name`. She is 512 × 512
// = S herself, so an unmarked mask of that size would be the photo's: the aligned space is said.
PhotoResult AstronautWithAlignedMask(const Image& mask, const std::string& name) {
  const std::string path = TempPath(name);
  WritePng(path, mask);
  PhotoOptions options;
  options.mask_path = path;
  options.mask_space = MaskSpace::kAligned;
  return PhotoToMaps(options, kAstronaut, TestBust());
}

double Fraction(const std::vector<uint8_t>& mask) {
  size_t n = 0;
  for (uint8_t m : mask) n += m != 0;
  return static_cast<double>(n) / mask.size();
}

TEST(ReadPhoto, AstronautIsRgbInUnitRange) {
  const Image photo = ReadPhoto(kAstronaut);
  EXPECT_EQ(photo.width, 512);
  EXPECT_EQ(photo.height, 512);
  EXPECT_EQ(photo.channels, 3);
  // Colour order RGB: the suit's US flag patch aside, the picture is dominated by the orange suit
  // (red > blue on average).
  double r = 0, b = 0;
  for (size_t i = 0; i < photo.pixels.size(); i += 3) {
    r += photo.pixels[i];
    b += photo.pixels[i + 2];
  }
  EXPECT_GT(r, 1.1 * b);
  // Same samples as OpenCV's own decode, channels swapped.
  const cv::Mat bgr = cv::imread(kAstronaut, cv::IMREAD_COLOR);
  EXPECT_FLOAT_EQ(photo.at(100, 200, 0), bgr.at<cv::Vec3b>(200, 100)[2] / 255.0f);
  EXPECT_FLOAT_EQ(photo.at(100, 200, 2), bgr.at<cv::Vec3b>(200, 100)[0] / 255.0f);
}

TEST(ReadPhoto, AppliesExifOrientation) {
  // 64 × 32 picture, left half white; an APP1 Exif segment with Orientation = 6 ("rotate 90° CW
  // to display") inserted after SOI. Displayed: 32 wide, 64 high, the white half on top.
  cv::Mat picture(32, 64, CV_8UC3, cv::Scalar(0, 0, 0));
  picture(cv::Rect(0, 0, 32, 32)).setTo(cv::Scalar(255, 255, 255));
  std::vector<uint8_t> jpeg;
  cv::imencode(".jpg", picture, jpeg, {cv::IMWRITE_JPEG_QUALITY, 95});
  const std::vector<uint8_t> app1 = {
      0xFF, 0xE1, 0x00, 0x22, 'E',  'x',  'i',  'f',  0,    0,  // marker, length 34, "Exif\0\0"
      'M',  'M',  0x00, 0x2A, 0x00, 0x00, 0x00, 0x08,           // TIFF header, IFD at 8
      0x00, 0x01,                                               // one entry
      0x01, 0x12, 0x00, 0x03, 0x00, 0x00, 0x00, 0x01, 0x00, 0x06, 0x00, 0x00,  // Orientation = 6
      0x00, 0x00, 0x00, 0x00};                                                 // no next IFD
  jpeg.insert(jpeg.begin() + 2, app1.begin(), app1.end());
  const std::string path = TempPath("exif6.jpg");
  WriteBytes(path, jpeg);
  const Image photo = ReadPhoto(path);
  ASSERT_EQ(photo.width, 32);
  ASSERT_EQ(photo.height, 64);
  EXPECT_GT(photo.at(16, 10, 0), 0.9f);
  EXPECT_LT(photo.at(16, 54, 0), 0.1f);
}

TEST(ReadPhoto, TruncatedFilesNameTheFile) {
  const std::vector<uint8_t> png = ReadFileBytes(kAstronaut);
  const std::string png_path = TempPath("truncated.png");
  WriteBytes(png_path, std::vector<uint8_t>(png.begin(), png.begin() + png.size() / 2));
  EXPECT_NE(ErrorMessage([&] { ReadPhoto(png_path); }).find(png_path), std::string::npos);

  std::vector<uint8_t> jpeg;
  cv::imencode(".jpg", cv::imread(kAstronaut), jpeg);
  const std::string jpeg_path = TempPath("truncated.jpg");
  WriteBytes(jpeg_path, std::vector<uint8_t>(jpeg.begin(), jpeg.begin() + jpeg.size() * 2 / 3));
  const std::string message = ErrorMessage([&] { ReadPhoto(jpeg_path); });
  EXPECT_NE(message.find(jpeg_path), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  // The complete JPEG reads.
  const std::string full_path = TempPath("full.jpg");
  WriteBytes(full_path, jpeg);
  EXPECT_EQ(ReadPhoto(full_path).width, 512);

  const std::string missing = TempPath("does_not_exist.png");
  EXPECT_THROW(ReadPhoto(missing), IoError);
}

TEST(ReadPhoto, OversizedHeadersAndFoldersAreRefusedByName) {
  // A PNG whose IHDR claims 12000 x 9000 pixels (108 million, over the 100 million limit).
  std::vector<uint8_t> png = ReadFileBytes(kAstronaut);
  const uint8_t png_size[8] = {0, 0, 0x2E, 0xE0, 0, 0, 0x23, 0x28};  // 12000, 9000 big-endian
  std::copy(png_size, png_size + 8, png.begin() + 16);
  const std::string png_path = TempPath("oversized.png");
  WriteBytes(png_path, png);
  EXPECT_EQ(ErrorMessage([&] { ReadPhoto(png_path); }),
            png_path +
                ": PNG picture of 12000 x 9000 pixels is larger than hairgan's limit of "
                "100000000 pixels");

  // A real JPEG whose start-of-frame claims 20000 x 20000 pixels (height first in the segment).
  std::vector<uint8_t> jpeg;
  cv::imencode(".jpg", cv::Mat(32, 64, CV_8UC3, cv::Scalar(10, 20, 30)), jpeg);
  size_t sof = 2;
  while (sof + 1 < jpeg.size() && !(jpeg[sof] == 0xFF && jpeg[sof + 1] == 0xC0)) ++sof;
  ASSERT_LT(sof + 9, jpeg.size());
  ASSERT_EQ(jpeg[sof + 5] * 256 + jpeg[sof + 6], 32);
  ASSERT_EQ(jpeg[sof + 7] * 256 + jpeg[sof + 8], 64);
  const std::string jpeg_ok = TempPath("small.jpg");
  WriteBytes(jpeg_ok, jpeg);
  EXPECT_EQ(ReadPhoto(jpeg_ok).width, 64);
  const uint8_t jpeg_size[4] = {0x4E, 0x20, 0x4E, 0x20};  // 20000, 20000
  std::copy(jpeg_size, jpeg_size + 4, jpeg.begin() + sof + 5);
  const std::string jpeg_path = TempPath("oversized.jpg");
  WriteBytes(jpeg_path, jpeg);
  EXPECT_EQ(ErrorMessage([&] { ReadPhoto(jpeg_path); }),
            jpeg_path +
                ": JPEG picture of 20000 x 20000 pixels is larger than hairgan's limit "
                "of 100000000 pixels");

  const std::string folder = TempPath("a_folder");
  fs::create_directories(folder);
  EXPECT_EQ(ErrorMessage([&] { ReadPhoto(folder); }), folder + ": is a folder, not a file");
  EXPECT_THROW(ReadPhoto(folder), IoError);
}

TEST(DetectFace, AstronautHasOnePlausibleFace) {
  const FaceDetection face = DetectFace({}, ReadPhoto(kAstronaut), kAstronaut);
  EXPECT_EQ(face.face_count, 1);
  ASSERT_EQ(face.landmarks.size(), 68u);
  Eigen::Vector2d eye_a = Eigen::Vector2d::Zero(), eye_b = Eigen::Vector2d::Zero();
  for (int i = 36; i < 42; ++i) eye_a += face.landmarks[i] / 6;
  for (int i = 42; i < 48; ++i) eye_b += face.landmarks[i] / 6;
  const Eigen::Vector2d mouth = 0.5 * (face.landmarks[48] + face.landmarks[54]);
  // Eyes above the nose tip above the mouth above the chin (rows grow downwards); the person's
  // right eye (36–41) on the left of the picture.
  EXPECT_LT(eye_a.y(), face.landmarks[30].y());
  EXPECT_LT(eye_b.y(), face.landmarks[30].y());
  EXPECT_LT(face.landmarks[30].y(), mouth.y());
  EXPECT_LT(mouth.y(), face.landmarks[8].y());
  EXPECT_LT(eye_a.x(), eye_b.x());
  // Her face is about 110 px wide in the 512² picture: eyes 40–80 px apart.
  const double interocular = (eye_b - eye_a).norm();
  EXPECT_GT(interocular, 40);
  EXPECT_LT(interocular, 80);
  EXPECT_GT(face.box.Width(), 80);
  for (const Eigen::Vector2d& l : face.landmarks) {
    EXPECT_GT(l.x(), face.box.left - 0.3 * face.box.Width());
    EXPECT_LT(l.x(), face.box.right + 0.3 * face.box.Width());
  }
}

TEST(DetectFace, NoFaceInAGradient) {
  Image grey(300, 240, 3);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 300; ++u)
      for (int c = 0; c < 3; ++c) grey.at(u, v, c) = (u + v) / 540.0f;
  const std::string path = TempPath("gradient.png");
  WritePng(path, grey);
  const std::string message = ErrorMessage([&] { PhotoToMaps({}, path, TestBust()); });
  EXPECT_NE(message.find("no face found in " + path), std::string::npos) << message;
  EXPECT_THROW(DetectFace({}, ReadPhoto(path), path), FaceNotFound);
}

TEST(DetectFace, TooSmallPhotoGivesSizes) {
  const std::string path = TempPath("small.png");
  WritePng(path, Image(100, 90, 3, 0.5f));
  const std::string message = ErrorMessage([&] { PhotoToMaps({}, path, TestBust()); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("100x90"), std::string::npos) << message;
  EXPECT_NE(message.find("128x128"), std::string::npos) << message;
  // A face smaller than min_face_side: her face box is 88 px wide.
  FaceOptions strict;
  strict.min_face_side = 200;
  const std::string face_message =
      ErrorMessage([&] { DetectFace(strict, ReadPhoto(kAstronaut), kAstronaut); });
  EXPECT_NE(face_message.find("no face found in " + kAstronaut), std::string::npos) << face_message;
  EXPECT_NE(face_message.find("88 pixels wide, at least 200"), std::string::npos) << face_message;
  // The astronaut shrunk to 160² (face ≈ 28 px): dlib finds nothing, even up-sampled once.
  cv::Mat small;
  cv::resize(cv::imread(kAstronaut), small, cv::Size(160, 160), 0, 0, cv::INTER_AREA);
  const std::string tiny_face = TempPath("tiny_face.png");
  cv::imwrite(tiny_face, small);
  FaceOptions upsampled;
  upsampled.upsample = 1;
  EXPECT_THROW(DetectFace(upsampled, ReadPhoto(tiny_face), tiny_face), FaceNotFound);
}

TEST(NearestFaceRegion, WeightedVoronoiOfTheFaceBoxes) {
  // Alone, the face owns the photo.
  FaceDetection d;
  d.box = {30, 30, 70, 70};  // centre (50, 50), 40 wide
  const std::vector<uint8_t> alone = NearestFaceRegion(d, 200, 100);
  EXPECT_EQ(std::count(alone.begin(), alone.end(), 1), 200 * 100);
  // Two faces of one size: the bisector x = 100 splits the photo.
  d.other_boxes = {{130, 30, 170, 70}};
  const std::vector<uint8_t> halves = NearestFaceRegion(d, 200, 100);
  for (int v : {0, 50, 99}) {
    EXPECT_EQ(halves[v * 200 + 99], 1);
    EXPECT_EQ(halves[v * 200 + 100], 0);
  }
  EXPECT_EQ(std::count(halves.begin(), halves.end(), 1), 100 * 100);
  // A face 4 times as wide claims 4 times as far along the line of centres: (x − 60) / 80 =
  // (140 − x) / 20 at x = 124.
  d.box = {20, 10, 100, 90};             // centre (60, 50), 80 wide
  d.other_boxes = {{130, 40, 150, 60}};  // centre (140, 50), 20 wide
  const std::vector<uint8_t> weighted = NearestFaceRegion(d, 200, 100);
  EXPECT_EQ(weighted[50 * 200 + 123], 1);
  EXPECT_EQ(weighted[50 * 200 + 124], 0);
  EXPECT_EQ(weighted[50 * 200 + 199], 1);  // beyond the small face: the large one's again
  EXPECT_THROW(NearestFaceRegion(d, 0, 100), InvalidArgument);
}

TEST(DetectFace, TheFaceIsTheLargestSureDetectionNotAFalseOne) {
  // The example photo twice side by side: dlib also reports a box on her suit, larger than her
  // faces (105 px against 88 and 104) but scoring 0.06 against their 1.1–1.5.
  cv::Mat one = cv::imread(kAstronaut), two;
  cv::hconcat(one, one, two);
  const std::string path = TempPath("two_full_astronauts.png");
  cv::imwrite(path, two);
  const FaceDetection face = DetectFace({}, ReadPhoto(path), path);
  EXPECT_EQ(face.face_count, 3);
  ASSERT_EQ(face.other_boxes.size(), 1u);  // the other face, not the suit
  // The chosen box is a face: its eyes lie in the upper half of the box, in the top of the photo.
  EXPECT_LT(face.box.top, 120);
  EXPECT_LT(face.other_boxes[0].top, 120);
  EXPECT_NEAR(std::abs(face.box.left - face.other_boxes[0].left), 512, 8);
}

TEST(DetectFace, TwoAstronautsSideBySideSplitTheMatteAtTheSeam) {
  // Her head (a 300 × 300 crop), twice.
  cv::Mat one = cv::imread(kAstronaut)(cv::Rect(80, 0, 300, 300)), two;
  cv::hconcat(one, one, two);
  const std::string path = TempPath("two_astronauts.png");
  cv::imwrite(path, two);
  const FaceDetection face = DetectFace({}, ReadPhoto(path), path);
  EXPECT_EQ(face.face_count, 2);
  ASSERT_EQ(face.other_boxes.size(), 1u);
  // The same face 300 px further, boxed to within 2 px.
  EXPECT_NEAR(std::abs(face.other_boxes[0].left - face.box.left), 300, 2);
  const std::vector<uint8_t> own = NearestFaceRegion(face, 600, 300);
  // The chosen face's half, to within 5 columns: the two boxes (88 and 87 px wide, 298 px
  // apart) put the seam at x ≈ 295.
  const bool left = face.box.left < 300;
  const int owned = static_cast<int>(std::count(own.begin(), own.end(), 1));
  EXPECT_NEAR(owned, 300 * 300, 5 * 300);
  for (int v : {0, 150, 299}) {
    EXPECT_EQ(own[v * 600 + (left ? 285 : 315)], 1);
    EXPECT_EQ(own[v * 600 + (left ? 315 : 285)], 0);
  }
}

TEST(AlignToBust, AstronautRolledAndMirrored) {
  const cv::Mat original = cv::imread(kAstronaut);
  cv::Mat rolled, mirrored;
  cv::warpAffine(original, rolled, cv::getRotationMatrix2D(cv::Point2f(256, 200), 12, 1.0),
                 original.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::flip(original, mirrored, 1);
  const std::string rolled_path = TempPath("rolled.png"), mirrored_path = TempPath("mirrored.png");
  cv::imwrite(rolled_path, rolled);
  cv::imwrite(mirrored_path, mirrored);
  auto fit = [](const std::string& path) {
    const FaceDetection face = DetectFace({}, ReadPhoto(path), path);
    return AlignToBust({}, face.landmarks, TestBust(), 512);
  };
  const Alignment a = fit(kAstronaut), r = fit(rolled_path), m = fit(mirrored_path);
  EXPECT_NEAR(r.pose.angle_z_deg - a.pose.angle_z_deg, 12.0, 2.0);
  EXPECT_NEAR(r.pose.angle_x_deg, a.pose.angle_x_deg, 2.0);
  EXPECT_NEAR(m.pose.angle_z_deg, -a.pose.angle_z_deg, 1.5);
  EXPECT_NEAR(m.pose.angle_y_deg, -a.pose.angle_y_deg, 1.5);
  EXPECT_NEAR(m.scale, a.scale, 0.02 * a.scale);
}

TEST(PhotoToMaps, AstronautAlignedOntoTheBust) {
  const PhotoResult& r = Astronaut();
  const int s = 512;
  ASSERT_EQ(r.aligned.width, s);
  EXPECT_EQ(r.x.channels, 4);
  EXPECT_EQ(r.x.width, s);
  // The aligned eyes and nose lie near the posed bust's. The tolerance is wide because the
  // procedural bust's face is proportioned unlike hers (eye–mouth distance 1.8 interocular
  // distances on the bust, 0.87 on her face), so no similarity fits all landmarks; measured:
  // eye midpoint and nose tip within about 1 cm, rms 15.6 mm.
  const std::vector<Eigen::Vector2d> bust = ProjectBustLandmarks(r.posed_bust, Pose(), s);
  const ImageCamera camera(s);
  auto mid = [](const std::vector<Eigen::Vector2d>& l) {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (int i = 36; i < 48; ++i) m += l[i] / 12.0;
    return m;
  };
  EXPECT_LT((mid(bust) - mid(r.aligned_landmarks)).norm() * camera.pixel_size(), 0.015);
  EXPECT_LT((bust[30] - r.aligned_landmarks[30]).norm() * camera.pixel_size(), 0.012);
  EXPECT_LT(r.alignment.landmark_rms_m, 0.02);
  // The face is the bust's size: the aligned outer-eye-corner distance is within 40 % of the
  // bust's (measured 1.30: the fit enlarges her face to approach the bust's longer face).
  const double eyes = (r.aligned_landmarks[36] - r.aligned_landmarks[45]).norm();
  const double bust_eyes = (bust[36] - bust[45]).norm();
  EXPECT_NEAR(eyes / bust_eyes, 1.0, 0.4);
  // Her head is turned a little (within the training range) and the fit is not clamped.
  EXPECT_FALSE(r.alignment.clamped);
  EXPECT_LT(std::abs(r.alignment.pose.angle_y_deg), 30);
  // Timings of all stages are reported.
  ASSERT_EQ(r.timings.size(), 13u);
  EXPECT_EQ(r.timings.front().stage, "read");
  EXPECT_EQ(r.timings.back().stage, "cranium");
}

TEST(PhotoToMaps, CraniumFollowsTheHeadsWidth) {
  // Her bob leaves far more than 8 mm of hair beside the bust's temples (measured 40 mm, the
  // reach): the bust stays as given and the synthesis gets X itself.
  const PhotoResult& bob = Astronaut();
  EXPECT_EQ(bob.cranium.rows_measured, 9);
  EXPECT_EQ(bob.cranium.scale, 1.0);
  EXPECT_GT(bob.cranium.margin_right_m, 0.03);
  EXPECT_GT(bob.cranium.margin_left_m, 0.03);
  EXPECT_TRUE(bob.posed_bust.SharesShapeWith(TestBust()));
  EXPECT_EQ(&bob.SynthesisMaps(), &bob.x);

  // A hair mask no wider than the bust (the short hair of a narrow head): the cranium is narrowed
  // by the 8 mm layer (about 0.92), the face stays, and the synthesis maps carry the fitted bust's
  // depth while X keeps the bust the network was trained with.
  const int s = bob.aligned.width;
  Image mask(s, s, 1, 0.0f);
  for (size_t i = 0; i < bob.bust_depth.size(); ++i) mask.pixels[i] = bob.bust_depth[i] > 0;
  const PhotoResult r = AstronautWithAlignedMask(mask, "mask_bust_outline.png");
  EXPECT_GT(r.cranium.scale, 0.89);  // measured 0.910, 710 pixels bared
  EXPECT_LT(r.cranium.scale, 0.94);
  EXPECT_FALSE(r.posed_bust.SharesShapeWith(TestBust()));
  for (int i : {30, 36, 45, 48, 54})
    EXPECT_LT((r.posed_bust.Landmarks()[i] - bob.posed_bust.Landmarks()[i]).norm(), 1e-3) << i;
  ASSERT_EQ(&r.SynthesisMaps(), &r.fitted_x);
  const size_t n = r.bust_depth.size();
  const std::vector<float> fitted = BustDepthMap(r.posed_bust, s);
  size_t bared = 0;
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(r.fitted_x.data[3 * n + i], fitted[i]);
    ASSERT_EQ(r.x.data[3 * n + i], r.bust_depth[i]);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(r.fitted_x.data[c * n + i], r.x.data[c * n + i]);
    bared += r.bust_depth[i] > 0 && fitted[i] == 0;
  }
  std::printf("cranium fitted to a mask as wide as the bust: scale %.3f, %zu pixels bared\n",
              r.cranium.scale, bared);
  // About 8 mm (5.6 px) on each side of the head, above the ears (a band of 60–70 px).
  EXPECT_GT(bared, 500u);
  EXPECT_LT(bared, 950u);
}

TEST(PhotoToMaps, AstronautMaskCoversHairNotFace) {
  const PhotoResult& r = Astronaut();
  const int s = r.aligned.width;
  const double fraction = Fraction(r.mask);
  EXPECT_GT(fraction, 0.04);
  EXPECT_LT(fraction, 0.20);
  // Mostly outside the face landmark hull.
  std::vector<cv::Point> points;
  for (int i = 0; i < 27; ++i)
    points.emplace_back(std::lround(r.aligned_landmarks[i].x()),
                        std::lround(r.aligned_landmarks[i].y()));
  std::vector<cv::Point> hull;
  cv::convexHull(points, hull);
  cv::Mat face = cv::Mat::zeros(s, s, CV_8U);
  cv::fillConvexPoly(face, hull, cv::Scalar(1));
  size_t hair = 0, hair_in_face = 0;
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      if (!r.mask[static_cast<size_t>(v) * s + u]) continue;
      ++hair;
      hair_in_face += face.at<uint8_t>(v, u);
    }
  EXPECT_LT(static_cast<double>(hair_in_face) / hair, 0.1);
  // The hair sits on the head: above the chin and mostly above the eyes.
  size_t above_eyes = 0;
  const double eye_v = 0.5 * (r.aligned_landmarks[36].y() + r.aligned_landmarks[45].y());
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u)
      if (r.mask[static_cast<size_t>(v) * s + u] && v < eye_v) ++above_eyes;
  EXPECT_GT(static_cast<double>(above_eyes) / hair, 0.6);
  // X: hair channels only inside the mask, depth only on the bust.
  for (size_t i = 0; i < r.mask.size(); ++i) {
    const int v = static_cast<int>(i / s), u = static_cast<int>(i % s);
    if (!r.mask[i]) {
      ASSERT_EQ(r.x.at(0, v, u), 0.0f);
      ASSERT_EQ(r.x.at(2, v, u), 0.0f);
    }
    ASSERT_EQ(r.x.at(3, v, u), r.bust_depth[i]);
  }
}

// Mask pixels outside the photo (coverage 0), and those of them above the eyes.
std::pair<size_t, size_t> HairOutsideThePhoto(const PhotoResult& r) {
  const int s = r.aligned.width;
  const double eye_v = 0.5 * (r.aligned_landmarks[36].y() + r.aligned_landmarks[45].y());
  size_t outside = 0, above_eyes = 0;
  for (size_t i = 0; i < r.mask.size(); ++i)
    if (r.mask[i] && !r.coverage[i]) {
      ++outside;
      above_eyes += static_cast<double>(i / s) < eye_v;
    }
  return {outside, above_eyes};
}

TEST(PhotoToMaps, HairCutByThePhotosTopEdgeGoesOnOverTheHead) {
  // Uncropped, her hair lies inside the photo: nothing is added outside it.
  EXPECT_EQ(HairOutsideThePhoto(Astronaut()).first, 0u);
  // The photo cropped through her crown (the top 70 rows cut off).
  const std::string path = TempPath("astronaut_cropped.png");
  cv::imwrite(path, cv::imread(kAstronaut)(cv::Rect(0, 70, 512, 442)));
  // GrabCut draws from OpenCV's generator: both runs start from one state, so that the mask
  // inside the photo can be compared pixel for pixel.
  cv::setRNGSeed(1);
  const PhotoResult r = PhotoToMaps(PhotoOptions{}, path, TestBust());
  const auto [outside, above_eyes] = HairOutsideThePhoto(r);
  const size_t hair = static_cast<size_t>(Fraction(r.mask) * r.mask.size());
  EXPECT_GT(outside, hair / 20) << outside << " of " << hair;
  EXPECT_EQ(above_eyes, outside);
  bool warned = false;
  for (const std::string& w : r.warnings)
    warned |= w.find("continued outside the photo") != std::string::npos;
  EXPECT_TRUE(warned);
  // Off: the mask stops at the photo's edge, the same inside it.
  PhotoOptions off;
  off.mask.outside_band_m = 0;
  cv::setRNGSeed(1);
  const PhotoResult cut = PhotoToMaps(off, path, TestBust());
  EXPECT_EQ(HairOutsideThePhoto(cut).first, 0u);
  size_t differ = 0;
  for (size_t i = 0; i < r.mask.size(); ++i) differ += r.coverage[i] && r.mask[i] != cut.mask[i];
  EXPECT_EQ(differ, 0u);
  for (const std::string& w : cut.warnings)
    EXPECT_EQ(w.find("continued outside the photo"), std::string::npos) << w;
}

TEST(PhotoToMaps, DirectionsFollowTheGrowthPrior) {
  // The directed field agrees with the growth prior of the posed bust (the ambiguity was resolved
  // against it; diffusion fills the unconfident pixels from the resolved ones), and the hair does
  // not grow upwards: few pixels point up.
  const PhotoResult& r = Astronaut();
  const int s = r.aligned.width;
  const DirectionField prior = GrowthPrior(PhotoOptions{}.prior, r.posed_bust, s);
  size_t n = 0, up = 0, agree = 0;
  for (size_t i = 0; i < r.mask.size(); ++i) {
    if (!r.mask[i]) continue;
    ++n;
    if (r.directions.dy[i] > 0.7f) ++up;
    agree += r.directions.dx[i] * prior.dx[i] + r.directions.dy[i] * prior.dy[i] > 0;
  }
  ASSERT_GT(n, 0u);
  std::printf("directions: %.3f of the mask agree with the prior, %.3f point up\n",
              double(agree) / n, double(up) / n);
  EXPECT_GT(static_cast<double>(agree) / n, 0.99);  // measured 1.000
  EXPECT_LT(static_cast<double>(up) / n, 0.15);     // measured 0.078
}

TEST(PhotoToMaps, UserMaskOverridesAndWrongSizeIsNamed) {
  // Aligned-size mask: used as given.
  const int s = 512;
  Image mask(s, s, 1, 0.0f);
  for (int v = 100; v < 200; ++v)
    for (int u = 150; u < 350; ++u) mask.at(u, v) = 1.0f;
  const PhotoResult r = AstronautWithAlignedMask(mask, "mask_aligned.png");
  EXPECT_TRUE(r.mask_from_file);
  EXPECT_EQ(r.mask_space, MaskSpace::kAligned);
  EXPECT_NEAR(Fraction(r.mask), 100.0 * 200 / (s * s), 1e-9);

  const std::string wrong = TempPath("mask_wrong.png");
  WritePng(wrong, Image(100, 50, 1, 1.0f));
  PhotoOptions options;
  options.mask_path = wrong;
  const std::string message = ErrorMessage([&] { PhotoToMaps(options, kAstronaut, TestBust()); });
  EXPECT_NE(message.find(wrong), std::string::npos) << message;
  EXPECT_NE(message.find("100x50"), std::string::npos) << message;
  EXPECT_NE(message.find("512x512"), std::string::npos) << message;
}

TEST(PhotoToMaps, PhotoSizedMaskIsWarped) {
  // A photo-sized mask (the astronaut at 600² so it differs from S) of the top-left quarter.
  cv::Mat big;
  cv::resize(cv::imread(kAstronaut), big, cv::Size(600, 600), 0, 0, cv::INTER_CUBIC);
  const std::string photo = TempPath("astronaut600.png");
  cv::imwrite(photo, big);
  Image mask(600, 600, 1, 0.0f);
  for (int v = 0; v < 300; ++v)
    for (int u = 0; u < 300; ++u) mask.at(u, v) = 1.0f;
  const std::string path = TempPath("mask_photo.png");
  WritePng(path, mask);
  PhotoOptions options;
  options.preset = "tiny";
  options.mask_path = path;
  const PhotoResult r = PhotoToMaps(options, photo, TestBust());
  const int s = r.aligned.width;
  // Model pixel centres whose photo position lies clearly inside / outside the quarter.
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const Eigen::Vector2d q = r.alignment.ModelToPhoto({u + 0.5, v + 0.5});
      const bool inside = q.x() > 5 && q.y() > 5 && q.x() < 295 && q.y() < 295;
      const bool outside = q.x() > 305 || q.y() > 305 || q.x() < -5 || q.y() < -5;
      if (inside) {
        EXPECT_EQ(r.mask[static_cast<size_t>(v) * s + u], 1) << u << "," << v;
      }
      if (outside) {
        EXPECT_EQ(r.mask[static_cast<size_t>(v) * s + u], 0) << u << "," << v;
      }
    }
}

// IoU of two masks of the same size.
double MaskIou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  size_t both = 0, either = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either ? double(both) / either : 0.0;
}

TEST(PhotoToMaps, PhotoSizedMaskOfAnSBySPhotoLandsOnTheHair) {
  // A mask painted over a photo that is S × S itself (512² at the cpu preset, 1024² at the paper
  // preset) is warped like the photo, not taken as the aligned image's: it lands on the hair.
  for (const char* preset : {"cpu", "paper"}) {
    PhotoOptions options;
    options.preset = preset;
    const int s = GetPreset(preset).image_size;
    cv::Mat picture = cv::imread(kAstronaut);
    if (picture.cols != s) cv::resize(picture, picture, cv::Size(s, s), 0, 0, cv::INTER_CUBIC);
    const std::string photo = TempPath(std::string("astronaut_") + preset + ".png");
    cv::imwrite(photo, picture);
    const PhotoResult automatic = PhotoToMaps(options, photo, TestBust());
    // The automatic hair mask carried into the photo's pixels (nearest aligned pixel).
    Image painted(s, s, 1, 0.0f);
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x) {
        const Eigen::Vector2d m = automatic.alignment.PhotoToModel({x + 0.5, y + 0.5});
        const int u = static_cast<int>(std::floor(m.x())), v = static_cast<int>(std::floor(m.y()));
        if (u >= 0 && v >= 0 && u < s && v < s && automatic.mask[static_cast<size_t>(v) * s + u])
          painted.at(x, y) = 1.0f;
      }
    const std::string photo_mask = TempPath(std::string("painted_") + preset + ".png");
    WritePng(photo_mask, painted);
    options.mask_path = photo_mask;
    const PhotoResult from_photo = PhotoToMaps(options, photo, TestBust());
    EXPECT_EQ(from_photo.mask_space, MaskSpace::kPhoto) << preset;
    // The same mask given the other way: warped here, written as hairgan's aligned mask.png.
    std::vector<uint8_t> photo_bytes(static_cast<size_t>(s) * s);
    for (size_t i = 0; i < photo_bytes.size(); ++i) photo_bytes[i] = painted.pixels[i] > 0.5f;
    const std::string aligned_mask = TempPath(std::string("aligned_") + preset + ".png");
    WriteAlignedMaskPng(aligned_mask,
                        WarpMaskToModelSpace(photo_bytes, s, s, automatic.alignment, s), s);
    options.mask_path = aligned_mask;
    const PhotoResult from_aligned = PhotoToMaps(options, photo, TestBust());
    EXPECT_EQ(from_aligned.mask_space, MaskSpace::kAligned) << preset;
    const double same = MaskIou(from_photo.mask, from_aligned.mask);
    const double on_hair = MaskIou(from_photo.mask, automatic.mask);
    std::printf("%s (S = %d): IoU photo-space vs aligned %.4f, vs the automatic mask %.4f\n",
                preset, s, same, on_hair);
    EXPECT_GE(same, 0.99) << preset;
    EXPECT_GE(on_hair, 0.95) << preset;
  }
}

}  // namespace
}  // namespace hairgan
