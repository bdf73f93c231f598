// Round trip on the procedural hairstyles of every family: GenerateHairstyle → VoxelizeStrands
// (cpu preset) → SynthesizeHair → compared with the original strands.
#include <gtest/gtest.h>

#include <cstdio>

#include "hairgan/dataset/voxelize.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/synth/synth_test_util.h"
#include "hairgan/synth/synthesize.h"

namespace hairgan {
namespace {

struct FamilyBound {
  Family family;
  double max_mean_distance;  // m, both ways
  double min_iou = 0.9;      // front silhouette IoU
};

// Bounds measured on this test (seed 11, 1500 strands, cpu preset: 11.3 mm voxels) with a margin
// of about 30 %: a volume cannot tell where inside a voxel a strand ran, so straight families stay
// within about half a voxel; curls below the voxel size are lost (the synthesised strands follow
// the curl's axis), which adds about the curl radius.
// Measured IoU per family: 0.915 very short crop, 0.936 short layered, 0.948 bob, 0.948 shoulder
// length, 0.915 long straight, 0.917 long wavy, 0.948 loose curls, 0.938 tight curls.
class RoundTrip : public ::testing::TestWithParam<FamilyBound> {};

TEST_P(RoundTrip, ProceduralHairstyle) {
  const Bust bust = Bust::Procedural();
  const Preset& preset = GetPreset("cpu");
  Rng rng(11);
  HairstyleParams params = RandomHairstyleParams(GetParam().family, rng);
  params.strand_count = 1500;
  params.points_per_strand = 60;
  const HairModel original = GenerateHairstyle(params, bust);
  const Volume volume = VoxelizeStrands({}, original, VoxelGrid(preset), &bust);
  SynthesisOptions options;
  options.growth.strand_count = 1500;
  options.growth.points_per_strand = 60;
  const SynthesisResult result = SynthesizeHair(options, volume, bust);
  const HairModel& hair = result.hair;
  ASSERT_GT(hair.strands.size(), 500u);
  int off_scalp = 0, inside = 0;
  for (const auto& s : hair.strands) {
    off_scalp += !bust.OnScalp(s.front().cast<double>(), 1e-3);
    for (const auto& p : s) inside += bust.SignedDistance(p.cast<double>()) < -1e-4;
  }
  EXPECT_EQ(off_scalp, 0);
  EXPECT_EQ(inside, 0);
  const double iou = synth_test::SilhouetteIoU(original, hair, 128);
  const double d_result = synth_test::MeanDistance(hair, original);
  const double d_original = synth_test::MeanDistance(original, hair);
  std::printf(
      "round trip %-16s strands %5zu  IoU %.3f  result→original %5.2f mm  original→result "
      "%5.2f mm  uncovered %lld/%lld\n",
      FamilyName(GetParam().family).c_str(), hair.strands.size(), iou, d_result * 1e3,
      d_original * 1e3, (long long)result.stats.uncovered_after_fill,
      (long long)result.stats.occupied_voxels);
  EXPECT_GE(iou, GetParam().min_iou);
  EXPECT_LT(d_result, GetParam().max_mean_distance);
  EXPECT_LT(d_original, GetParam().max_mean_distance);
}

INSTANTIATE_TEST_SUITE_P(Families, RoundTrip,
                         ::testing::Values(FamilyBound{Family::kVeryShortCrop, 0.008},
                                           FamilyBound{Family::kShortLayered, 0.008},
                                           FamilyBound{Family::kBob, 0.008},
                                           FamilyBound{Family::kShoulderLength, 0.008},
                                           FamilyBound{Family::kLongStraight, 0.008},
                                           FamilyBound{Family::kLongWavy, 0.008},
                                           FamilyBound{Family::kLooseCurls, 0.010},
                                           FamilyBound{Family::kTightCurls, 0.010}),
                         [](const ::testing::TestParamInfo<FamilyBound>& info) {
                           return FamilyName(info.param.family);
                         });

}  // namespace
}  // namespace hairgan
