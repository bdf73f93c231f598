#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/hairgen/hairstyle_stats.h"
#include "hairgan/hairgen/splat_preview.h"

namespace hairgan {
namespace {

const Bust& TestBust() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

// Params of test hairstyle k: family k mod 8, part and front cycling too, 500 strands.
HairstyleParams TestParams(int k, int strands = 500) {
  Rng rng = Rng::ForTask(2024, k);
  HairstyleParams p = RandomHairstyleParams(static_cast<Family>(k % kFamilyCount), rng);
  p.part = static_cast<Part>((k / kFamilyCount) % 3);
  p.front = static_cast<Front>((k + k / kFamilyCount) % 3);
  if (p.part != Part::kSide) p.part_offset = 0;
  p.strand_count = strands;
  p.points_per_strand = 60;
  return p;
}

bool SameBytes(const HairModel& a, const HairModel& b) {
  if (a.strands.size() != b.strands.size()) return false;
  for (size_t i = 0; i < a.strands.size(); ++i) {
    if (a.strands[i].size() != b.strands[i].size()) return false;
    if (std::memcmp(a.strands[i].data(), b.strands[i].data(),
                    a.strands[i].size() * sizeof(Eigen::Vector3f)) != 0)
      return false;
  }
  return true;
}

TEST(HairstyleParams, NamesRoundTripAndUnknownNamesThrow) {
  for (int f = 0; f < kFamilyCount; ++f)
    EXPECT_EQ(static_cast<int>(ParseFamily(FamilyName(static_cast<Family>(f)))), f);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(static_cast<int>(ParsePart(PartName(static_cast<Part>(i)))), i);
    EXPECT_EQ(static_cast<int>(ParseFront(FrontName(static_cast<Front>(i)))), i);
  }
  EXPECT_THROW(ParseFamily("mohawk"), InvalidArgument);
  try {
    ParseFamily("mohawk");
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("mohawk"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("long_wavy"), std::string::npos);
  }
}

TEST(HairstyleParams, JsonRoundTripIsExact) {
  for (int k = 0; k < 16; ++k) {
    const HairstyleParams p = TestParams(k);
    const nlohmann::json j = ToJson(p);
    const HairstyleParams q = HairstyleParamsFromJson(nlohmann::json::parse(j.dump()));
    EXPECT_EQ(ToJson(q).dump(), j.dump());
    EXPECT_EQ(q.seed, p.seed);
    EXPECT_EQ(q.length_top, p.length_top);
    EXPECT_EQ(q.family, p.family);
  }
}

TEST(HairstyleParams, JsonErrorsNameTheField) {
  nlohmann::json j = ToJson(TestParams(3));
  j.erase("curl_pitch");
  try {
    HairstyleParamsFromJson(j);
    FAIL() << "missing field accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("curl_pitch"), std::string::npos);
  }
  j = ToJson(TestParams(3));
  j["gravity"] = 7.0;
  EXPECT_THROW(HairstyleParamsFromJson(j), InvalidArgument);
  j = ToJson(TestParams(3));
  j["front"] = "mullet";
  EXPECT_THROW(HairstyleParamsFromJson(j), InvalidArgument);
}

TEST(HairstyleParams, RandomParamsPassCheckForEveryFamily) {
  Rng rng(5);
  for (int k = 0; k < 400; ++k) {
    const HairstyleParams p = RandomHairstyleParams(static_cast<Family>(k % kFamilyCount), rng);
    EXPECT_NO_THROW(p.Check()) << FamilyName(p.family);
  }
  HairstyleParams bad;
  bad.points_per_strand = 1;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  EXPECT_THROW(GenerateHairstyle(bad, TestBust()), InvalidArgument);
}

TEST(HairstyleParams, FamilyMixMatchesUscCounts) {
  const auto& mix = FamilyMix();
  double total = 0;
  for (double w : mix) total += w;
  EXPECT_DOUBLE_EQ(total, 353.0);
  Rng rng(11);
  const int draws = 40000;
  std::array<int, kFamilyCount> counts{};
  for (int i = 0; i < draws; ++i) counts[static_cast<int>(SampleHairstyleParams(rng).family)]++;
  for (int f = 0; f < kFamilyCount; ++f)
    EXPECT_NEAR(counts[f] / double(draws), mix[f] / total, 0.01)
        << FamilyName(static_cast<Family>(f));
  // §11: about 45 % short, 27 % medium, 28 % long; 39 % curly or wavy.
  const double curly = (counts[5] + counts[6] + counts[7]) / double(draws);
  EXPECT_NEAR(curly, 0.38, 0.03);
}

// The main invariants, 20 seeds across all families, parts and fronts.
class GeneratedHairstyle : public ::testing::TestWithParam<int> {};

TEST_P(GeneratedHairstyle, RootsOnScalpNothingInsideLengthsInRangeFaceClear) {
  const Bust& bust = TestBust();
  const HairstyleParams p = TestParams(GetParam());
  const HairModel model = GenerateHairstyle(p, bust);
  ASSERT_EQ(static_cast<int>(model.strands.size()), p.strand_count);
  const LengthRange range = FamilyLengthRange(p.family);
  const std::vector<Eigen::Vector3d> marks = bust.Landmarks();
  double brow_y = -1;
  for (int i = 17; i <= 26; ++i) brow_y = std::max(brow_y, marks[i].y());
  const double mouth_y = marks[51].y(), nose_z = marks[30].z();
  int off_scalp = 0, inside = 0, bad_length = 0, on_face = 0;
  double min_sd = 1;
  for (const Strand& s : model.strands) {
    ASSERT_EQ(static_cast<int>(s.size()), p.points_per_strand);
    off_scalp += bust.OnScalp(s[0].cast<double>(), 1e-3) ? 0 : 1;
    for (size_t j = 1; j < s.size(); ++j) {
      const Eigen::Vector3d q = s[j].cast<double>();
      const double sd = bust.SignedDistance(q);
      min_sd = std::min(min_sd, sd);
      inside += sd < -1e-3 ? 1 : 0;
      // In front of the eyes / cheeks, between the brows and the mouth, near the mid-line.
      on_face += (std::abs(q.x()) < 0.045 && q.y() < brow_y - 0.005 && q.y() > mouth_y &&
                  q.z() > nose_z - 0.07)
                     ? 1
                     : 0;
    }
    const double len = StrandLength(s);
    bad_length += (len < range.min || len > range.max) ? 1 : 0;
  }
  EXPECT_EQ(off_scalp, 0);
  EXPECT_EQ(inside, 0) << "min signed distance " << min_sd;
  EXPECT_EQ(bad_length, 0) << FamilyName(p.family);
  EXPECT_EQ(on_face, 0) << FamilyName(p.family) << " " << FrontName(p.front);
}

TEST_P(GeneratedHairstyle, SameBytesForSameSeedAndAnyThreadCount) {
  const HairstyleParams p = TestParams(GetParam(), 200);
  const int threads = ThreadCount();
  SetThreadCount(1);
  const HairModel a = GenerateHairstyle(p, TestBust());
  SetThreadCount(3);
  const HairModel b = GenerateHairstyle(p, TestBust());
  SetThreadCount(threads);
  EXPECT_TRUE(SameBytes(a, b));
  HairstyleParams other = p;
  other.seed += 1;
  EXPECT_FALSE(SameBytes(a, GenerateHairstyle(other, TestBust())));
}

INSTANTIATE_TEST_SUITE_P(Seeds, GeneratedHairstyle, ::testing::Range(0, 20));

TEST(MirrorHairModel, FlipsXAndRoundTrips) {
  const HairModel model = GenerateHairstyle(TestParams(9, 200), TestBust());
  const HairModel mirrored = MirrorHairModel(model);
  ASSERT_EQ(mirrored.strands.size(), model.strands.size());
  for (size_t i = 0; i < model.strands.size(); ++i)
    for (size_t j = 0; j < model.strands[i].size(); ++j) {
      EXPECT_EQ(mirrored.strands[i][j].x(), -model.strands[i][j].x());
      EXPECT_EQ(mirrored.strands[i][j].y(), model.strands[i][j].y());
      EXPECT_EQ(mirrored.strands[i][j].z(), model.strands[i][j].z());
    }
  EXPECT_TRUE(SameBytes(MirrorHairModel(mirrored), model));
  // The bust is symmetric: the mirror image stays outside it too.
  for (const Strand& s : mirrored.strands)
    for (size_t j = 1; j < s.size(); ++j)
      ASSERT_GT(TestBust().SignedDistance(s[j].cast<double>()), -1e-3);
}

TEST(GenerateHairstyle, SidePartMovesWithItsSign) {
  // With a side part at +x the hair on top near x = +2 cm goes towards −x... more hair crosses
  // the mid-line from the +x side than from the −x side.
  auto crossing = [](double offset) {
    HairstyleParams p = TestParams(2, 800);
    p.part = Part::kSide;
    p.front = Front::kNatural;
    p.part_offset = offset;
    const HairModel m = GenerateHairstyle(p, TestBust());
    int from_plus = 0, from_minus = 0;
    for (const Strand& s : m.strands) {
      if (s[0].y() < 1.84) continue;
      const bool crossed = (s[0].x() > 0) != (s[s.size() / 3].x() > 0);
      if (crossed) (s[0].x() > 0 ? from_plus : from_minus)++;
    }
    return from_plus - from_minus;
  };
  EXPECT_GT(crossing(0.04), 10);
  EXPECT_LT(crossing(-0.04), -10);
}

TEST(GenerateHairstyle, FringeHangsOverForeheadAboveTheBrows) {
  const Bust& bust = TestBust();
  HairstyleParams p = TestParams(3, 1500);  // shoulder length
  p.front = Front::kFringe;
  const HairModel m = GenerateHairstyle(p, bust);
  const std::vector<Eigen::Vector3d> marks = bust.Landmarks();
  double brow_y = -1;
  for (int i = 17; i <= 26; ++i) brow_y = std::max(brow_y, marks[i].y());
  int over_forehead = 0, below_brows = 0;
  for (const Strand& s : m.strands)
    for (const Eigen::Vector3f& q : s) {
      if (std::abs(q.x()) > 0.04 || q.z() < marks[30].z() - 0.06) continue;
      if (q.y() > brow_y && q.y() < brow_y + 0.03) ++over_forehead;
      if (q.y() < brow_y - 0.003 && q.y() > marks[30].y()) ++below_brows;
    }
  EXPECT_GT(over_forehead, 100);
  EXPECT_EQ(below_brows, 0);
}

// Hair longer than the ears covers them: seen from the side, strands pass outside the ear, not
// only outside the side of the head next to it. Per 4 mm cell of (y, z) over the right ear (where
// the bust reaches beyond x = 9 cm: only the ear does) and over the head behind and in front of it,
// the number of strands with a point outside the bust surface there. Measured on this long straight
// style (3,000 strands): 3.0 per ear cell against 10.5 beside it (0.29); with the shell measured
// from the bust alone, which pulled the hair into the creases around the ear, 0.9 against 11.9
// (0.08). (On the test's bob both give about 0.3; on the bob of `hairgan hairstyles --seed 4242`,
// whose renders showed the ear bare with the bust-only shell, 0.22 with it and 0.34 now.)
TEST(GenerateHairstyle, HairLongerThanTheEarsCoversThem) {
  const Bust& bust = TestBust();
  HairstyleParams p = TestParams(4, 3000);  // long straight
  const HairModel m = GenerateHairstyle(p, bust);
  constexpr double kCell = 0.004, kY0 = 1.64, kY1 = 1.78, kZ0 = -0.09, kZ1 = 0.03;
  const int ny = static_cast<int>((kY1 - kY0) / kCell), nz = static_cast<int>((kZ1 - kZ0) / kCell);
  std::vector<double> outer(ny * nz, -1);
  for (int i = 0; i < ny; ++i) {
    for (int k = 0; k < nz; ++k) {
      const Eigen::Vector3d o(0.3, kY0 + (i + 0.5) * kCell, kZ0 + (k + 0.5) * kCell);
      const std::optional<double> t = bust.RayCast(o, Eigen::Vector3d(-1, 0, 0), 0.3);
      if (t) outer[i * nz + k] = 0.3 - *t;
    }
  }
  std::vector<int> count(ny * nz, 0);
  for (const Strand& s : m.strands) {
    std::vector<char> seen(ny * nz, 0);
    for (const Eigen::Vector3f& q : s) {
      const int i = static_cast<int>(std::floor((q.y() - kY0) / kCell));
      const int k = static_cast<int>(std::floor((q.z() - kZ0) / kCell));
      if (i < 0 || i >= ny || k < 0 || k >= nz || outer[i * nz + k] < 0) continue;
      if (q.x() > outer[i * nz + k] && !seen[i * nz + k]) seen[i * nz + k] = 1, ++count[i * nz + k];
    }
  }
  double ear = 0, head = 0;
  int ear_cells = 0, head_cells = 0;
  for (int c = 0; c < ny * nz; ++c) {
    if (outer[c] > 0.09)
      ear += count[c], ++ear_cells;
    else if (outer[c] > 0.05)
      head += count[c], ++head_cells;
  }
  ASSERT_GT(ear_cells, 50);
  ASSERT_GT(head_cells, 50);
  ear /= ear_cells;
  head /= head_cells;
  std::printf("strands per 4 mm cell over the ear %.1f, over the head beside it %.1f\n", ear, head);
  EXPECT_GT(ear, 0.2 * head);
}

// Frizz bends strands smoothly: over the last third of short straight strands with 100 points
// (about 1.2 mm apart), the turning angle between consecutive segments stays small. Point-to-point
// frizz (independent noise per point) kinked them (measured on this style: median 43.5°, 90th
// percentile 96.5°; renders of short cuts looked woolly); the value noise over arc length gives
// 2.7° / 7.2°.
TEST(GenerateHairstyle, FrizzBendsShortHairSmoothly) {
  HairstyleParams p = TestParams(1, 300);  // short layered
  p.points_per_strand = 100;
  p.frizz = 0.0015;  // the top of the short-layered draw
  const HairModel m = GenerateHairstyle(p, TestBust());
  std::vector<double> turns;
  for (const Strand& s : m.strands) {
    for (size_t j = 2 * s.size() / 3; j + 1 < s.size(); ++j) {
      const Eigen::Vector3f a = s[j] - s[j - 1], b = s[j + 1] - s[j];
      if (a.norm() < 1e-6f || b.norm() < 1e-6f) continue;
      turns.push_back(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f)) * 180 /
                      M_PI);
    }
  }
  ASSERT_GT(turns.size(), 1000u);
  std::sort(turns.begin(), turns.end());
  const double median = turns[turns.size() / 2], p90 = turns[turns.size() * 9 / 10];
  std::printf("turning angle near the tips: median %.2f deg, 90th percentile %.2f deg\n", median,
              p90);
  EXPECT_LT(median, 5.0);
  EXPECT_LT(p90, 12.0);
}

// Per family: length p50 and tip y p50 of 4 hairstyles lie in (about) the USC class's p10–p90
// range, and the lateral spread |x| p90 within a few cm of the table (DESIGN.md §11).
TEST(GenerateHairstyle, FamilyStatisticsNearUscTable) {
  for (int f = 0; f < kFamilyCount; ++f) {
    HairModel all;
    for (int k = 0; k < 4; ++k) {
      Rng rng = Rng::ForTask(77, f * 10 + k);
      HairstyleParams p = RandomHairstyleParams(static_cast<Family>(f), rng);
      p.strand_count = 300;
      p.points_per_strand = 50;
      HairModel m = GenerateHairstyle(p, TestBust());
      all.strands.insert(all.strands.end(), m.strands.begin(), m.strands.end());
    }
    const StrandStatistics s = ComputeStrandStatistics(all);
    const StrandStatistics t = UscClassStatistics(static_cast<Family>(f));
    const std::string name = FamilyName(static_cast<Family>(f));
    std::printf(
        "%-16s length cm %.1f/%.1f/%.1f vs %.0f/%.0f/%.0f, tip y %.2f/%.2f/%.2f vs "
        "%.2f/%.2f/%.2f, |x| p90 %.1f vs %.1f cm\n",
        name.c_str(), s.length_cm[0], s.length_cm[1], s.length_cm[2], t.length_cm[0],
        t.length_cm[1], t.length_cm[2], s.tip_y[0], s.tip_y[1], s.tip_y[2], t.tip_y[0], t.tip_y[1],
        t.tip_y[2], s.abs_x_p90_cm, t.abs_x_p90_cm);
    // The table's p10–p90 range widened by a quarter of its width on each side.
    const double dl = 0.25 * (t.length_cm[2] - t.length_cm[0]),
                 dy = 0.25 * (t.tip_y[2] - t.tip_y[0]);
    EXPECT_GE(s.length_cm[1], t.length_cm[0] - dl) << name;
    EXPECT_LE(s.length_cm[1], t.length_cm[2] + dl) << name;
    EXPECT_GE(s.tip_y[1], t.tip_y[0] - dy) << name;
    EXPECT_LE(s.tip_y[1], t.tip_y[2] + dy) << name;
    EXPECT_NEAR(s.abs_x_p90_cm, t.abs_x_p90_cm, 6.0) << name;
    EXPECT_LE(s.abs_x_p90_cm, 17.0) << name;
  }
}

TEST(ComputeStrandStatistics, KnownAnswer) {
  HairModel m;
  for (int i = 1; i <= 10; ++i)
    m.strands.push_back({Eigen::Vector3f(0, 1.8f, 0), Eigen::Vector3f(0, 1.8f - 0.01f * i, 0)});
  m.strands.push_back({Eigen::Vector3f(0.5f, 1.8f, 0)});  // "no hair": not counted for lengths
  const StrandStatistics s = ComputeStrandStatistics(m);
  EXPECT_NEAR(s.length_cm[0], 1, 1e-4);
  EXPECT_NEAR(s.length_cm[1], 5, 1e-4);
  EXPECT_NEAR(s.length_cm[2], 9, 1e-4);
  EXPECT_NEAR(s.tip_y[1], 1.74, 1e-6);  // nearest rank: 5th of 10
}

TEST(SplatPreview, DrawsHairAndBust) {
  const HairModel m = GenerateHairstyle(TestParams(4, 300), TestBust());
  const Image image = SplatPreview(m, TestBust(), 64);
  ASSERT_EQ(image.width, 4 * 64);
  ASSERT_EQ(image.height, 64);
  int white = 0, hair = 0;
  for (int v = 0; v < 64; ++v)
    for (int u = 0; u < 64; ++u) {
      const float r = image.at(u, v, 0), b = image.at(u, v, 2);
      white += r == 1.0f ? 1 : 0;
      hair += (r - b > 0.15f && b < 0.3f) ? 1 : 0;
    }
  EXPECT_GT(white, 500);
  EXPECT_GT(hair, 100);
}

}  // namespace
}  // namespace hairgan
