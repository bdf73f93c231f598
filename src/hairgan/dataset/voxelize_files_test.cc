#include "hairgan/dataset/voxelize_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/npy.h"
#include "hairgan/dataset/test_hair.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/io/volume_npy.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

TEST(VoxelizeFile, WritesTheVolumeAndItsPreviews) {
  const fs::path dir =
      fs::temp_directory_path() / ("hairgan_voxelize_files_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const HairModel hair = testing::ShellHairstyle({0, 1.62, 0}, 0.10, 0.14, 1.5, 500, 40, 2);
  const std::string strands = (dir / "hair.data").string();
  WriteHairModel(strands, hair);
  VoxelizeFilesOptions o;
  o.preset = "tiny";
  o.npy = (dir / "y.npy").string();
  o.int8 = true;
  o.preview = (dir / "slice").string();
#if HAIRGAN_HAS_VDB
  o.vdb = (dir / "y.vdb").string();
#endif
  const VoxelizedFile r = VoxelizeFile(o, strands, nullptr);
  // The same volume as VoxelizeStrands on the preset's grid.
  VoxelizeStats stats;
  const Volume direct =
      VoxelizeStrands(o.voxelize, hair, VoxelGrid(GetPreset("tiny")), nullptr, &stats);
  EXPECT_EQ(r.volume.data, direct.data);
  EXPECT_EQ(r.stats.occupied, stats.occupied);
  EXPECT_GT(r.stats.occupied, 0);
  EXPECT_EQ(r.hair.strands.size(), hair.strands.size());
  const NpyArray npy = ReadNpy(o.npy);
  EXPECT_EQ(npy.type, NpyType::kInt8);
  EXPECT_EQ(npy.shape, (std::vector<int64_t>{3, 12, 16, 16}));
  const Volume back = ReadVolumeNpy(o.npy);
  for (size_t i = 0; i < back.data.size(); ++i)
    ASSERT_NEAR(back.data[i], r.volume.data[i], 0.5 / 127 + 1e-6) << i;
  EXPECT_EQ(ReadPng(o.preview + "_depth.png").height, 512);  // 16 rows × 32
  EXPECT_TRUE(fs::exists(o.preview + "_column.png"));
  EXPECT_TRUE(fs::exists(o.preview + "_row.png"));
#if HAIRGAN_HAS_VDB
  EXPECT_GT(fs::file_size(o.vdb), 0u);
#endif
  // Errors: no output, wrong extensions, an unknown preset, a missing strand file.
  VoxelizeFilesOptions bad;
  EXPECT_THROW(VoxelizeFile(bad, strands, nullptr), InvalidArgument);
  bad.npy = (dir / "y.txt").string();
  EXPECT_THROW(VoxelizeFile(bad, strands, nullptr), InvalidArgument);
  bad = {};
  bad.vdb = (dir / "y.npy").string();
  EXPECT_THROW(VoxelizeFile(bad, strands, nullptr), InvalidArgument);
  bad = {};
  bad.npy = o.npy;
  bad.preset = "huge";
  EXPECT_THROW(VoxelizeFile(bad, strands, nullptr), InvalidArgument);
  bad.preset = "tiny";
  EXPECT_THROW(VoxelizeFile(bad, (dir / "none.data").string(), nullptr), IoError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hairgan
