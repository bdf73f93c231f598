#include "hairgan/eval/reference_mask.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

int64_t Count(const std::vector<uint8_t>& mask) {
  return std::accumulate(mask.begin(), mask.end(), int64_t{0});
}

Polygon2d Box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(RasterizePolygon, SquareOnPixelEdgesCoversItsPixels) {
  const std::vector<uint8_t> m = RasterizePolygon(Box(2, 2, 6, 6), 10, 10);
  EXPECT_EQ(Count(m), 16);
  for (int v = 0; v < 10; ++v)
    for (int u = 0; u < 10; ++u)
      EXPECT_EQ(m[v * 10 + u], (u >= 2 && u < 6 && v >= 2 && v < 6) ? 1 : 0) << u << "," << v;
  // Clockwise or counter-clockwise makes no difference.
  Polygon2d reversed = Box(2, 2, 6, 6);
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_EQ(RasterizePolygon(reversed, 10, 10), m);
}

TEST(RasterizePolygon, PixelCentresDecide) {
  // Edges through pixel centres: the centre on the left/top edge is in, on the right/bottom out.
  EXPECT_EQ(Count(RasterizePolygon(Box(1.5, 1.5, 4.5, 4.5), 10, 10)), 9);
  // A box that holds no pixel centre is empty, however close it comes.
  EXPECT_EQ(Count(RasterizePolygon(Box(2.6, 2.6, 3.4, 3.4), 10, 10)), 0);
  // Fewer than 3 points: nothing.
  EXPECT_EQ(Count(RasterizePolygon({{0, 0}, {5, 5}}, 10, 10)), 0);
}

TEST(RasterizePolygon, TriangleAndDiskAreas) {
  // Right triangle with legs 8: centres (u + ½, v + ½) with u + v + 1 < 8, i.e. u + v ≤ 6: 28.
  EXPECT_EQ(Count(RasterizePolygon({{0, 0}, {8, 0}, {0, 8}}, 8, 8)), 28);
  // A 720-gon of radius 40 centred in a 100 × 100 image: π r² within 0.5 %.
  Polygon2d disk;
  for (int k = 0; k < 720; ++k) {
    const double a = 2 * M_PI * k / 720;
    disk.emplace_back(50 + 40 * std::cos(a), 50 + 40 * std::sin(a));
  }
  EXPECT_NEAR(Count(RasterizePolygon(disk, 100, 100)), M_PI * 1600, 0.005 * M_PI * 1600);
}

TEST(RasterizePolygon, EvenOddHoleAndClipping) {
  // Outer square 0..10, then a bridge to the inner square 3..7 traversed the other way: the inner
  // square is a hole (even-odd), the bridge edge, used twice, cancels.
  const Polygon2d ring = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0},
                          {3, 3}, {3, 7},  {7, 7},   {7, 3},  {3, 3}};
  const std::vector<uint8_t> m = RasterizePolygon(ring, 10, 10);
  EXPECT_EQ(Count(m), 100 - 16);
  EXPECT_EQ(m[5 * 10 + 5], 0);
  EXPECT_EQ(m[1 * 10 + 1], 1);
  // Vertices far outside the image: clipped, the whole image is covered.
  EXPECT_EQ(Count(RasterizePolygon(Box(-50, -50, 60, 60), 10, 10)), 100);
  // Two boxes sharing an edge never claim the same pixel.
  const std::vector<uint8_t> a = RasterizePolygon(Box(0, 0, 4.3, 10), 10, 10);
  const std::vector<uint8_t> b = RasterizePolygon(Box(4.3, 0, 10, 10), 10, 10);
  EXPECT_EQ(Count(a) + Count(b), 100);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_FALSE(a[i] && b[i]);
  EXPECT_THROW(RasterizePolygon(ring, -1, 10), InvalidArgument);
}

TEST(RasterizeReferenceMask, NotHairIsCutOut) {
  ReferenceMask r;
  r.width = 10;
  r.height = 10;
  r.hair = {Box(0, 0, 6, 10), Box(4, 0, 10, 10)};       // overlapping halves: union
  r.not_hair = {Box(2, 2, 4, 4), Box(20, 20, 30, 30)};  // a 2 × 2 hole; one outside
  const std::vector<uint8_t> m = RasterizeReferenceMask(r);
  EXPECT_EQ(Count(m), 100 - 4);
  EXPECT_EQ(m[3 * 10 + 3], 0);
  EXPECT_EQ(m[3 * 10 + 5], 1);
}

class ReferenceFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("hairgan_eval_reference_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // The message of the FormatError that reading `text` throws ("" when none).
  std::string ErrorOf(const std::string& text) {
    const std::string path = Write("bad.json", text);
    try {
      ReadReferenceMask(path);
    } catch (const FormatError& e) {
      EXPECT_EQ(e.path(), path);
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(ReferenceFile, ReadsEveryField) {
  const std::string path = Write("p.json", R"({
    "photo": "p.jpg", "package": "pkg", "path": "/usr/share/p.jpg", "licence": "CC0",
    "description": "short dark hair", "width": 10, "height": 8,
    "hair": [[[0, 0], [10, 0], [10, 8], [0, 8]]],
    "not_hair": [[[2, 2], [4, 2], [4, 4.5], [2, 4.5]]]})");
  const ReferenceMask r = ReadReferenceMask(path);
  EXPECT_EQ(r.photo, "p.jpg");
  EXPECT_EQ(r.package, "pkg");
  EXPECT_EQ(r.path, "/usr/share/p.jpg");
  EXPECT_EQ(r.licence, "CC0");
  EXPECT_EQ(r.description, "short dark hair");
  EXPECT_EQ(r.width, 10);
  EXPECT_EQ(r.height, 8);
  ASSERT_EQ(r.hair.size(), 1u);
  ASSERT_EQ(r.not_hair.size(), 1u);
  EXPECT_EQ(r.not_hair[0][2], Eigen::Vector2d(4, 4.5));
  // The cut-out holds the centres of rows 2 and 3 (4.5 lies on its bottom edge: out).
  EXPECT_EQ(Count(RasterizeReferenceMask(r)), 80 - 4);
  // Only photo, width, height and hair are required.
  const ReferenceMask minimal =
      ReadReferenceMask(Write("m.json", R"({"photo": "m.png", "width": 4, "height": 4,
                          "hair": [[[0, 0], [4, 0], [4, 4]]]})"));
  EXPECT_TRUE(minimal.not_hair.empty());
  EXPECT_EQ(minimal.package, "");
}

TEST_F(ReferenceFile, MalformedFilesNameTheFileAndField) {
  const std::string ok_head = R"("photo": "p.jpg", "width": 10, "height": 8)";
  EXPECT_NE(ErrorOf("{\"photo\": \"p.jpg\", ").find("invalid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf("{\"photo\": \"p.jpg\", ").find(": byte "), std::string::npos);
  EXPECT_NE(ErrorOf("[1, 2]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(ErrorOf("{" + ok_head + "}").find("missing field 'hair'"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"width": 10, "height": 8, "hair": []})").find("missing field 'photo'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"photo": "p", "width": -3, "height": 8, "hair": []})").find("width"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"photo": "p", "width": 10, "height": 2.5, "hair": []})").find("height"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{" + ok_head + R"(, "hair": {"a": 1}})").find("hair: expected an array"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{" + ok_head + R"(, "hair": [[[0, 0], [1, 1]]]})")
                .find("hair[0]: expected a polygon"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{" + ok_head + R"(, "hair": [[[0, 0], [1, 0], [1, 1]]],
                                         "not_hair": [[[0, 0], [1, "x"], [1, 1]]]})")
                .find("not_hair[0][1]: expected [x, y]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{" + ok_head + R"(, "photo": 3, "hair": []})").find("photo"),
            std::string::npos);
  EXPECT_THROW(ReadReferenceMask((dir_ / "absent.json").string()), IoError);
}

// The development set's references (tests/data/hair_masks): each reads, fits its photo size and
// marks a plausible share of it as hair.
TEST(ReferenceMask, DevelopmentSetFilesRead) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(HAIRGAN_HAIR_MASKS_DIR)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const ReferenceMask r = ReadReferenceMask(entry.path().string());
    EXPECT_EQ(fs::path(r.photo).stem(), entry.path().stem()) << entry.path();
    EXPECT_FALSE(r.package.empty()) << entry.path();
    EXPECT_FALSE(r.path.empty()) << entry.path();
    EXPECT_FALSE(r.licence.empty()) << entry.path();
    const double fraction = double(Count(RasterizeReferenceMask(r))) / (double(r.width) * r.height);
    EXPECT_GT(fraction, 0.005) << entry.path();
    EXPECT_LT(fraction, 0.5) << entry.path();
  }
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace hairgan
