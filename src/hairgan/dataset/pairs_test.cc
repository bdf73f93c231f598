#include "hairgan/dataset/pairs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/random.h"
#include "hairgan/dataset/dataset_builder.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/orient/orientation.h"
#include "hairgan/render/render.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

HairModel TestHairstyle(Family family, int strands, uint64_t seed) {
  Rng rng(seed);
  HairstyleParams p = RandomHairstyleParams(family, rng);
  p.strand_count = strands;
  p.points_per_strand = 40;
  return GenerateHairstyle(p, Bust::Procedural());
}

TEST(Pairs, TinyPairShapesRangesAndDeterminism) {
  const HairModel hair = TestHairstyle(Family::kShoulderLength, 800, 3);
  PairOptions o;
  o.preset = "tiny";
  Pose pose;
  pose.angle_y_deg = 20;
  const TrainingPair a = MakeTrainingPair(o, hair, Bust::Procedural(), pose, 77);
  ASSERT_EQ(a.x.channels, 4);
  ASSERT_EQ(a.x.width, 128);
  ASSERT_EQ(a.y.depth, 12);
  ASSERT_EQ(a.y.height, 16);
  EXPECT_GE(a.orient_iterations, 3);
  EXPECT_LE(a.orient_iterations, 5);
  int hair_pixels = 0, bust_pixels = 0;
  for (int v = 0; v < 128; ++v)
    for (int u = 0; u < 128; ++u) {
      for (int c = 0; c < 4; ++c) {
        ASSERT_GE(a.x.at(c, v, u), 0.0f);
        ASSERT_LE(a.x.at(c, v, u), 1.0f);
      }
      const bool in_mask = a.mask[v * 128 + u] != 0;
      hair_pixels += in_mask;
      bust_pixels += a.x.at(3, v, u) > 0;
      if (!in_mask) {
        EXPECT_EQ(a.x.at(2, v, u), 0.0f);
      }
      if (in_mask) {  // the direction channels hold a unit vector
        const double dx = 2 * a.x.at(0, v, u) - 1, dy = 2 * a.x.at(1, v, u) - 1;
        EXPECT_NEAR(std::hypot(dx, dy), 1.0, 0.02);
      }
    }
  EXPECT_GT(hair_pixels, 128 * 128 / 20);
  EXPECT_GT(bust_pixels, 128 * 128 / 10);
  int occupied = 0;
  for (int d = 0; d < 12; ++d)
    for (int h = 0; h < 16; ++h)
      for (int w = 0; w < 16; ++w) occupied += a.y.Occupied(d, h, w);
  EXPECT_GT(occupied, 20);
  const TrainingPair b = MakeTrainingPair(o, hair, Bust::Procedural(), pose, 77);
  EXPECT_EQ(a.x.data, b.x.data);
  EXPECT_EQ(a.y.data, b.y.data);
}

// The same Gabor code that runs on photos, on a rendered procedural hairstyle, against the
// projected direction of the front-most strand. The goal is ≥ 90 % of confident pixels within 5°,
// which the swirl test below checks; on a hairstyle it is not reached. Measured (S = 512, 3k
// strands), share of the mask with C ≥ 0.5 and within 5° / 10° of those:
//   q = 1 (V normalised by its maximum, the authors' choice), 3 iterations: 5.3 %, 52.1 % / 74.2 %;
//   q = 0.9 (the default), 3 iterations: 43.9 %, 38.5 % / 55.1 %;
//   quadrature energy, 1 iteration: 67.2 %, 50.0 % / 68.7 %;
//   quadrature + fill outside the mask (4 px): 78.1 %, 52.1 % / 70.9 %.
// Against the orientation of all the hair seen at the pixel it is 2–5 points higher. The strands'
// own frizz is a large part of the rest: the same hairstyle without frizz gives 60.2 % within 5°
// (quadrature), with half its frizz 56.1 %. Frizz made of point-to-point noise (independent per
// point), which averaged out under the Gabor window (and looked woolly), gave 56.4 %. Other Gabor
// scales, more orientations and a smoothed reference do not reach the goal either (docs/orient.md).
// The bounds below are floors at the measured levels (guards against getting worse, not the goal).
// Where the errors lie (error map of the quadrature run without frizz): the crown and parting,
// where strands from different roots cross and are foreshortened; the fringe; the cut ends over the
// shoulders; the outline. The hanging sheets are mostly within 5°.
struct AccuracyAtConfidence {
  int in_mask = 0;  // mask pixels with a strand direction (the reference)
  double coverage = 0, within5 = 0, within10 = 0;  // share of those with C ≥ 0.5; accuracy there
  double seen_within5 = 0;  // within 5° of the render's seen orientation (all the hair seen)
};

// Orients the render's colour image inside its hair mask (mask > 0.5) and compares with the
// render's front-most strand direction; prints the numbers after `what`.
AccuracyAtConfidence MeasureRenderedAccuracy(const std::string& what, const RenderResult& r,
                                             const OrientOptions& oo) {
  std::vector<uint8_t> mask(r.mask.pixels.size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = r.mask.pixels[i] > 0.5f;
  const OrientationField f = EstimateOrientation(oo, r.color, mask);
  int in_mask = 0, confident = 0, good = 0, good10 = 0, good_seen = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    const double dx = r.direction.pixels[2 * i], dy = r.direction.pixels[2 * i + 1];
    if (!mask[i] || (dx == 0 && dy == 0)) continue;
    ++in_mask;
    if (f.confidence[i] < 0.5f) continue;
    ++confident;
    const double error = UndirectedAngleDifference(f.angle[i], std::atan2(dy, dx));
    good += error < 5.0 * M_PI / 180;
    good10 += error < 10.0 * M_PI / 180;
    const double seen =
        0.5 * std::atan2(r.seen_orientation.pixels[2 * i + 1], r.seen_orientation.pixels[2 * i]);
    good_seen +=
        UndirectedAngleDifference(f.angle[i], seen < 0 ? seen + M_PI : seen) < 5.0 * M_PI / 180;
  }
  EXPECT_GT(confident, 500);
  AccuracyAtConfidence a;
  a.in_mask = in_mask;
  a.coverage = double(confident) / std::max(1, in_mask);
  a.within5 = double(good) / std::max(1, confident);
  a.within10 = double(good10) / std::max(1, confident);
  a.seen_within5 = double(good_seen) / std::max(1, confident);
  std::printf(
      "%s, q = %.2f, %d iterations%s, mask fill %.0f px: %d of %d mask pixels confident (%.3f), "
      "within 5° %.3f (of the seen orientation %.3f), within 10° %.3f\n",
      what.c_str(), oo.normalize_quantile, oo.iterations, oo.quadrature ? ", quadrature" : "",
      oo.mask_fill_sigma, confident, in_mask, a.coverage, a.within5, a.seen_within5, a.within10);
  return a;
}

TEST(Pairs, RenderedHairstyleOrientationKeepsItsMeasuredAccuracy) {
  const HairModel hair = TestHairstyle(Family::kLongStraight, 3000, 5);
  RenderOptions ro;
  ro.size = 512;
  const Bust bust = Bust::Procedural();
  const RenderResult r = RenderStrands(ro, hair, &bust);
  const std::string what = "rendered long straight";
  OrientOptions defaults;
  defaults.iterations = 3;
  OrientOptions by_max_options = defaults;
  by_max_options.normalize_quantile = 1.0;
  OrientOptions quadrature_options;
  quadrature_options.iterations = 1;
  quadrature_options.quadrature = true;
  const AccuracyAtConfidence by_max = MeasureRenderedAccuracy(what, r, by_max_options);
  const AccuracyAtConfidence by_default = MeasureRenderedAccuracy(what, r, defaults);
  OrientOptions filled_options = quadrature_options;
  filled_options.mask_fill_sigma = 4.0;
  const AccuracyAtConfidence quadrature = MeasureRenderedAccuracy(what, r, quadrature_options);
  const AccuracyAtConfidence filled = MeasureRenderedAccuracy(what, r, filled_options);
  EXPECT_GE(by_max.within5, 0.50);
  EXPECT_GE(by_max.within10, 0.72);
  EXPECT_LT(by_max.coverage, 0.12);      // the sparse confidence that q < 1 fixes
  EXPECT_GE(by_default.coverage, 0.35);  // 0.367 on the bust with human proportions
  EXPECT_GE(by_default.within5, 0.37);
  EXPECT_GE(by_default.within10, 0.53);
  // The phase-invariant energy: no stripes of low confidence between strands.
  EXPECT_GE(quadrature.coverage, 0.62);
  EXPECT_GE(quadrature.within5, 0.48);
  EXPECT_GE(quadrature.within10, 0.66);
  // Filling outside the mask: the outline against the face and shoulders no longer responds.
  // The pixels it adds along the outline are about as accurate as the rest: within a point.
  EXPECT_GE(filled.coverage, quadrature.coverage + 0.05);
  EXPECT_GE(filled.within5, quadrature.within5 - 0.01);
  EXPECT_GE(filled.seen_within5, filled.within5);
}

// A rendered picture of strands that follow one smooth flow: 3,000 concentric arcs (radii 4–20
// cm around the head centre, 25 cm long, at depths 0–5 cm, so they overlap and cross each other's
// ends), drawn by the renderer with random training appearances (colour, light, highlights,
// jitter). Every strand at a pixel runs the same way, so the projected strand direction there is
// well defined, and this is the check of the goal: ≥ 90 % of the confident mask pixels (C ≥ 0.5)
// within 5° of it. Measured (S = 512, appearances of Rng seeds 1–4):
//   quadrature, 1 iteration: 72 / 56 / 83 / 69 % of the mask confident, within 5°: 92.5 / 93.2 /
//   92.1 / 92.8 %;
//   the authors' even filter, 3 iterations: 36 / 34 / 38 / 35 %, 83.9 / 79.0 / 85.8 / 82.7 %.
// The same estimator on a procedural hairstyle scores 50–60 % (the test above): there neighbouring
// strands do not run the same way (frizz, crossing layers at the crown and fringe, cut ends), and
// the reference is one strand. Parallel straight strands whose angles scatter by σ = 0° / 2° / 5°
// give 99.0 / 91.8 / 61.0 % (quadrature, 8 px inside the outline), which is that effect alone
// (docs/orient.md).
TEST(Pairs, RenderedSwirlOfStrandsIsFollowedWithinFiveDegrees) {
  Rng rng(7);
  HairModel hair;
  for (int s = 0; s < 3000; ++s) {
    const double radius = rng.Uniform(0.04, 0.20), start = rng.Uniform(0.0, 2 * M_PI);
    const double z = rng.Uniform(0.0, 0.05);
    Strand strand;
    for (int i = 0; i < 100; ++i) {
      const double a = start + (i / 99.0) * 0.25 / radius;
      strand.emplace_back(radius * std::cos(a), 1.72 + radius * std::sin(a), z);
    }
    hair.strands.push_back(std::move(strand));
  }
  OrientOptions quadrature;
  quadrature.quadrature = true;
  quadrature.iterations = 1;
  OrientOptions authors;
  authors.iterations = 3;
  for (uint64_t look = 1; look <= 4; ++look) {
    Rng look_rng(look);
    RenderOptions ro = RandomRenderOptions(look_rng);
    ro.size = 512;
    const RenderResult r = RenderStrands(ro, hair);
    const std::string what = "swirl, look " + std::to_string(look);
    const AccuracyAtConfidence q = MeasureRenderedAccuracy(what, r, quadrature);
    const AccuracyAtConfidence a = MeasureRenderedAccuracy(what, r, authors);
    EXPECT_GT(q.in_mask, 512 * 512 / 10);
    EXPECT_GT(q.coverage, 0.5) << what;
    EXPECT_GE(q.within5, 0.90) << what;
    EXPECT_GT(a.coverage, 0.25) << what;
    EXPECT_GE(a.within5, 0.76) << what;
  }
}

std::vector<uint8_t> Bytes(const fs::path& p) { return ReadFileBytes(p.string()); }

TEST(DatasetBuilder, ShardsAndResumeGiveTheSamplesOfOneRun) {
  const fs::path root = fs::temp_directory_path() / "hairgan_dataset_builder_test";
  fs::remove_all(root);
  fs::create_directories(root / "hair");
  WriteHairModel((root / "hair" / "h000.data").string(), TestHairstyle(Family::kBob, 400, 1));
  WriteHairModel((root / "hair" / "h001.data").string(),
                 TestHairstyle(Family::kVeryShortCrop, 400, 2));
  DatasetOptions o;
  o.hairstyles_dir = (root / "hair").string();
  o.poses = 2;
  o.pair.preset = "tiny";
  o.quiet = true;
  o.output_dir = (root / "one").string();
  const DatasetSummary whole = BuildDataset(o);
  EXPECT_EQ(whole.samples, 8);  // 2 hairstyles × 2 mirrors × 2 poses
  // The manifest records how the orientation maps were made (the authors' recipe here).
  EXPECT_TRUE(ReadManifest(o.output_dir).orient == OrientRecipe());
  EXPECT_EQ(whole.written, 8);
  EXPECT_GT(whole.bytes, 8 * (4 * 128 * 128 + 3 * 12 * 16 * 16));
  o.output_dir = (root / "sharded").string();
  o.shard_count = 3;
  for (int i = 0; i < 2; ++i) {
    o.shard_index = i;
    BuildDataset(o);
  }
  // Two of three shards: refused, unless a partial dataset is asked for (samples k % 3 ≠ 2).
  EXPECT_THROW(MergeShardManifests((root / "sharded").string()), InvalidArgument);
  const DatasetManifest part = MergeShardManifests((root / "sharded").string(), true);
  ASSERT_EQ(part.samples.size(), 6u);
  EXPECT_EQ(ReadManifest((root / "sharded").string()).samples.size(), 6u);
  o.shard_index = 2;
  BuildDataset(o);
  const DatasetManifest merged = MergeShardManifests((root / "sharded").string());
  const DatasetManifest one = ReadManifest((root / "one").string());
  ASSERT_EQ(merged.samples.size(), 8u);
  for (const SampleRecord& r : one.samples) {
    EXPECT_EQ(Bytes(root / "one" / r.x_path), Bytes(root / "sharded" / r.x_path)) << r.id;
    EXPECT_EQ(Bytes(root / "one" / r.y_path), Bytes(root / "sharded" / r.y_path)) << r.id;
  }
  // Both hairstyles' samples share their hairstyle's split; mirror images are marked.
  for (const SampleRecord& r : one.samples) {
    EXPECT_EQ(r.split, one.samples[r.hairstyle == "h000" ? 0 : 4].split);
    EXPECT_EQ(r.mirror, r.id.find("_m1_") != std::string::npos);
  }
  // Resume: one sample removed, the rerun makes only that one, with the same bytes.
  const SampleRecord& victim = one.samples[5];
  const std::vector<uint8_t> before = Bytes(root / "one" / victim.x_path);
  fs::remove(root / "one" / victim.x_path);
  o.output_dir = (root / "one").string();
  o.shard_index = 0;
  o.shard_count = 1;
  const DatasetSummary resumed = BuildDataset(o);
  EXPECT_EQ(resumed.written, 1);
  EXPECT_EQ(resumed.skipped, 7);
  EXPECT_EQ(Bytes(root / "one" / victim.x_path), before);
  fs::remove_all(root);
}

}  // namespace
}  // namespace hairgan
