#include "hairgan/io/strand_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "hairgan/core/errors.h"
#include "hairgan/io/cyhair.h"
#include "hairgan/io/hair_stats.h"
#include "hairgan/io/strand_test_util.h"
#include "hairgan/io/usc_data.h"

namespace hairgan {
namespace {

using testing_util::MakeTestModel;
using testing_util::ReadAll;
using testing_util::SameModel;
using testing_util::TempDir;
using testing_util::WriteAll;

template <typename T>
T Get(const std::vector<uint8_t>& b, size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  return v;
}

template <typename T>
void Put(std::vector<uint8_t>* b, size_t at, T v) {
  std::memcpy(b->data() + at, &v, sizeof(T));
}

// ---------------------------------------------------------------------------------------------
// .data

TEST(UscData, KnownBytes) {
  std::vector<uint8_t> b(4 + 4 + 12 + 4 + 24);
  Put<int32_t>(&b, 0, 2);
  Put<int32_t>(&b, 4, 1);
  Put<float>(&b, 8, 0.5f), Put<float>(&b, 12, 1.75f), Put<float>(&b, 16, -0.25f);
  Put<int32_t>(&b, 20, 2);
  for (int i = 0; i < 6; ++i) Put<float>(&b, 24 + 4 * i, 0.1f * i);
  const HairModel m = ParseUscData(b, "known.data");
  ASSERT_EQ(m.strands.size(), 2u);
  ASSERT_EQ(m.strands[0].size(), 1u);  // a 1-point "no hair" strand is kept
  EXPECT_EQ(m.strands[0][0], Eigen::Vector3f(0.5f, 1.75f, -0.25f));
  ASSERT_EQ(m.strands[1].size(), 2u);
  EXPECT_EQ(m.strands[1][1], Eigen::Vector3f(0.3f, 0.4f, 0.5f));
  EXPECT_EQ(SerializeUscData(m), b);
}

TEST(UscData, ByteExactRoundTripThroughFiles) {
  TempDir tmp;
  const HairModel model = MakeTestModel(7, 300, 40);
  ASSERT_GT(model.strands.size() - model.NonEmptyStrandCount(), 10u);  // has 1-point strands
  const std::string a = tmp.Path("a.data"), b = tmp.Path("b.data");
  WriteHairModel(a, model);
  const std::vector<uint8_t> bytes = ReadAll(a);
  EXPECT_EQ(bytes.size(), 4 + 4 * model.strands.size() + 12 * model.PointCount());
  EXPECT_EQ(Get<int32_t>(bytes, 0), 300);
  EXPECT_EQ(Get<int32_t>(bytes, 4), static_cast<int32_t>(model.strands[0].size()));
  const HairModel back = ReadHairModel(a);
  EXPECT_TRUE(SameModel(model, back));
  WriteHairModel(b, back);
  EXPECT_EQ(ReadAll(b), bytes);
}

TEST(UscData, EmptyAndZeroPointStrandsRoundTrip) {
  HairModel model;
  EXPECT_EQ(SerializeUscData(model), std::vector<uint8_t>(4, 0));
  model.strands.resize(3);
  model.strands[1].push_back({1, 2, 3});
  const std::vector<uint8_t> bytes = SerializeUscData(model);
  EXPECT_TRUE(SameModel(ParseUscData(bytes, "z.data"), model));
}

// ---------------------------------------------------------------------------------------------
// .hair

TEST(CyHair, VaryingLengthsWriteTheSegmentsArrayByteExact) {
  TempDir tmp;
  const HairModel model = MakeTestModel(11, 250, 60);
  const std::string a = tmp.Path("a.hair"), b = tmp.Path("b.hair");
  WriteHairModel(a, model);
  const std::vector<uint8_t> bytes = ReadAll(a);
  const uint32_t n = 250, p = static_cast<uint32_t>(model.PointCount());
  ASSERT_EQ(bytes.size(), 128 + 2 * n + 12 * p);
  EXPECT_EQ(std::memcmp(bytes.data(), "HAIR", 4), 0);
  EXPECT_EQ(Get<uint32_t>(bytes, 4), n);
  EXPECT_EQ(Get<uint32_t>(bytes, 8), p);
  EXPECT_EQ(Get<uint32_t>(bytes, 12), kHairHasSegments | kHairHasPoints);
  for (uint32_t s = 0; s < n; ++s) {
    ASSERT_EQ(Get<uint16_t>(bytes, 128 + 2 * s), model.strands[s].size() - 1)
        << s;  // segments = points − 1
  }
  EXPECT_EQ(Get<float>(bytes, 128 + 2 * n), model.strands[0][0].x());
  const HairModel back = ReadHairModel(a);
  EXPECT_TRUE(SameModel(model, back));
  WriteHairModel(b, back);
  EXPECT_EQ(ReadAll(b), bytes);
}

TEST(CyHair, EqualLengthsUseTheDefaultSegmentCount) {
  const HairModel model = MakeTestModel(12, 40, 0, 25);
  const std::vector<uint8_t> bytes = SerializeHairFile(MakeHairFileContents(model));
  ASSERT_EQ(bytes.size(), 128 + 12u * 40 * 25);  // no segments array
  EXPECT_EQ(Get<uint32_t>(bytes, 12), kHairHasPoints);
  EXPECT_EQ(Get<uint32_t>(bytes, 16), 24u);
  const HairFileContents c = ParseHairFile(bytes, "eq.hair");
  EXPECT_TRUE(SameModel(HairModelFromHairFile(c), model));
  EXPECT_EQ(SerializeHairFile(c), bytes);
}

TEST(CyHair, OptionalArraysHeaderAndUnknownFlagBitsRoundTripByteExact) {
  const HairModel model = MakeTestModel(13, 30, 12);
  HairFileContents c = MakeHairFileContents(model);
  const size_t p = c.PointCount();
  c.flags |= kHairHasThickness | kHairHasTransparency | kHairHasColors | (1u << 9);
  for (size_t i = 0; i < p; ++i) {
    c.thickness.push_back(0.001f * i);
    c.transparency.push_back(0.5f);
    c.colors.insert(c.colors.end(), {0.1f, 0.2f, 0.3f * (i % 3)});
  }
  c.default_thickness = 2.5f;
  c.default_transparency = 0.125f;
  c.default_color = {0.9f, 0.8f, 0.7f};
  std::memcpy(c.info.data(), "some tool wrote this", 20);
  const std::vector<uint8_t> bytes = SerializeHairFile(c);
  EXPECT_EQ(bytes.size(), 128 + 2 * 30 + p * (12 + 4 + 4 + 12));
  const HairFileContents back = ParseHairFile(bytes, "opt.hair");
  EXPECT_EQ(back.flags, c.flags);
  EXPECT_EQ(back.thickness, c.thickness);
  EXPECT_EQ(back.colors, c.colors);
  EXPECT_EQ(back.default_color, c.default_color);
  EXPECT_EQ(back.info, c.info);
  EXPECT_TRUE(SameModel(HairModelFromHairFile(back), model));
  EXPECT_EQ(SerializeHairFile(back), bytes);
}

// The lab's lower-case variant, built here as their published writer lays it out.
TEST(CyHair, LowerCaseLabVariantIsConvertedFromTheLabGridFrame) {
  const HairModel model = MakeTestModel(14, 20, 10);
  std::vector<uint8_t> b(128);
  std::memcpy(b.data(), "hair", 4);
  Put<uint32_t>(&b, 4, 20);
  Put<uint32_t>(&b, 8, static_cast<uint32_t>(model.PointCount()));
  Put<uint32_t>(&b, 12, 3);
  std::memset(b.data() + 40, '0', 88);
  for (const Strand& s : model.strands) {
    b.resize(b.size() + 2);
    Put<uint16_t>(&b, b.size() - 2, static_cast<uint16_t>(s.size() - 1));
  }
  for (const Strand& s : model.strands) {
    for (const Eigen::Vector3f& q : s) {
      const double lab[3] = {((q.x() + 0.370396) / 0.00567194) * 0.01015625 - 0.65,
                             ((q.y() - 1.22352) / 0.00567194) * 0.01015625 - 0.65,
                             ((q.z() + 0.261034) / 0.00567194) * 0.01015625 - 0.4875};
      for (double v : lab) {
        b.resize(b.size() + 4);
        Put<float>(&b, b.size() - 4, static_cast<float>(v));
      }
    }
  }
  const HairFileContents c = ParseHairFile(b, "lab.hair");
  EXPECT_EQ(c.variant, HairFileVariant::kLabLowerCase);
  const HairModel converted = HairModelFromHairFile(c);
  ASSERT_EQ(converted.strands.size(), model.strands.size());
  double worst = 0;
  for (size_t s = 0; s < model.strands.size(); ++s) {
    ASSERT_EQ(converted.strands[s].size(), model.strands[s].size());
    for (size_t i = 0; i < model.strands[s].size(); ++i) {
      worst = std::max(worst,
                       static_cast<double>((converted.strands[s][i] - model.strands[s][i]).norm()));
    }
  }
  EXPECT_LT(worst, 2e-6);  // float rounding of the lab frame only (µm)
  // Stored values stay as they are; kModel takes them as model space.
  HairFileReadOptions raw;
  raw.lower_case_frame = LowerCaseHairFrame::kModel;
  EXPECT_NEAR(HairModelFromHairFile(c, raw).strands[0][0].y(),
              (model.strands[0][0].y() - 1.22352) / 0.00567194 * 0.01015625 - 0.65, 1e-5);
  EXPECT_EQ(SerializeHairFile(c), b);
}

TEST(CyHair, LowerCaseFrameNames) {
  EXPECT_EQ(LowerCaseHairFrameFromName("neuralhdhair"), LowerCaseHairFrame::kNeuralHdHair);
  EXPECT_EQ(LowerCaseHairFrameFromName("model"), LowerCaseHairFrame::kModel);
  EXPECT_THROW(LowerCaseHairFrameFromName("usc"), InvalidArgument);
  // The lab grid origin maps back to the printed model origin, its far corner to the box top.
  EXPECT_TRUE(NeuralHdHairFrameToModel({-0.65f, -0.65f, -0.4875f})
                  .isApprox(Eigen::Vector3f(-0.370396f, 1.22352f, -0.261034f), 1e-6f));
  EXPECT_NEAR(NeuralHdHairFrameToModel({0.65f, 0.65f, 0.4875f}).y(), 1.22352 + 128 * 0.00567194,
              1e-5);
}

TEST(CyHair, HeaderlessLabVariant) {
  std::vector<uint8_t> b(8 + 2 * 3 + 12 * 5);
  Put<uint32_t>(&b, 0, 3);
  Put<uint32_t>(&b, 4, 5);
  Put<uint16_t>(&b, 8, 2), Put<uint16_t>(&b, 10, 1), Put<uint16_t>(&b, 12, 2);
  for (int i = 0; i < 15; ++i) Put<float>(&b, 14 + 4 * i, 1.0f + i);
  const HairFileContents c = ParseHairFile(b, "nohead.hair");
  EXPECT_EQ(c.variant, HairFileVariant::kLabHeaderless);
  const HairModel m = HairModelFromHairFile(c);
  ASSERT_EQ(m.strands.size(), 3u);
  EXPECT_EQ(m.strands[1].size(), 1u);
  EXPECT_EQ(m.strands[2][1], Eigen::Vector3f(13, 14, 15));
  EXPECT_EQ(SerializeHairFile(c), b);
}

// ---------------------------------------------------------------------------------------------
// Malformed files: FormatError naming the file and the byte offset.

struct BadCase {
  std::string name;
  std::vector<uint8_t> bytes;
  int64_t offset;
};

void ExpectRefused(const std::string& ext, const BadCase& bad) {
  TempDir tmp;
  const std::string path = tmp.Path(bad.name + ext);
  WriteAll(path, bad.bytes);
  try {
    ReadHairModel(path);
    ADD_FAILURE() << bad.name << ": accepted";
  } catch (const FormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_EQ(e.offset(), bad.offset) << bad.name << ": " << what;
    EXPECT_NE(what.find("byte " + std::to_string(bad.offset) + ":"), std::string::npos) << what;
  }
}

TEST(UscData, MalformedFilesAreRefusedWithFileAndOffset) {
  HairModel model;
  model.strands = {{{0, 1.8f, 0}, {0, 1.7f, 0}},
                   {{0.1f, 1.8f, 0}},
                   {{0, 1.8f, 0.1f}, {0, 1.7f, 0.1f}, {0, 1.6f, 0.1f}}};
  const std::vector<uint8_t> good = SerializeUscData(model);  // strands at bytes 4, 32, 48
  std::vector<BadCase> cases;
  cases.push_back({"empty", {}, 0});
  cases.push_back({"short_count", {1, 0}, 0});
  auto with = [&](const std::string& name, size_t at, auto value, int64_t offset) {
    std::vector<uint8_t> b = good;
    Put(&b, at, value);
    cases.push_back({name, b, offset});
  };
  with("negative_strand_count", 0, int32_t{-3}, 0);
  with("absurd_strand_count", 0, int32_t{100000000}, 0);
  with("negative_point_count", 32, int32_t{-1}, 32);
  with("absurd_point_count", 32, int32_t{0x7fffffff}, 32);
  with("point_count_past_end", 48, int32_t{4}, 48);
  with("nan", 56, std::numeric_limits<float>::quiet_NaN(), 56);
  with("inf", 24, -std::numeric_limits<float>::infinity(), 24);
  std::vector<uint8_t> cut(good.begin(), good.end() - 5);
  cases.push_back({"truncated", cut, 48});
  std::vector<uint8_t> longer = good;
  longer.push_back(0);
  cases.push_back({"trailing", longer, static_cast<int64_t>(good.size())});
  with("too_few_strands", 0, int32_t{2}, 48);  // then strand 3 is "trailing"
  for (const BadCase& c : cases) ExpectRefused(".data", c);
}

TEST(CyHair, MalformedFilesAreRefusedWithFileAndOffset) {
  HairModel model;
  model.strands = {{{0, 1.8f, 0}, {0, 1.7f, 0}},
                   {{0.1f, 1.8f, 0}},
                   {{0, 1.8f, 0.1f}, {0, 1.7f, 0.1f}, {0, 1.6f, 0.1f}}};
  const std::vector<uint8_t> good =
      SerializeHairFile(MakeHairFileContents(model));  // points at 134
  ASSERT_EQ(good.size(), 134u + 72);
  std::vector<BadCase> cases;
  auto with = [&](const std::string& name, size_t at, auto value, int64_t offset) {
    std::vector<uint8_t> b = good;
    Put(&b, at, value);
    cases.push_back({name, b, offset});
  };
  with("wrong_signature", 0, uint32_t{0x58524941}, 0);  // "AIRX"
  cases.push_back({"tiny", {'H', 'A'}, 2});
  cases.push_back(
      {"truncated_header", std::vector<uint8_t>(good.begin(), good.begin() + 100), 100});
  cases.push_back({"truncated_points", std::vector<uint8_t>(good.begin(), good.end() - 4), 134});
  with("absurd_strand_count", 4, uint32_t{0xffffffff}, 4);
  with("point_count_disagrees", 8, uint32_t{7}, 8);
  with("absurd_point_count", 8, uint32_t{0x40000000}, 8);
  with("no_points_bit", 12, uint32_t{1}, 12);
  with("thickness_missing", 12, uint32_t{kHairHasSegments | kHairHasPoints | kHairHasThickness},
       206);
  with("nan", 134 + 4 * 7, std::numeric_limits<float>::quiet_NaN(), 134 + 28);
  with("inf", 134, std::numeric_limits<float>::infinity(), 134);
  std::vector<uint8_t> longer = good;
  longer.insert(longer.end(), {1, 2, 3});
  cases.push_back({"trailing", longer, static_cast<int64_t>(good.size())});
  // Without the segments array, P must be n × (default + 1).
  std::vector<uint8_t> noseg = SerializeHairFile(MakeHairFileContents(MakeTestModel(3, 4, 0, 5)));
  Put<uint32_t>(&noseg, 16, 5);
  cases.push_back({"default_segments_disagree", noseg, 8});
  for (const BadCase& c : cases) ExpectRefused(".hair", c);
}

// ---------------------------------------------------------------------------------------------
// Writers: refusals leave nothing behind; dispatcher errors.

TEST(StrandIo, FailedWritesLeaveNoFileAndKeepTheOldOne) {
  TempDir tmp;
  HairModel bad = MakeTestModel(5, 10, 10);
  bad.strands[3].back().y() = std::numeric_limits<float>::quiet_NaN();
  for (const std::string& ext : WritableStrandExtensions()) {
    EXPECT_THROW(WriteHairModel(tmp.Path("bad" + ext), bad), InvalidArgument) << ext;
  }
  EXPECT_TRUE(tmp.Files().empty());
  // A 0-point strand cannot be stored in .hair; the earlier file stays untouched.
  const std::string path = tmp.Path("keep.hair");
  WriteHairModel(path, MakeTestModel(6, 10, 10));
  const std::vector<uint8_t> before = ReadAll(path);
  HairModel zero = MakeTestModel(6, 10, 10);
  zero.strands[2].clear();
  try {
    WriteHairModel(path, zero);
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("strand 2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadAll(path), before);
  EXPECT_EQ(tmp.Files().size(), 1u);
}

TEST(StrandIo, ExtensionsChooseTheFormat) {
  TempDir tmp;
  const HairModel model = MakeTestModel(8, 20, 10);
  WriteHairModel(tmp.Path("UP.DATA"), model);
  EXPECT_TRUE(SameModel(ReadHairModel(tmp.Path("UP.DATA")), model));
  try {
    WriteHairModel(tmp.Path("x.abc"), model);
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("x.abc"), std::string::npos);
    EXPECT_NE(what.find(".data, .hair, .usda, .ply, .obj"), std::string::npos) << what;
  }
  WriteHairModel(tmp.Path("m.usda"), model);
  try {
    ReadHairModel(tmp.Path("m.usda"));
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(".data, .hair"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadHairModel(tmp.Path("missing.hair")), IoError);
  // A folder is named as one, with or without a strand extension.
  for (const std::string name : {"folder", "folder.data"}) {
    std::filesystem::create_directories(tmp.Path(name));
    try {
      ReadHairModel(tmp.Path(name));
      ADD_FAILURE() << name;
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()), tmp.Path(name) + ": is a folder, not a file");
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Text writers, parsed back.

std::string ReadText(const std::string& path) {
  const std::vector<uint8_t> b = ReadAll(path);
  return std::string(b.begin(), b.end());
}

// The numbers inside the brackets following `key` (e.g. "int[] curveVertexCounts = ["), ignoring
// parentheses and commas.
std::vector<double> NumbersAfter(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return {};
  const size_t end = text.find(']', at + key.size());
  std::string body = text.substr(at + key.size(), end - at - key.size());
  for (char& c : body) {
    if (c == '(' || c == ')' || c == ',') c = ' ';
  }
  std::istringstream in(body);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

std::vector<const Strand*> Drawn(const HairModel& model) {
  std::vector<const Strand*> v;
  for (const Strand& s : model.strands) {
    if (s.size() >= 2) v.push_back(&s);
  }
  return v;
}

TEST(Usda, ParsedBackCountsPointsWidthsAndStageMetadata) {
  TempDir tmp;
  const HairModel model = MakeTestModel(21, 120, 30);
  const std::vector<const Strand*> drawn = Drawn(model);
  ASSERT_LT(drawn.size(), model.strands.size());
  const std::string path = tmp.Path("hair.usda");
  WriteHairModel(path, model);
  const std::string t = ReadText(path);
  EXPECT_EQ(t.rfind("#usda 1.0\n", 0), 0u);
  EXPECT_NE(t.find("upAxis = \"Y\""), std::string::npos);
  EXPECT_NE(t.find("metersPerUnit = 1\n"), std::string::npos);
  EXPECT_NE(t.find("defaultPrim = \"hair\""), std::string::npos);
  EXPECT_NE(t.find("def BasisCurves \"strands\""), std::string::npos);
  EXPECT_NE(t.find("uniform token type = \"linear\""), std::string::npos);
  const std::vector<double> counts = NumbersAfter(t, "int[] curveVertexCounts = [");
  ASSERT_EQ(counts.size(), drawn.size());
  size_t total = 0;
  for (size_t i = 0; i < drawn.size(); ++i) {
    EXPECT_EQ(counts[i], drawn[i]->size());
    total += drawn[i]->size();
  }
  const std::vector<double> pts = NumbersAfter(t, "point3f[] points = [");
  ASSERT_EQ(pts.size(), 3 * total);
  for (int k = 0; k < 3; ++k) {  // shortest round-trip text reads back to the same float
    EXPECT_EQ(static_cast<float>(pts[k]), drawn.front()->front()[k]);
    EXPECT_EQ(static_cast<float>(pts[pts.size() - 3 + k]), drawn.back()->back()[k]);
  }
  const std::vector<double> widths = NumbersAfter(t, "float[] widths = [");
  ASSERT_EQ(widths.size(), 1u);
  EXPECT_FLOAT_EQ(widths[0], 1e-4);
  EXPECT_NE(t.find("interpolation = \"constant\""), std::string::npos);
  const std::vector<double> extent = NumbersAfter(t, "float3[] extent = [");
  ASSERT_EQ(extent.size(), 6u);
  const HairModelStats st = ComputeHairModelStats(model);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(extent[k], st.box_min[k]);
    EXPECT_GE(extent[3 + k], st.box_max[k]);
  }
  // Tapered widths: one per vertex, root width first, tip width last.
  StrandWriteOptions taper;
  taper.usda.tip_width_m = 2e-5;
  WriteHairModel(path, model, taper);
  const std::string t2 = ReadText(path);
  const std::vector<double> w2 = NumbersAfter(t2, "float[] widths = [");
  ASSERT_EQ(w2.size(), total);
  EXPECT_FLOAT_EQ(w2.front(), 1e-4);
  EXPECT_FLOAT_EQ(w2[drawn[0]->size() - 1], 2e-5);
  EXPECT_NE(t2.find("interpolation = \"vertex\""), std::string::npos);
  taper.usda.tip_width_m = 0;
  EXPECT_THROW(WriteHairModel(path, model, taper), InvalidArgument);
}

struct PlyData {
  std::vector<float> xyz;
  std::vector<int32_t> edges;
};

PlyData ParsePly(const std::string& text) {
  PlyData d;
  const size_t end = text.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  std::istringstream header(text.substr(0, end));
  std::string line, format;
  size_t vertices = 0, edges = 0;
  std::vector<std::string> props;
  while (std::getline(header, line)) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "format") l >> format;
    if (word == "element") {
      std::string name;
      size_t count;
      l >> name >> count;
      (name == "vertex" ? vertices : edges) = count;
    }
    if (word == "property") props.push_back(line);
  }
  EXPECT_EQ(props,
            (std::vector<std::string>{"property float x", "property float y", "property float z",
                                      "property int vertex1", "property int vertex2"}));
  const char* body = text.data() + end + 11;
  d.xyz.resize(3 * vertices);
  d.edges.resize(2 * edges);
  if (format == "binary_little_endian") {
    EXPECT_EQ(text.size() - end - 11, 12 * vertices + 8 * edges);
    std::memcpy(d.xyz.data(), body, 12 * vertices);
    std::memcpy(d.edges.data(), body + 12 * vertices, 8 * edges);
  } else {
    EXPECT_EQ(format, "ascii");
    std::istringstream in(std::string(body, text.data() + text.size()));
    for (float& v : d.xyz) in >> v;
    for (int32_t& v : d.edges) in >> v;
    EXPECT_TRUE(static_cast<bool>(in));
  }
  return d;
}

TEST(Ply, BinaryAndAsciiParsedBack) {
  TempDir tmp;
  const HairModel model = MakeTestModel(22, 80, 25);
  const std::vector<const Strand*> drawn = Drawn(model);
  size_t total = 0;
  for (const Strand* s : drawn) total += s->size();
  for (bool binary : {true, false}) {
    StrandWriteOptions opt;
    opt.ply.binary = binary;
    const std::string path = tmp.Path(binary ? "b.ply" : "a.ply");
    WriteHairModel(path, model, opt);
    const PlyData d = ParsePly(ReadText(path));
    ASSERT_EQ(d.xyz.size(), 3 * total);
    ASSERT_EQ(d.edges.size(), 2 * (total - drawn.size()));
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(d.xyz[k], drawn.front()->front()[k]);
      EXPECT_EQ(d.xyz[d.xyz.size() - 3 + k], drawn.back()->back()[k]);
    }
    // Edges join consecutive points and never cross from one strand to the next.
    size_t e = 0, base = 0;
    for (const Strand* s : drawn) {
      for (size_t i = 0; i + 1 < s->size(); ++i, ++e) {
        ASSERT_EQ(d.edges[2 * e], static_cast<int32_t>(base + i));
        ASSERT_EQ(d.edges[2 * e + 1], static_cast<int32_t>(base + i + 1));
      }
      base += s->size();
    }
  }
}

// The `v` points and the index lists of the `l` lines of an OBJ file.
struct ObjLines {
  std::vector<Eigen::Vector3f> v;
  std::vector<std::vector<int>> l;
};
ObjLines ParseObjLines(const std::string& path) {
  ObjLines obj;
  std::istringstream in(ReadText(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Eigen::Vector3f p;
      fields >> p.x() >> p.y() >> p.z();
      obj.v.push_back(p);
    } else if (tag == "l") {
      obj.l.emplace_back();
      int i;
      while (fields >> i) obj.l.back().push_back(i);
    }
  }
  return obj;
}

TEST(Obj, ParsedBackVerticesAndSegmentLines) {
  TempDir tmp;
  const HairModel model = MakeTestModel(23, 90, 20);
  const std::vector<const Strand*> drawn = Drawn(model);
  const std::string path = tmp.Path("h.obj");
  // Default: every point once, then one two-index line per segment, strand by strand.
  WriteHairModel(path, model);
  const ObjLines segments = ParseObjLines(path);
  size_t e = 0, points = 0;
  int base = 1;
  for (const Strand* s : drawn) {
    for (size_t i = 0; i < s->size(); ++i) {
      ASSERT_LT(points, segments.v.size());
      EXPECT_EQ(segments.v[points++], (*s)[i]);
    }
    for (size_t i = 0; i + 1 < s->size(); ++i, ++e) {
      ASSERT_LT(e, segments.l.size());
      EXPECT_EQ(segments.l[e], (std::vector<int>{base + int(i), base + int(i) + 1}));
    }
    base += static_cast<int>(s->size());
  }
  EXPECT_EQ(points, segments.v.size());
  EXPECT_EQ(e, segments.l.size());
  EXPECT_EQ(segments.v.size() - segments.l.size(), drawn.size());  // a chain per strand
  // Polylines: the same points, one line per strand.
  StrandWriteOptions polylines;
  polylines.obj.polylines = true;
  WriteHairModel(path, model, polylines);
  const ObjLines obj = ParseObjLines(path);
  EXPECT_EQ(obj.v, segments.v);
  ASSERT_EQ(obj.l.size(), drawn.size());
  int next = 1;
  for (size_t s = 0; s < drawn.size(); ++s) {
    ASSERT_EQ(obj.l[s].size(), drawn[s]->size());
    for (size_t i = 0; i < obj.l[s].size(); ++i) ASSERT_EQ(obj.l[s][i], next++);
  }
  EXPECT_EQ(obj.v.size(), static_cast<size_t>(next - 1));
}

// ---------------------------------------------------------------------------------------------

TEST(HairStats, KnownModel) {
  HairModel model;
  model.strands.push_back({{0, 2, 0}});                                       // 1 point
  model.strands.push_back({{0, 2, 0}, {0, 1.9f, 0}});                         // 10 cm
  model.strands.push_back({{0.1f, 2, 0}, {0.1f, 1.9f, 0}, {0.1f, 1.6f, 0}});  // 40 cm
  model.strands.push_back({{-0.2f, 2, 0.05f},
                           {-0.2f, 1.8f, 0.05f},
                           {-0.2f, 1.8f, -0.05f},
                           {-0.2f, 1.8f, -0.1f}});  // 35 cm
  const HairModelStats st = ComputeHairModelStats(model);
  EXPECT_EQ(st.strands, 4);
  EXPECT_EQ(st.non_empty_strands, 3);
  EXPECT_EQ(st.points, 10);
  EXPECT_EQ(st.min_points, 1);
  EXPECT_EQ(st.max_points, 4);
  EXPECT_DOUBLE_EQ(st.median_points, 2.5);
  EXPECT_NEAR(st.min_length_cm, 10, 1e-4);
  EXPECT_NEAR(st.median_length_cm, 35, 1e-4);
  EXPECT_NEAR(st.max_length_cm, 40, 1e-4);
  EXPECT_EQ(st.box_min, Eigen::Vector3f(-0.2f, 1.6f, -0.1f));
  EXPECT_EQ(st.box_max, Eigen::Vector3f(0.1f, 2, 0.05f));
}

}  // namespace
}  // namespace hairgan
