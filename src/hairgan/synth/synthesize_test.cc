#include "hairgan/synth/synthesize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"
#include "hairgan/synth/synth_test_util.h"

namespace hairgan {
namespace {

using synth_test::MeanDistance;
using synth_test::SilhouetteIoU;
using synth_test::SyntheticHairstyle;
using synth_test::VoxelizeForTest;

TEST(Synthesize, BadVolumesGiveErrorsNamingTheFile) {
  const Bust bust = Bust::Procedural();
  const Preset& tiny = GetPreset("tiny");
  auto message = [&](const Volume& v) {
    try {
      SynthesizeHair({}, v, bust, nullptr, "vol.npy");
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Volume empty(3, tiny.depth, tiny.height, tiny.width);
  EXPECT_NE(message(empty).find("vol.npy: the volume has no occupied voxel"), std::string::npos)
      << message(empty);
  Volume wrong(3, 10, 16, 16);
  EXPECT_NE(message(wrong).find("vol.npy: volume shape [3, 10, 16, 16]"), std::string::npos)
      << message(wrong);
  Volume channels(4, tiny.depth, tiny.height, tiny.width);
  EXPECT_NE(message(channels).find("vol.npy: an orientation volume must have shape [3, D, H, W]"),
            std::string::npos);
  Volume nan(3, tiny.depth, tiny.height, tiny.width);
  nan.at(1, 3, 4, 5) = 1;
  nan.at(2, 1, 1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(message(nan).find("vol.npy: non-finite value"), std::string::npos) << message(nan);
}

// Round trip on a synthetic hairstyle of draping curves: voxelise at the cpu preset, synthesise,
// compare with the original strands.
TEST(Synthesize, RoundTripOnASyntheticHairstyle) {
  const Bust bust = Bust::Procedural();
  const Preset& preset = GetPreset("cpu");
  const HairModel original = SyntheticHairstyle(bust, 3000, 0.12, 0.25, 0.008, 7);
  const Volume volume = VoxelizeForTest(original, preset);
  SynthesisOptions options;
  options.growth.strand_count = 3000;
  options.growth.points_per_strand = 40;
  const SynthesisResult result = SynthesizeHair(options, volume, bust);
  const HairModel& hair = result.hair;
  ASSERT_GT(hair.strands.size(), 2000u);
  for (const auto& s : hair.strands) {
    ASSERT_EQ(s.size(), 40u);
    EXPECT_TRUE(bust.OnScalp(s.front().cast<double>(), 1e-3)) << "root off the scalp";
    for (const auto& p : s)
      ASSERT_GT(bust.SignedDistance(p.cast<double>()), -1e-4) << "point inside the bust";
  }
  const double iou = SilhouetteIoU(original, hair, 128);
  const double to_original = MeanDistance(hair, original), to_result = MeanDistance(original, hair);
  std::printf(
      "synthetic round trip (cpu preset, voxel %.1f mm): strands %zu, IoU %.3f, mean distance "
      "result→original %.2f mm, original→result %.2f mm, uncovered %lld → %lld of %lld voxels\n",
      preset.voxel_size * 1e3, hair.strands.size(), iou, to_original * 1e3, to_result * 1e3,
      (long long)result.stats.uncovered_before_fill, (long long)result.stats.uncovered_after_fill,
      (long long)result.stats.occupied_voxels);
  EXPECT_GE(iou, 0.9);
  // Both ways within one voxel of the grid (11.3 mm): the volume cannot say where inside a voxel
  // a strand ran.
  EXPECT_LT(to_original, preset.voxel_size);
  EXPECT_LT(to_result, preset.voxel_size);
}

TEST(Synthesize, SameStrandsAtAnyThreadCount) {
  const Bust bust = Bust::Procedural();
  const Volume volume =
      VoxelizeForTest(SyntheticHairstyle(bust, 800, 0.1, 0.2, 0.008, 5), GetPreset("cpu"));
  SynthesisOptions options;
  options.growth.strand_count = 800;
  const int threads = ThreadCount();
  SetThreadCount(1);
  const HairModel one = SynthesizeHair(options, volume, bust).hair;
  SetThreadCount(3);
  const HairModel three = SynthesizeHair(options, volume, bust).hair;
  SetThreadCount(threads);
  ASSERT_EQ(one.strands.size(), three.strands.size());
  for (size_t i = 0; i < one.strands.size(); ++i) ASSERT_EQ(one.strands[i], three.strands[i]) << i;
  options.growth.seed = 2;
  EXPECT_NE(SynthesizeHair(options, volume, bust).hair.strands[0], one.strands[0]);
}

}  // namespace
}  // namespace hairgan
