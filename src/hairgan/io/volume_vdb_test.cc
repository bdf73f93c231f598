#include "hairgan/io/volume_vdb.h"

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"

namespace hairgan {
namespace {

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/hairgan_vdb_test_" + name;
}

// A cpu-preset volume with a random set of unit vectors (about 5 % of the voxels).
Volume RandomVolume(uint64_t seed) {
  const Preset& p = GetPreset("cpu");
  Volume v(3, p.depth, p.height, p.width);
  Rng rng(seed);
  for (int d = 0; d < v.depth; ++d) {
    for (int h = 0; h < v.height; ++h) {
      for (int w = 0; w < v.width; ++w) {
        if (!rng.Bernoulli(0.05)) continue;
        const Eigen::Vector3d u = rng.UnitVector();
        for (int c = 0; c < 3; ++c) v.at(c, d, h, w) = static_cast<float>(u[c]);
      }
    }
  }
  // The corners of the grid, to check the index mapping at its extremes.
  v.at(0, 0, 0, 0) = 1;
  v.at(1, v.depth - 1, v.height - 1, v.width - 1) = -1;
  return v;
}

TEST(VolumeVdbTest, RoundTripIsExact) {
  const Volume v = RandomVolume(3);
  const std::string path = TempPath("round_trip.vdb");
  WriteVolumeVdb(path, v);
  const Volume u = ReadVolumeVdb(path);
  ASSERT_EQ(u.depth, v.depth);
  ASSERT_EQ(u.height, v.height);
  ASSERT_EQ(u.width, v.width);
  ASSERT_EQ(u.channels, 3);
  for (size_t i = 0; i < v.data.size(); ++i) ASSERT_EQ(u.data[i], v.data[i]) << i;
  std::remove(path.c_str());
}

TEST(VolumeVdbTest, GridsAreInModelSpaceMetres) {
  const Volume v = RandomVolume(4);
  const std::string path = TempPath("world.vdb");
  WriteVolumeVdb(path, v);
  openvdb::initialize();
  openvdb::io::File file(path);
  file.open();
  auto orientation = openvdb::gridPtrCast<openvdb::Vec3SGrid>(file.readGrid("orientation"));
  auto occupancy = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("occupancy"));
  file.close();
  ASSERT_TRUE(orientation);
  ASSERT_TRUE(occupancy);
  EXPECT_EQ(occupancy->getGridClass(), openvdb::GRID_FOG_VOLUME);
  const VoxelGrid grid(v.depth, v.height, v.width);
  EXPECT_NEAR(orientation->voxelSize()[0], grid.step(), 1e-12);
  int64_t occupied = 0;
  for (int d = 0; d < v.depth; ++d) {
    for (int h = 0; h < v.height; ++h) {
      for (int w = 0; w < v.width; ++w) {
        if (!v.Occupied(d, h, w)) continue;
        ++occupied;
        // The world position of the voxel centre selects the same voxel in the VDB grid.
        const Eigen::Vector3d c = grid.VoxelCenter(d, h, w);
        const openvdb::Coord ijk =
            orientation->transform().worldToIndexCellCentered(openvdb::Vec3d(c.x(), c.y(), c.z()));
        EXPECT_EQ(ijk, openvdb::Coord(w, v.height - 1 - h, v.depth - 1 - d));
        const openvdb::Vec3s value = orientation->tree().getValue(ijk);
        EXPECT_EQ(value.x(), v.at(0, d, h, w));
        EXPECT_EQ(value.y(), v.at(1, d, h, w));
        EXPECT_EQ(occupancy->tree().getValue(ijk), 1.0f);
      }
    }
  }
  EXPECT_EQ(static_cast<int64_t>(orientation->activeVoxelCount()), occupied);
  EXPECT_EQ(static_cast<int64_t>(occupancy->activeVoxelCount()), occupied);
  // World bounding box inside the model box.
  const openvdb::CoordBBox box = orientation->evalActiveVoxelBoundingBox();
  const openvdb::Vec3d lo = orientation->indexToWorld(box.min().asVec3d());
  const openvdb::Vec3d hi = orientation->indexToWorld(box.max().asVec3d());
  EXPECT_GT(lo.x(), ModelBox::Origin().x());
  EXPECT_GT(lo.y(), ModelBox::Origin().y());
  EXPECT_LT(hi.z(), ModelBox::Max().z());
  std::remove(path.c_str());
}

TEST(VolumeVdbTest, ErrorsNameTheFile) {
  EXPECT_THROW(ReadVolumeVdb(TempPath("missing.vdb")), IoError);
  const std::string garbage = TempPath("garbage.vdb");
  {
    std::ofstream out(garbage);
    out << "not a vdb file at all";
  }
  try {
    ReadVolumeVdb(garbage);
    FAIL() << "no exception";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos) << e.what();
  }
  std::remove(garbage.c_str());
  // A VDB file without an "orientation" grid.
  openvdb::initialize();
  const std::string other = TempPath("other.vdb");
  openvdb::FloatGrid::Ptr g = openvdb::FloatGrid::create();
  g->setName("density");
  openvdb::io::File(other).write(openvdb::GridPtrVec{g});
  EXPECT_THROW(ReadVolumeVdb(other), FormatError);
  std::remove(other.c_str());
  EXPECT_THROW(WriteVolumeVdb(TempPath("bad.vdb"), Volume(3, 5, 5, 5)), InvalidArgument);
  EXPECT_THROW(WriteVolumeVdb("/nonexistent-folder/x.vdb", RandomVolume(1)), IoError);
}

}  // namespace
}  // namespace hairgan
