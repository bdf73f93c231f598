#include "hairgan/viewer/viewer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/model_space.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/io/png.h"
#include "hairgan/viewer/viewer_geometry.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

std::string Base64(const std::string& text) {
  return EncodeBase64(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

TEST(ViewerBase64, KnownAnswers) {  // RFC 4648 §10
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  const uint8_t high[] = {0xff, 0xfe, 0xfd};
  EXPECT_EQ(EncodeBase64(high, 3), "//79");
}

HairModel Hairstyle(int strands, int points, uint64_t seed = 5) {
  Rng rng(seed);
  HairstyleParams params = RandomHairstyleParams(Family::kLongWavy, rng);
  params.strand_count = strands;
  params.points_per_strand = points;
  return GenerateHairstyle(params, Bust::Procedural());
}

double MaxAxisError(const Strand& a, const Strand& b) {
  double e = 0;
  for (size_t k = 0; k < a.size(); ++k)
    e = std::max(e, double((a[k] - b[k]).cwiseAbs().maxCoeff()));
  return e;
}

TEST(ViewerGeometry, StrandsRoundTripWithinHalfAQuantum) {
  HairModel hair = Hairstyle(300, 100);  // steps of about 5 mm: narrow, but for a few
  // Generated strands with a step over 127 quanta (12.7 mm) on an axis need 16-bit deltas too (a
  // few long strands bent around the shoulders have a 13–17 mm step among their 5 mm ones).
  int generated_wide = 0;
  for (const Strand& s : hair.strands) {
    bool wide = false;
    for (size_t k = 1; k < s.size(); ++k)
      wide |= std::lround(1e4 * std::abs(double(s[k].x()) - s[k - 1].x())) > 127 ||
              std::lround(1e4 * std::abs(double(s[k].y()) - s[k - 1].y())) > 127 ||
              std::lround(1e4 * std::abs(double(s[k].z()) - s[k - 1].z())) > 127;
    generated_wide += wide;
  }
  EXPECT_LT(generated_wide, 10);
  // A 1-point strand (skipped), a strand with a 5 cm step (wide) and one with ±30 cm steps.
  hair.strands.push_back({Eigen::Vector3f(0, 1.7f, 0.1f)});
  hair.strands.push_back({Eigen::Vector3f(0, 1.7f, 0.1f), Eigen::Vector3f(0.05f, 1.7f, 0.1f),
                          Eigen::Vector3f(0.05f, 1.701f, 0.1f)});
  hair.strands.push_back({Eigen::Vector3f(-0.3f, 1.3f, -0.2f), Eigen::Vector3f(0.3f, 1.9f, 0.25f)});
  const ViewerGeometry g = EncodeViewerGeometry(hair, nullptr, 1e-4);
  EXPECT_EQ(g.quantum, 1e-4);  // every point is within 3.27 m of the box centre
  EXPECT_EQ(g.strands, hair.NonEmptyStrandCount());
  EXPECT_EQ(g.points, hair.PointCount() - 1);
  EXPECT_EQ(g.wide_strands, 2 + generated_wide);
  ASSERT_EQ(g.sections.size(), 6u);
  for (const auto& [name, range] : g.sections) EXPECT_EQ(range.first % 4, 0u) << name;
  const HairModel back = DecodeViewerStrands(g);
  ASSERT_EQ(back.strands.size(), static_cast<size_t>(g.strands));
  size_t j = 0;
  for (const Strand& s : hair.strands) {
    if (s.size() < 2) continue;
    ASSERT_EQ(back.strands[j].size(), s.size());
    EXPECT_LE(MaxAxisError(s, back.strands[j]), 0.5e-4 + 2e-6) << "strand " << j;
    ++j;
  }
  // About 3 bytes per point: 6-byte roots, 3-byte steps, 4-byte counts.
  EXPECT_LT(double(g.bytes.size()) / g.points, 3.4);
}

TEST(ViewerGeometry, FarPointsCoarsenTheGrid) {
  HairModel hair;
  hair.strands.push_back({Eigen::Vector3f(0, 1.6f, 0), Eigen::Vector3f(10.0f, 1.6f, 0)});
  const ViewerGeometry g = EncodeViewerGeometry(hair, nullptr, 1e-4);
  EXPECT_NEAR(g.quantum, (10.0 - ModelBox::Center().x()) / 32767, 1e-7);
  const HairModel back = DecodeViewerStrands(g);
  EXPECT_LE(MaxAxisError(hair.strands[0], back.strands[0]), 0.5 * g.quantum + 1e-5);
}

TEST(ViewerGeometry, BustMeshRoundTripsWithSmallOrLargeIndices) {
  const TriangleMesh bust = Bust::Procedural().Mesh();
  const ViewerGeometry g = EncodeViewerGeometry(HairModel(), &bust, 1e-4);
  EXPECT_EQ(g.bust_faces, static_cast<int64_t>(bust.faces.size()));
  EXPECT_EQ(g.index_bytes, bust.vertices.size() <= 65535 ? 2 : 4);
  const TriangleMesh back = DecodeViewerBust(g);
  ASSERT_EQ(back.vertices.size(), bust.vertices.size());
  ASSERT_EQ(back.faces, bust.faces);
  for (size_t v = 0; v < bust.vertices.size(); ++v)
    ASSERT_LE((back.vertices[v] - bust.vertices[v]).cwiseAbs().maxCoeff(), 0.5e-4 + 2e-6);

  TriangleMesh large;
  for (int v = 0; v < 70000; ++v) large.vertices.emplace_back(0.001f * (v % 100), 1.5f, 0.0f);
  large.faces.emplace_back(0, 1, 69999);
  const ViewerGeometry g4 = EncodeViewerGeometry(HairModel(), &large, 1e-4);
  EXPECT_EQ(g4.index_bytes, 4);
  EXPECT_EQ(DecodeViewerBust(g4).faces, large.faces);
  large.faces.emplace_back(0, 1, 70000);
  EXPECT_THROW(EncodeViewerGeometry(HairModel(), &large, 1e-4), InvalidArgument);
}

TEST(ViewerGeometry, RejectsNonFinitePointsAndBadQuantum) {
  HairModel hair;
  hair.strands.push_back({Eigen::Vector3f(0, 1.6f, 0), Eigen::Vector3f(NAN, 1.6f, 0)});
  try {
    EncodeViewerGeometry(hair, nullptr, 1e-4);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("strand 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EncodeViewerGeometry(HairModel(), nullptr, 0.0), InvalidArgument);
}

TEST(ClusterMeshVertices, SimplifiesTheBustAndKeepsItsSurface) {
  const Bust bust = Bust::Procedural();
  const TriangleMesh mesh = bust.Mesh();
  for (double cell : {0.005, 0.008}) {  // measured: 42,708 and 18,941 faces, 1.5 and 6.1 mm
    const TriangleMesh coarse = ClusterMeshVertices(mesh, cell);
    double worst = 0;
    for (const Eigen::Vector3f& v : coarse.vertices)
      worst = std::max(worst, std::abs(bust.SignedDistance(v.cast<double>())));
    std::printf("cell %.0f mm: %zu faces (of %zu), vertices within %.2f mm of the surface\n",
                cell * 1e3, coarse.faces.size(), mesh.faces.size(), worst * 1e3);
    EXPECT_LT(worst, cell) << cell;
    EXPECT_LT(coarse.faces.size(), mesh.faces.size() / 4) << cell;
    // Faces keep their orientation: normals point away from the bust's inside.
    int64_t outward = 0;
    for (const Eigen::Vector3i& f : coarse.faces) {
      const Eigen::Vector3d a = coarse.vertices[f[0]].cast<double>();
      const Eigen::Vector3d n = (coarse.vertices[f[1]].cast<double>() - a)
                                    .cross(coarse.vertices[f[2]].cast<double>() - a);
      outward += n.dot(bust.Normal(a)) > 0;
    }
    // (measured 98.8 % and 97.4 %: where cubes cut thin parts, a few faces fold over)
    EXPECT_GT(double(outward) / coarse.faces.size(), 0.97) << cell;
  }
  // Two triangles in one cube vanish; a triangle across cubes stays, with averaged corners.
  TriangleMesh tiny;
  tiny.vertices = {{0.0011f, 0, 0},
                   {0.0012f, 0, 0},
                   {0.0013f, 0.0001f, 0},
                   {0.0113f, 0, 0},
                   {0.0011f, 0.0101f, 0}};
  tiny.faces = {{0, 1, 2}, {0, 3, 4}, {1, 3, 4}};
  const TriangleMesh kept = ClusterMeshVertices(tiny, 0.01);
  ASSERT_EQ(kept.faces.size(), 1u);  // {1, 3, 4} repeats {0, 3, 4} after clustering
  EXPECT_NEAR(kept.vertices[kept.faces[0][0]].x(), 0.0012f, 1e-6);
  EXPECT_NEAR(kept.vertices[kept.faces[0][0]].y(), 0.0000333f, 1e-6);
}

// The text between `<script ... id="ID" ...>` and `</script>`.
std::string ScriptText(const std::string& page, const std::string& id) {
  const size_t tag = page.find("id=\"" + id + "\"");
  EXPECT_NE(tag, std::string::npos) << id;
  const size_t begin = page.find('>', tag) + 1;
  return page.substr(begin, page.find("</script>", begin) - begin);
}

TEST(ViewerPage, HoldsMetadataAndGeometry) {
  const HairModel hair = Hairstyle(200, 30);
  const TriangleMesh bust = Bust::Procedural().Mesh();
  ViewerOptions o;
  o.title = "a <b> & \"c\"";
  o.source = "x</script><script>alert(1)</script>.data";
  o.hair_color = {0.1f, 0.2f, 0.3f};
  ViewerPageInfo info;
  const std::string page = MakeViewerPage(o, hair, &bust, &info);
  EXPECT_EQ(info.bytes, static_cast<int64_t>(page.size()));
  EXPECT_EQ(info.strands, 200);
  EXPECT_EQ(info.points, 200 * 30);
  EXPECT_FALSE(info.photo);
  EXPECT_EQ(page.find("{{"), std::string::npos) << "a placeholder is left";
  EXPECT_NE(page.find("<title>a &lt;b&gt; &amp; &quot;c&quot;</title>"), std::string::npos);
  EXPECT_EQ(page.find("x</script>"), std::string::npos) << "the source name ends the script";
  EXPECT_EQ(page.find("id=\"hairgan-photo\""), std::string::npos);

  const nlohmann::json meta = nlohmann::json::parse(ScriptText(page, "hairgan-meta"));
  EXPECT_EQ(meta["format"], "hairgan-viewer/1");
  EXPECT_EQ(meta["source"], o.source);
  EXPECT_EQ(meta["strands"], 200);
  EXPECT_EQ(meta["points"], 6000);
  EXPECT_FLOAT_EQ(meta["hair_color"][2].get<float>(), 0.3f);
  EXPECT_TRUE(meta["photo"].is_null());
  const TriangleMesh simplified = ClusterMeshVertices(bust, o.bust_cell);
  EXPECT_EQ(meta["bust"]["faces"], simplified.faces.size());
  EXPECT_EQ(info.bust_faces, static_cast<int64_t>(simplified.faces.size()));
  const ViewerGeometry g = EncodeViewerGeometry(hair, &simplified, o.quantum);
  EXPECT_EQ(ScriptText(page, "hairgan-geometry"), EncodeBase64(g.bytes.data(), g.bytes.size()));
  for (const auto& [name, range] : g.sections) {
    EXPECT_EQ(meta["sections"][name][0], range.first) << name;
    EXPECT_EQ(meta["sections"][name][1], range.second) << name;
  }
}

// The size budget: 10,000 strands × 100 points on the bust in at most 8 MB.
TEST(ViewerPage, TenThousandStrandsFitEightMegabytes) {
  const HairModel hair = Hairstyle(10000, 100);
  const TriangleMesh bust = Bust::Procedural().Mesh();
  ViewerPageInfo info;
  MakeViewerPage(ViewerOptions{}, hair, &bust, &info);
  EXPECT_EQ(info.points, 1000000);
  std::printf("10k x 100 page: %lld bytes, %lld wide strands, %lld bust faces\n",
              static_cast<long long>(info.bytes), static_cast<long long>(info.wide_strands),
              static_cast<long long>(info.bust_faces));
  EXPECT_LE(info.bytes, 8000000);
  // Measured: 4.64 MB (3.0 bytes per point before base64; 5 strands wide; 42.7k bust faces).
  EXPECT_LT(info.wide_strands, 500);
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("hairgan_viewer_test_" + std::to_string(getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

TEST(ViewerPage, EmbedsASquarePhotoAndRefusesOthers) {
  TempDir dir;
  HairModel hair;
  hair.strands.push_back({Eigen::Vector3f(0, 1.8f, 0), Eigen::Vector3f(0, 1.7f, 0.01f)});
  ViewerOptions o;
  o.photo_path = (dir.path / "aligned.png").string();
  WritePng(o.photo_path, Image(64, 64, 3, 0.5f));
  ViewerPageInfo info;
  const std::string page = MakeViewerPage(o, hair, nullptr, &info);
  EXPECT_TRUE(info.photo);
  const std::vector<uint8_t> png = ReadFileBytes(o.photo_path);
  EXPECT_NE(page.find("src=\"data:image/png;base64," + EncodeBase64(png.data(), png.size()) + "\""),
            std::string::npos);
  const nlohmann::json meta = nlohmann::json::parse(ScriptText(page, "hairgan-meta"));
  EXPECT_EQ(meta["photo"]["width"], 64);
  EXPECT_TRUE(meta["bust"].is_null());

  // A JPEG's size comes from its start-of-frame marker (here after an APP0 segment).
  const std::vector<uint8_t> jpeg = {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x04, 0x00, 0x00,
                                     0xff, 0xc0, 0x00, 0x0b, 0x08, 0x01, 0x20, 0x01,
                                     0x20, 0x01, 0x01, 0x11, 0x00, 0xff, 0xd9};
  o.photo_path = (dir.path / "photo.jpg").string();
  std::ofstream(o.photo_path, std::ios::binary)
      .write(reinterpret_cast<const char*>(jpeg.data()), jpeg.size());
  const std::string jpeg_page = MakeViewerPage(o, hair, nullptr);
  EXPECT_NE(jpeg_page.find("src=\"data:image/jpeg;base64,"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(ScriptText(jpeg_page, "hairgan-meta"))["photo"]["height"], 288);

  o.photo_path = (dir.path / "wide.png").string();
  WritePng(o.photo_path, Image(64, 32, 3));
  try {
    MakeViewerPage(o, hair, nullptr);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("wide.png"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("64 × 32"), std::string::npos) << e.what();
  }
  o.photo_path = (dir.path / "text.png").string();
  std::ofstream(o.photo_path) << "not a picture";
  EXPECT_THROW(MakeViewerPage(o, hair, nullptr), FormatError);
  o.photo_path = (dir.path / "missing.png").string();
  EXPECT_THROW(MakeViewerPage(o, hair, nullptr), IoError);
}

TEST(ViewerPage, WritesTheFile) {
  TempDir dir;
  const HairModel hair = Hairstyle(50, 10);
  const std::string path = (dir.path / "page.html").string();
  const ViewerPageInfo info = WriteViewerPage(ViewerOptions{}, hair, nullptr, path);
  EXPECT_EQ(static_cast<int64_t>(fs::file_size(path)), info.bytes);
  EXPECT_EQ(info.strands, 50);
}

TEST(ViewerOptions, ChecksItsFields) {
  ViewerOptions o;
  EXPECT_NO_THROW(o.Check());
  o.hair_color = {1.2f, 0, 0};
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = ViewerOptions();
  o.quantum = 0.1;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = ViewerOptions();
  o.head_center.x() = NAN;
  EXPECT_THROW(o.Check(), InvalidArgument);
}

TEST(MedianMaskedColor, IgnoresPixelsOutsideTheMaskAndOutliers) {
  // 10 × 10: hair (0.4, 0.25, 0.1) on 60 masked pixels, of which 25 are highlights (1, 1, 1);
  // outside the mask the background is blue.
  Image image(10, 10, 3);
  std::vector<uint8_t> mask(100, 0);
  for (int i = 0; i < 100; ++i) {
    const bool hair = i < 60, highlight = i < 25;
    mask[i] = hair;
    const Eigen::Vector3f c = highlight ? Eigen::Vector3f(1, 1, 1)
                              : hair    ? Eigen::Vector3f(0.4f, 0.25f, 0.1f)
                                        : Eigen::Vector3f(0, 0, 1);
    for (int k = 0; k < 3; ++k) image.pixels[i * 3 + k] = c[k];
  }
  const auto color = MedianMaskedColor(image, mask);
  ASSERT_TRUE(color.has_value());
  EXPECT_FLOAT_EQ(color->x(), 0.4f);
  EXPECT_FLOAT_EQ(color->y(), 0.25f);
  EXPECT_FLOAT_EQ(color->z(), 0.1f);
  // An even count takes the mean of the two middle values.
  Image two(2, 1, 1);
  two.pixels = {0.2f, 0.6f};
  EXPECT_FLOAT_EQ(MedianMaskedColor(two, {1, 1})->x(), 0.4f);
  EXPECT_FLOAT_EQ(MedianMaskedColor(two, {1, 1})->z(), 0.4f);  // grey: all channels alike
  EXPECT_FALSE(MedianMaskedColor(image, std::vector<uint8_t>(100, 0)).has_value());
  EXPECT_THROW(MedianMaskedColor(image, std::vector<uint8_t>(99, 1)), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
