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
    EXPECT_EQ(static_cast<int>(ParseTie(TieName(static_cast<Tie>(i)))), i);
  }
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(static_cast<int>(ParseTuck(TuckName(static_cast<Tuck>(i)))), i);
  EXPECT_THROW(ParseTie("braid"), InvalidArgument);
  EXPECT_THROW(ParseFamily("mohawk"), InvalidArgument);
  try {
    ParseFamily("mohawk");
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("mohawk"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("long_wavy"), std::string::npos);
  }
}

TEST(HairstyleParams, JsonRoundTripIsExact) {
  for (int k = 0; k < 3 * kFamilyCount; ++k) {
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
  j = ToJson(TestParams(3));
  j["tie"] = "braid";
  EXPECT_THROW(HairstyleParamsFromJson(j), InvalidArgument);
  j = ToJson(TestParams(3));
  j["tie_radius"] = 0.5;
  EXPECT_THROW(HairstyleParamsFromJson(j), InvalidArgument);
}

// A manifest written before the variation fields existed reads with their defaults.
TEST(HairstyleParams, JsonWithoutVariationFieldsReadsDefaults) {
  Rng rng(8);
  HairstyleParams p = RandomHairstyleParams(Family::kPonytail, rng);
  p.sweep = 0.4;
  p.tuck = Tuck::kBoth;
  nlohmann::json j = ToJson(p);
  for (const char* key : {"sweep", "asymmetry", "tuck", "tie", "tie_elevation", "tie_radius",
                          "tail_radius", "bun_radius", "bun_flatten", "tendrils"})
    ASSERT_EQ(j.erase(key), 1u) << key;
  const HairstyleParams q = HairstyleParamsFromJson(j);
  const HairstyleParams defaults;
  EXPECT_EQ(q.tie, Tie::kNone);
  EXPECT_EQ(q.tuck, Tuck::kNone);
  EXPECT_EQ(q.sweep, 0.0);
  EXPECT_EQ(q.tie_radius, defaults.tie_radius);
  EXPECT_EQ(q.length_top, p.length_top);
  EXPECT_EQ(q.family, Family::kPonytail);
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
  double total = 0, usc = 0;
  for (int f = 0; f < kFamilyCount; ++f) {
    total += mix[f];
    if (IsUscFamily(static_cast<Family>(f))) usc += mix[f];
  }
  EXPECT_DOUBLE_EQ(usc, 353.0);
  EXPECT_DOUBLE_EQ(total, 493.0);
  Rng rng(11);
  const int draws = 40000;
  std::array<int, kFamilyCount> counts{};
  for (int i = 0; i < draws; ++i) counts[static_cast<int>(SampleHairstyleParams(rng).family)]++;
  for (int f = 0; f < kFamilyCount; ++f)
    EXPECT_NEAR(counts[f] / double(draws), mix[f] / total, 0.01)
        << FamilyName(static_cast<Family>(f));
  // §11: among the USC families about 39 % curly or wavy.
  int usc_draws = 0;
  for (int f = 0; f < 8; ++f) usc_draws += counts[f];
  const double curly = (counts[5] + counts[6] + counts[7]) / double(usc_draws);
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
  double bad_value = 0;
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
    if (len < range.min || len > range.max) ++bad_length, bad_value = len;
  }
  EXPECT_EQ(off_scalp, 0);
  EXPECT_EQ(inside, 0) << "min signed distance " << min_sd;
  EXPECT_EQ(bad_length, 0) << FamilyName(p.family) << ", e.g. " << bad_value << " m";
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

// Every family twice (k mod kFamilyCount), with the parts and fronts cycling.
INSTANTIATE_TEST_SUITE_P(Seeds, GeneratedHairstyle, ::testing::Range(0, 2 * kFamilyCount));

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
// only outside the side of the head next to it (StrandsOverEar below). Measured on this long
// straight style (3,000 strands): 2.6 per ear cell against 12.7 beside it (0.20); with the shell
// measured from the bust alone, which pulled the hair into the creases around the ear, the ear
// cells had about a twelfth of the head cells' strands (0.08).
// Strands per 4 mm (y, z) cell, seen from the side `side` (±1 = from +x / −x), that pass outside
// the bust surface there: {over the ear, over the head beside it}. Ear cells are those where the
// bust reaches more than 1.2 cm beyond the median reach of the window (only the ear does), head
// cells those within 2 cm inside it to 5 mm beyond it.
std::pair<double, double> StrandsOverEar(const HairModel& m, double side) {
  const Bust& bust = TestBust();
  constexpr double kCell = 0.004, kY0 = 1.64, kY1 = 1.78, kZ0 = -0.09, kZ1 = 0.03;
  const int ny = static_cast<int>((kY1 - kY0) / kCell), nz = static_cast<int>((kZ1 - kZ0) / kCell);
  std::vector<double> outer(ny * nz, -1);
  std::vector<double> reach;
  for (int i = 0; i < ny; ++i) {
    for (int k = 0; k < nz; ++k) {
      const Eigen::Vector3d o(side * 0.3, kY0 + (i + 0.5) * kCell, kZ0 + (k + 0.5) * kCell);
      const std::optional<double> t = bust.RayCast(o, Eigen::Vector3d(-side, 0, 0), 0.3);
      if (t) outer[i * nz + k] = 0.3 - *t, reach.push_back(0.3 - *t);
    }
  }
  std::nth_element(reach.begin(), reach.begin() + reach.size() / 2, reach.end());
  const double median = reach[reach.size() / 2];
  std::vector<int> count(ny * nz, 0);
  for (const Strand& s : m.strands) {
    std::vector<char> seen(ny * nz, 0);
    for (const Eigen::Vector3f& q : s) {
      const int i = static_cast<int>(std::floor((q.y() - kY0) / kCell));
      const int k = static_cast<int>(std::floor((q.z() - kZ0) / kCell));
      if (i < 0 || i >= ny || k < 0 || k >= nz || outer[i * nz + k] < 0) continue;
      if (side * q.x() > outer[i * nz + k] && !seen[i * nz + k])
        seen[i * nz + k] = 1, ++count[i * nz + k];
    }
  }
  double ear = 0, head = 0;
  int ear_cells = 0, head_cells = 0;
  for (int c = 0; c < ny * nz; ++c) {
    if (outer[c] > median + 0.012)
      ear += count[c], ++ear_cells;
    else if (outer[c] > median - 0.02 && outer[c] < median + 0.005)
      head += count[c], ++head_cells;
  }
  EXPECT_GT(ear_cells, 50);
  EXPECT_GT(head_cells, 50);
  return {ear / std::max(1, ear_cells), head / std::max(1, head_cells)};
}

TEST(GenerateHairstyle, HairLongerThanTheEarsCoversThem) {
  HairstyleParams p = TestParams(4, 3000);  // long straight
  p.tuck = Tuck::kNone;
  const auto [ear, head] = StrandsOverEar(GenerateHairstyle(p, TestBust()), 1);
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
    // (The USC row; for the families USC lacks, the figures of docs/hairgen.md.)
    const StrandStatistics t = FamilyTargetStatistics(static_cast<Family>(f));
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

// Fringes are a minority option: the share of sampled params with a fringe is the configured one
// (over the mix; families that cannot have one are counted too).
TEST(HairstyleParams, FringeFrequencyAsConfigured) {
  for (double fraction : {kDefaultFringeFraction, 0.4}) {
    SampleOptions options;
    options.fringe_fraction = fraction;
    Rng rng(21);
    const int draws = 20000;
    int fringes = 0;
    for (int i = 0; i < draws; ++i) {
      const HairstyleParams p = SampleHairstyleParams(rng, options);
      if (p.front == Front::kFringe) {
        ++fringes;
        EXPECT_TRUE(FamilyAllowsFringe(p.family)) << FamilyName(p.family);
      }
    }
    std::printf("fringe fraction %.3f (configured %.2f)\n", fringes / double(draws), fraction);
    EXPECT_NEAR(fringes / double(draws), fraction, 0.01);
  }
  SampleOptions bad;
  bad.fringe_fraction = 1.5;
  Rng rng(1);
  EXPECT_THROW(SampleHairstyleParams(rng, bad), InvalidArgument);
}

// A visible part: strands rooted on top within 3 cm of the part line, in front of the crown, lean
// away from it: 2 cm along the strand their x has moved away from the part line, on both sides.
TEST(GenerateHairstyle, StrandsLeanAwayFromThePart) {
  for (double offset : {0.0, 0.035, -0.035}) {
    HairstyleParams p = TestParams(3, 3000);  // shoulder length
    p.part = offset == 0 ? Part::kCentre : Part::kSide;
    p.part_offset = offset;
    p.front = Front::kNatural;
    p.sweep = 0;
    const HairModel m = GenerateHairstyle(p, TestBust());
    int away[2] = {0, 0}, total[2] = {0, 0};
    for (const Strand& s : m.strands) {
      const double dx = s[0].x() - offset;
      if (s[0].y() < 1.83 || s[0].z() < -0.03 || s[0].z() > 0.06 || std::abs(dx) > 0.03 ||
          std::abs(dx) < 0.002)
        continue;
      double arc = 0;
      size_t j = 1;
      while (j + 1 < s.size() && arc < 0.02) arc += (s[j] - s[j - 1]).norm(), ++j;
      const int side = dx > 0 ? 1 : 0;
      ++total[side];
      if ((s[j].x() - s[0].x()) * (dx > 0 ? 1 : -1) > 0.002) ++away[side];
    }
    std::printf(
        "part at x = %+.3f: %d/%d strands on the +x side and %d/%d on the -x side lean "
        "away\n",
        offset, away[1], total[1], away[0], total[0]);
    for (int side = 0; side < 2; ++side) {
      ASSERT_GT(total[side], 30) << offset;
      EXPECT_GT(away[side], 0.9 * total[side]) << "part at " << offset << ", side " << side;
    }
  }
}

// Ties gather the hair: a ponytail's tips hang together behind the head near the mid-plane, a
// bun's lie together high on it; loose long hair of the same length does neither.
TEST(GenerateHairstyle, TiesGatherTheHair) {
  auto tips = [](const HairstyleParams& p) {
    std::vector<Eigen::Vector3d> out;
    for (const Strand& s : GenerateHairstyle(p, TestBust()).strands)
      out.push_back(s.back().cast<double>());
    return out;
  };
  // Share of tips behind the head (z < −6 cm) within 5 cm of the mid-plane.
  auto behind = [](const std::vector<Eigen::Vector3d>& points) {
    int n = 0;
    for (const Eigen::Vector3d& q : points) n += (std::abs(q.x()) < 0.05 && q.z() < -0.06) ? 1 : 0;
    return n / double(points.size());
  };
  // Share of tips within 6 cm of their median point, and that median.
  auto together = [](const std::vector<Eigen::Vector3d>& points) {
    Eigen::Vector3d median;
    for (int k = 0; k < 3; ++k) {
      std::vector<double> c;
      for (const Eigen::Vector3d& q : points) c.push_back(q[k]);
      std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
      median[k] = c[c.size() / 2];
    }
    int near = 0;
    for (const Eigen::Vector3d& q : points) near += (q - median).norm() < 0.06 ? 1 : 0;
    return std::make_pair(near / double(points.size()), median);
  };
  Rng rng(31);
  HairstyleParams pony = RandomHairstyleParams(Family::kPonytail, rng);
  pony.strand_count = 1500;
  pony.tendrils = 0;
  pony.front = Front::kNatural;
  pony.tie_elevation = 0.3;
  HairstyleParams loose = pony;
  loose.tie = Tie::kNone;
  HairstyleParams bun = RandomHairstyleParams(Family::kBun, rng);
  bun.strand_count = 1500;
  bun.tendrils = 0;
  bun.front = Front::kNatural;
  const double pony_share = behind(tips(pony)), loose_share = behind(tips(loose));
  const auto [bun_share, bun_median] = together(tips(bun));
  std::printf(
      "tips behind the head within 5 cm of the mid-plane: ponytail %.2f, loose %.2f; bun "
      "tips within 6 cm of their median %.2f (median y %.3f)\n",
      pony_share, loose_share, bun_share, bun_median.y());
  EXPECT_GT(pony_share, 0.9);
  EXPECT_LT(loose_share, 0.5);
  EXPECT_GT(bun_share, 0.9);
  EXPECT_GT(bun_median.y(), 1.80);  // up on the head
}

// Hair tucked behind one ear leaves that ear bare and covers the other.
TEST(GenerateHairstyle, TuckedHairLeavesTheEarBare) {
  HairstyleParams p = TestParams(4, 3000);  // long straight
  p.front = Front::kNatural;
  p.tuck = Tuck::kPlusX;
  const HairModel m = GenerateHairstyle(p, TestBust());
  const double tucked = StrandsOverEar(m, 1).first, loose = StrandsOverEar(m, -1).first;
  std::printf("strands per 4 mm cell over the tucked ear %.2f, over the other %.2f\n", tucked,
              loose);
  EXPECT_LT(tucked, 0.4 * loose);
  EXPECT_GT(loose, 1.0);
}

// No wings on short cuts: below the top of the ears, hair of the short families stays close to the
// head (short stiff strands left free there stood out sideways and behind the nape).
TEST(GenerateHairstyle, ShortCutsHaveNoWings) {
  const std::vector<Eigen::Vector3d> marks = TestBust().Landmarks();
  const double ear_top = std::max(marks[0].y(), marks[16].y()) + 0.02;
  for (Family family :
       {Family::kVeryShortCrop, Family::kShortLayered, Family::kBuzzCut, Family::kSlickedBack}) {
    int far = 0, low = 0;
    for (int k = 0; k < 3; ++k) {
      Rng rng = Rng::ForTask(55, static_cast<int>(family) * 10 + k);
      HairstyleParams p = RandomHairstyleParams(family, rng);
      p.strand_count = 800;
      p.points_per_strand = 40;
      for (const Strand& s : GenerateHairstyle(p, TestBust()).strands)
        for (const Eigen::Vector3f& q : s) {
          if (q.y() > ear_top) continue;
          ++low;
          far += TestBust().SignedDistance(q.cast<double>()) > 0.025 ? 1 : 0;
        }
    }
    std::printf("%-16s points below the ear tops more than 2.5 cm off the head: %.2f %%\n",
                FamilyName(family).c_str(), 100.0 * far / std::max(1, low));
    EXPECT_LT(far, 0.03 * low) << FamilyName(family);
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
