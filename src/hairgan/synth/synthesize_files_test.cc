#include "hairgan/synth/synthesize_files.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/core/scratch_folder.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/io/volume_npy.h"
#include "hairgan/synth/synth_test_util.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

// A draping synthetic hairstyle voxelised at the tiny preset, written as volume.npy.
std::string WriteTinyVolume(const testing::ScratchFolder& dir, const Bust& bust) {
  const HairModel hair = synth_test::SyntheticHairstyle(bust, 800, 0.12, 0.25, 0.008, 3);
  const std::string path = dir / "volume.npy";
  WriteVolumeNpy(path, synth_test::VoxelizeForTest(hair, GetPreset("tiny")), /*int8=*/true);
  return path;
}

TEST(SynthesizeFiles, WritesTheStrandFilesRoughShapeAndPreviews) {
  const testing::ScratchFolder dir("synth_files");
  const Bust bust = Bust::Procedural();
  const std::string volume = WriteTinyVolume(dir, bust);
  SynthesisFilesOptions options;
  options.synthesis.growth.strand_count = 400;
  options.synthesis.growth.points_per_strand = 12;
  options.strand_formats = {".data", ".ply"};
  options.rough_shape = true;
  options.preview_size = 32;
  Progress progress("test", 4, /*quiet=*/true);
  const SynthesisResult r = SynthesizeFiles(options, volume, "", bust, dir / "out", &progress);
  EXPECT_EQ(progress.done(), 4);
  ASSERT_GT(r.hair.strands.size(), 200u);
  const HairModel back = ReadHairModel(dir / "out/hair.data");
  ASSERT_EQ(back.strands.size(), r.hair.strands.size());
  EXPECT_EQ(back.strands[7], r.hair.strands[7]);
  EXPECT_TRUE(fs::exists(dir / "out/hair.ply"));
  EXPECT_FALSE(fs::exists(dir / "out/hair.hair"));
  EXPECT_GT(fs::file_size(dir / "out/rough_shape.obj"), 1000u);
  for (const char* name : {"front", "side", "back"}) {
    const Image preview = ReadPng(dir / (std::string("out/preview_") + name + ".png"));
    EXPECT_EQ(preview.width, 32) << name;
  }

  // With orientation maps (the warp and the deformation run) and without the extras.
  Image ori(128, 128, 3, 0.5f), conf(128, 128, 1, 0.0f);  // no confident direction anywhere
  fs::create_directories(dir / "maps");
  WritePng(dir / "maps/Ori.png", ori);
  WritePng(dir / "maps/Conf.png", conf);
  options.rough_shape = false;
  options.preview_size = 0;
  const SynthesisResult m = SynthesizeFiles(options, volume, dir / "maps", bust, dir / "with_maps");
  EXPECT_EQ(m.hair.strands.size(), r.hair.strands.size());  // the maps move points, not roots
  EXPECT_FALSE(fs::exists(dir / "with_maps/rough_shape.obj"));
  EXPECT_FALSE(fs::exists(dir / "with_maps/preview_front.png"));
}

TEST(SynthesizeFiles, ErrorsNameTheFileOrTheOption) {
  const testing::ScratchFolder dir("synth_files");
  const Bust bust = Bust::Procedural();
  const std::string volume = WriteTinyVolume(dir, bust);
  SynthesisFilesOptions options;
  options.strand_formats = {".xyz"};
  EXPECT_THROW(SynthesizeFiles(options, volume, "", bust, dir / "a"), InvalidArgument);
  options = {};
  options.preview_size = -1;
  EXPECT_THROW(SynthesizeFiles(options, volume, "", bust, dir / "a"), InvalidArgument);
  options = {};
  EXPECT_THROW(SynthesizeFiles(options, dir / "none.npy", "", bust, dir / "a"), IoError);
  EXPECT_THROW(SynthesizeFiles(options, volume, dir / "no_maps", bust, dir / "a"), InvalidArgument);
  const Preset& tiny = GetPreset("tiny");
  WriteVolumeNpy(dir / "empty.npy", Volume(3, tiny.depth, tiny.height, tiny.width));
  try {
    SynthesizeFiles(options, dir / "empty.npy", "", bust, dir / "a");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("empty.npy"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "a"));  // nothing written before the inputs were read
}

}  // namespace
}  // namespace hairgan
