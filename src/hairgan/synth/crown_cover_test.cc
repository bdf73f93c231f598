#include "hairgan/synth/crown_cover.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "hairgan/core/errors.h"
#include "hairgan/dataset/voxelize.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/synth/synth_test_util.h"
#include "hairgan/synth/synthesize.h"

namespace hairgan {
namespace {

// Roots within `radius` of the head top (the highest scalp point of the procedural bust).
int RootsNearTop(const HairModel& hair, const Eigen::Vector3d& top, double radius) {
  int n = 0;
  for (const Strand& s : hair.strands)
    n += s.size() >= 2 && (s.front().cast<double>() - top).norm() < radius;
  return n;
}

// A bob voxelised at the cpu preset, with the vectors over the crown weakened to 0.3 (unoccupied),
// as the network predicts them at a parting: every voxel within 5 cm of the head top.
struct WeakCrown {
  Bust bust = Bust::Procedural();
  Eigen::Vector3d top;
  Volume full, weak;
  WeakCrown() {
    Rng rng(11);
    HairstyleParams params = RandomHairstyleParams(Family::kBob, rng);
    params.strand_count = 3000;
    params.points_per_strand = 60;
    const HairModel hair = GenerateHairstyle(params, bust);
    const VoxelGrid grid(GetPreset("cpu"));
    full = VoxelizeStrands({}, hair, grid, &bust);
    top = Eigen::Vector3d(0, BustOptions{}.head_top_y, -0.01);
    weak = full;
    for (int d = 0; d < grid.depth(); ++d)
      for (int h = 0; h < grid.height(); ++h)
        for (int w = 0; w < grid.width(); ++w)
          if ((grid.VoxelCenter(d, h, w) - top).norm() < 0.05)
            for (int c = 0; c < 3; ++c) weak.at(c, d, h, w) *= 0.3f;
  }
};

TEST(CrownCover, WeakCrownGetsItsRootsBack) {
  const WeakCrown x;
  SynthesisOptions options;
  options.growth.strand_count = 3000;
  options.growth.points_per_strand = 30;
  const SynthesisResult reference = SynthesizeHair(options, x.full, x.bust);
  const SynthesisResult covered = SynthesizeHair(options, x.weak, x.bust);
  options.crown.enabled = false;
  const SynthesisResult bare = SynthesizeHair(options, x.weak, x.bust);
  const int n_reference = RootsNearTop(reference.hair, x.top, 0.03);
  const int n_bare = RootsNearTop(bare.hair, x.top, 0.03);
  const int n_covered = RootsNearTop(covered.hair, x.top, 0.03);
  std::printf(
      "roots within 3 cm of the head top: full volume %d, weak crown %d, covered %d "
      "(%lld probes enclosed, %lld voxels added)\n",
      n_reference, n_bare, n_covered, (long long)covered.crown_stats.enclosed,
      (long long)covered.crown_stats.voxels_added);
  EXPECT_GT(n_reference, 50);
  EXPECT_LT(n_bare, n_reference / 10);    // the bald patch a weak crown leaves
  EXPECT_GT(n_covered, n_reference / 2);  // covered again
  EXPECT_GT(covered.crown_stats.voxels_added, 0);
  for (const Strand& s : covered.hair.strands) {
    ASSERT_TRUE(x.bust.OnScalp(s.front().cast<double>(), 1e-3));
    for (const auto& p : s) ASSERT_GT(x.bust.SignedDistance(p.cast<double>()), -1e-4);
  }
}

// Roots on the back of the head (behind the ears' plane, z < -0.03 m, below the top).
int RootsAtTheBack(const HairModel& hair) {
  int n = 0;
  for (const Strand& s : hair.strands) n += s.size() >= 2 && s.front().z() < -0.03f;
  return n;
}

TEST(CrownCover, HiddenBackGetsHairWhenTheTopHasIt) {
  // The bob with everything behind z = -0.02 m removed: short hair seen from the front over a
  // bald back, as the network predicts for short cuts. The back, which no photo shows, is covered;
  // the same volume without its top (hair under a cap) keeps its back bare.
  const WeakCrown x;
  const VoxelGrid grid(GetPreset("cpu"));
  Volume front = x.full, sides = x.full;
  for (int d = 0; d < grid.depth(); ++d)
    for (int h = 0; h < grid.height(); ++h)
      for (int w = 0; w < grid.width(); ++w) {
        const Eigen::Vector3d c = grid.VoxelCenter(d, h, w);
        for (int k = 0; k < 3; ++k) {
          if (c.z() < -0.02) front.at(k, d, h, w) = 0;
          if (c.z() < -0.02 || c.y() > x.top.y() - 0.05) sides.at(k, d, h, w) = 0;
        }
      }
  SynthesisOptions options;
  options.growth.strand_count = 3000;
  options.growth.points_per_strand = 30;
  const SynthesisResult covered = SynthesizeHair(options, front, x.bust);
  const CrownCoverStats& st = covered.crown_stats;
  options.crown.cover_back = false;
  const SynthesisResult bare = SynthesizeHair(options, front, x.bust);
  const SynthesisResult full = SynthesizeHair(options, x.full, x.bust);
  std::printf(
      "front-only bob: top %lld probes, %lld covered; %lld hidden probes covered; roots at the "
      "back: full %d, bare %d, covered %d; strands %zu (bare %zu)\n",
      (long long)st.top, (long long)st.top_covered, (long long)st.back, RootsAtTheBack(full.hair),
      RootsAtTheBack(bare.hair), RootsAtTheBack(covered.hair), covered.hair.strands.size(),
      bare.hair.strands.size());
  EXPECT_GT(st.top_covered, st.top / 2);
  EXPECT_GT(st.back, st.probes / 5);
  EXPECT_LT(RootsAtTheBack(bare.hair), RootsAtTheBack(full.hair) / 10);
  EXPECT_GT(RootsAtTheBack(covered.hair), RootsAtTheBack(full.hair) / 3);
  // The back adds roots instead of thinning the front: more strands than without it.
  EXPECT_GT(covered.hair.strands.size(), bare.hair.strands.size() * 5 / 4);
  for (const Strand& s : covered.hair.strands) {
    ASSERT_TRUE(x.bust.OnScalp(s.front().cast<double>(), 1e-3));
    for (const auto& p : s) ASSERT_GT(x.bust.SignedDistance(p.cast<double>()), -1e-4);
  }
  // A bare top (the hair under a cap): the back stays as it is.
  CrownCoverStats cap;
  CoverCrown({}, sides, x.bust, &cap);
  std::printf("no top: %lld of %lld top probes covered, %lld hidden probes covered\n",
              (long long)cap.top_covered, (long long)cap.top, (long long)cap.back);
  EXPECT_LT(cap.top_covered, cap.top * 15 / 100);
  EXPECT_EQ(cap.back, 0);
}

// The volume with the hair on the subject's left (x > 0) removed.
Volume RightHalf(const Volume& full) {
  Volume half = full;
  const VoxelGrid grid(full.depth, full.height, full.width);
  for (int d = 0; d < grid.depth(); ++d)
    for (int h = 0; h < grid.height(); ++h)
      for (int w = 0; w < grid.width(); ++w)
        if (grid.VoxelCenter(d, h, w).x() > 0)
          for (int c = 0; c < 3; ++c) half.at(c, d, h, w) = 0;
  return half;
}

TEST(CrownCover, BareScalpAtAnOpenEdgeIsLeftAlone) {
  // Hair on the subject's right half only (x < 0): the bare left half is bare scalp with hair on
  // one side only, a hairline and not a hole, so it stays bare.
  const WeakCrown x;
  const Volume half = RightHalf(x.full);
  // (The hidden back is a separate rule, HiddenBackGetsHairWhenTheTopHasIt; off here.)
  CrownCoverOptions enclosed_only;
  enclosed_only.cover_back = false;
  CrownCoverStats stats;
  CoverCrown(enclosed_only, half, x.bust, &stats);
  std::printf("half bob: %lld probes, %lld covered, %lld enclosed, %lld voxels added\n",
              (long long)stats.probes, (long long)stats.covered, (long long)stats.enclosed,
              (long long)stats.voxels_added);
  EXPECT_GT(stats.probes - stats.covered, stats.probes / 3);       // half the scalp is bare ...
  EXPECT_LT(stats.enclosed, (stats.probes - stats.covered) / 20);  // ... and not a hole
  // The full bob covers its whole scalp: nothing to do.
  CoverCrown({}, x.full, x.bust, &stats);
  EXPECT_GT(stats.covered, stats.probes * 99 / 100);
  CrownCoverOptions off;
  off.enabled = false;
  EXPECT_EQ(CoverCrown(off, x.weak, x.bust).data, x.weak.data);
  CrownCoverOptions bad;
  bad.max_gap_degrees = 180;
  EXPECT_THROW(CoverCrown(bad, x.weak, x.bust), InvalidArgument);
  bad = {};
  bad.back_min_top_cover = 0;
  EXPECT_THROW(CoverCrown(bad, x.weak, x.bust), InvalidArgument);
}

TEST(CrownCover, ScalpThePhotoShowsUnderHairGetsThePhotosDirection) {
  // Hair on the subject's right half only (x < 0), under a photo whose mask is hair over the whole
  // head, its direction straight down: the bare left half that faces the camera is seen under
  // hair, so it gets the layer, along the photo's direction in the scalp's tangent plane. The
  // same volume under a mask of the right half only, or without maps, keeps its left half bare.
  const WeakCrown x;
  const Volume half = RightHalf(x.full);
  const VoxelGrid grid(GetPreset("cpu"));
  const int s = 256;
  const std::vector<float> depth = BustDepthMap(x.bust, s);
  std::vector<uint8_t> everywhere(static_cast<size_t>(s) * s, 1), right(everywhere.size(), 0);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s / 2; ++u) right[static_cast<size_t>(v) * s + u] = 1;  // x < 0
  const Maps seen_maps = synth_test::MaskMaps(everywhere, depth, s),
             right_maps = synth_test::MaskMaps(right, depth, s);
  CrownCoverOptions options;
  options.cover_back = false;  // a separate rule
  CrownCoverStats stats, right_stats, no_maps;
  const Volume covered = CoverCrown(options, half, x.bust, &stats, &seen_maps);
  CoverCrown(options, half, x.bust, &right_stats, &right_maps);
  CoverCrown(options, half, x.bust, &no_maps);

  // Scalp points of the bare half that face the camera, away from the edge at x = 0.
  int facing = 0, layered = 0;
  double normal_part = 0, down = 0;
  for (const ScalpPoint& p : x.bust.SampleScalp(6000, 5)) {
    if (p.position.x() < 0.02 || p.normal.z() < 0.4) continue;
    ++facing;
    for (double t : {0.5, 1.0, 1.5}) {
      int d, h, w;
      if (!grid.PointToIndex(p.position + t * grid.step() * p.normal, &d, &h, &w) ||
          !covered.Occupied(d, h, w))
        continue;
      const Eigen::Vector3d v = covered.Vector(d, h, w).cast<double>().normalized();
      normal_part += std::abs(v.dot(p.normal));
      down += v.y();
      ++layered;
      break;
    }
  }
  std::printf(
      "half bob under a full mask: %lld probes seen (right-half mask %lld, no maps %lld); %d of %d "
      "facing scalp points layered, mean |v·n| %.3f, mean v.y %.3f\n",
      (long long)stats.seen, (long long)right_stats.seen, (long long)no_maps.seen, layered, facing,
      normal_part / std::max(1, layered), down / std::max(1, layered));
  EXPECT_GT(stats.seen, stats.probes / 20);
  EXPECT_GT(facing, 60);
  EXPECT_GT(layered, facing * 9 / 10);
  EXPECT_LT(normal_part / layered, 0.08);        // in the tangent plane
  EXPECT_LT(down / layered, -0.6);               // the photo's "down", projected onto it
  EXPECT_LT(right_stats.seen, stats.seen / 20);  // the left half is not hair in this photo
  EXPECT_EQ(no_maps.seen, 0);
  options.cover_seen = false;
  CoverCrown(options, half, x.bust, &stats, &seen_maps);
  EXPECT_EQ(stats.seen, 0);
  CrownCoverOptions bad;
  bad.seen_normal_z = 1.5;
  EXPECT_THROW(CoverCrown(bad, x.weak, x.bust), InvalidArgument);
  const Maps three(3, s, s);
  EXPECT_THROW(CoverCrown({}, x.weak, x.bust, nullptr, &three), InvalidArgument);
}

TEST(CrownCover, TheFillStillTracesThePhotoOverTheSeenLayer) {
  // The half bob under a photo whose mask is hair over the top of the head: the seen layer grows
  // strands over the bare half, and the fill (fill_mask.h) still finds that half's mask bare,
  // because only the volume's own strands count as its cover, so the photo's directions are
  // traced there too.
  const WeakCrown x;
  const Volume half = RightHalf(x.full);
  const int s = 128;
  const std::vector<float> depth = BustDepthMap(x.bust, s);
  // The mask: the head above the brows.
  const ImageCamera camera(s);
  std::vector<uint8_t> head(static_cast<size_t>(s) * s, 0);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      const size_t i = static_cast<size_t>(v) * s + u;
      head[i] = depth[i] > 0 && camera.PixelCenter(u, v).y() > 1.79;
    }
  const Maps maps = synth_test::MaskMaps(head, depth, s);
  SynthesisOptions options;
  options.growth.strand_count = 2000;
  options.growth.points_per_strand = 30;
  options.trim.enabled = false;
  options.crown.cover_back = false;
  const SynthesisResult seen = SynthesizeHair(options, half, x.bust, &maps);
  options.crown.cover_seen = false;
  const SynthesisResult unseen = SynthesizeHair(options, half, x.bust, &maps);
  std::printf(
      "half bob, head-top mask: %lld probes seen; fill: %lld bare pixels, %lld strands (without "
      "the seen layer %lld, %lld); strands %zu and %zu\n",
      (long long)seen.crown_stats.seen, (long long)seen.fill_stats.bare_pixels,
      (long long)seen.fill_stats.strands_added, (long long)unseen.fill_stats.bare_pixels,
      (long long)unseen.fill_stats.strands_added, seen.hair.strands.size(),
      unseen.hair.strands.size());
  EXPECT_GT(seen.crown_stats.seen, seen.crown_stats.probes / 20);
  // The seen layer changes the field, and with it the volume's own strands, so the bare mask is
  // not quite the same; counting the layer's strands as cover left 98 of 279 bare pixels.
  EXPECT_GT(unseen.fill_stats.bare_pixels, 150);
  EXPECT_GT(seen.fill_stats.bare_pixels, unseen.fill_stats.bare_pixels / 2);
  EXPECT_GT(seen.hair.strands.size(), unseen.hair.strands.size());  // the layer's own strands
}

}  // namespace
}  // namespace hairgan
