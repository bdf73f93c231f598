#include "hairgan/synth/rough_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A [3, D, H, W] volume of the preset whose occupied voxels are those with centres inside the
// sphere; the vector there is +y.
Volume SphereVolume(const Preset& preset, const Eigen::Vector3d& centre, double radius) {
  const VoxelGrid grid(preset);
  Volume v(3, grid.depth(), grid.height(), grid.width());
  for (int d = 0; d < grid.depth(); ++d)
    for (int h = 0; h < grid.height(); ++h)
      for (int w = 0; w < grid.width(); ++w)
        if ((grid.VoxelCenter(d, h, w) - centre).norm() < radius) v.at(1, d, h, w) = 1.0f;
  return v;
}

TEST(RoughShape, SphereMeshesToAClosedSurfaceOfTheRightArea) {
  const Eigen::Vector3d centre = ModelBox::Center();
  const double radius = 0.06;  // 10.6 voxels of the paper grid
  const Volume volume = SphereVolume(GetPreset("paper"), centre, radius);
  const RoughShape shape = BuildRoughShape({}, volume);
  EXPECT_EQ(shape.removed_island_voxels(), 0);
  EXPECT_EQ(shape.filled_hole_voxels(), 0);
  // Exact near the surface; the smoothing rounds the distance's cusp at the centre.
  EXPECT_LT(shape.SignedDistance(centre), -radius + 3 * shape.grid().step());
  EXPECT_NEAR(shape.SignedDistance(centre + Eigen::Vector3d(radius - 0.01, 0, 0)), -0.01,
              0.5 * shape.grid().step());
  EXPECT_NEAR(shape.SignedDistance(centre + Eigen::Vector3d(0, 0, radius + 0.02)), 0.02,
              0.5 * shape.grid().step());
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, -0.5).normalized();
  EXPECT_GT(shape.Normal(centre + radius * dir).dot(dir), 0.99);

  for (int refinement : {1, 2}) {
    const TriangleMesh mesh = MeshRoughShape(shape, refinement);
    ASSERT_GT(mesh.faces.size(), 1000u);
    // Every undirected edge in exactly two triangles, every directed edge in exactly one.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& f : mesh.faces)
      for (int e = 0; e < 3; ++e) ++directed[{f[e], f[(e + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
      ASSERT_EQ(count, 1) << "directed edge used twice";
      ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << "boundary edge";
    }
    // Area and (signed, by the divergence theorem) enclosed volume of the true sphere.
    const double area = MeshArea(mesh);
    EXPECT_NEAR(area / (4 * kPi * radius * radius), 1.0, 0.03) << "refinement " << refinement;
    double enclosed = 0;
    for (const auto& f : mesh.faces) {
      const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>() - centre,
                            b = mesh.vertices[f[1]].cast<double>() - centre,
                            c = mesh.vertices[f[2]].cast<double>() - centre;
      enclosed += a.dot(b.cross(c)) / 6;
    }
    EXPECT_NEAR(enclosed / (4.0 / 3 * kPi * std::pow(radius, 3)), 1.0, 0.05);
    // Vertices on the sphere to a fraction of a voxel.
    double worst = 0;
    for (const auto& v : mesh.vertices)
      worst = std::max(worst, std::abs((v.cast<double>() - centre).norm() - radius));
    EXPECT_LT(worst, 0.5 * shape.grid().step());
  }
}

TEST(RoughShape, RemovesIslandsAndClosesHoles) {
  const Preset& preset = GetPreset("cpu");
  const Eigen::Vector3d centre = ModelBox::Center();
  Volume volume = SphereVolume(preset, centre, 0.08);
  const VoxelGrid grid(preset);
  int d, h, w;
  ASSERT_TRUE(grid.PointToIndex(centre, &d, &h, &w));
  for (int c = 0; c < 3; ++c) volume.at(c, d, h, w) = 0;  // a one-voxel hole at the centre
  volume.at(1, 1, 1, 1) = 1;                              // a one-voxel island in a corner
  volume.at(0, 2, 2, 2) = 0.3f;                           // below 0.5: not occupied
  const RoughShape shape = BuildRoughShape({}, volume);
  EXPECT_EQ(shape.removed_island_voxels(), 1);
  EXPECT_EQ(shape.filled_hole_voxels(), 1);
  EXPECT_TRUE(shape.Occupied(d, h, w));
  EXPECT_FALSE(shape.Occupied(1, 1, 1));
  EXPECT_LT(shape.SignedDistance(centre), -0.05);

  RoughShapeOptions keep;
  keep.min_island_volume = 0;
  keep.min_island_fraction = 0;
  keep.max_hole_volume = 0;
  const RoughShape raw = BuildRoughShape(keep, volume);
  EXPECT_EQ(raw.removed_island_voxels(), 0);
  EXPECT_EQ(raw.filled_hole_voxels(), 0);
  EXPECT_FALSE(raw.Occupied(d, h, w));
  EXPECT_TRUE(raw.Occupied(1, 1, 1));
}

TEST(RoughShape, BadVolumesAndOptionsAreRejected) {
  const Preset& preset = GetPreset("tiny");
  Volume empty(3, preset.depth, preset.height, preset.width);
  EXPECT_THROW(BuildRoughShape({}, empty), InvalidArgument);
  Volume two(2, preset.depth, preset.height, preset.width);
  EXPECT_THROW(BuildRoughShape({}, two), InvalidArgument);
  RoughShapeOptions bad;
  bad.smoothing_voxels = -1;
  EXPECT_THROW(bad.Check(), InvalidArgument);
}

TEST(RoughShape, WritesObjAndPly) {
  const RoughShape shape =
      BuildRoughShape({}, SphereVolume(GetPreset("cpu"), ModelBox::Center(), 0.1));
  const TriangleMesh mesh = MeshRoughShape(shape, 1);
  const auto dir = std::filesystem::temp_directory_path();
  const std::string obj = (dir / "hairgan_synth_shape.obj").string();
  const std::string ply = (dir / "hairgan_synth_shape.ply").string();
  WriteMesh(obj, mesh);
  WriteMesh(ply, mesh);
  std::ifstream in(obj);
  size_t v = 0, f = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("f ", 0) == 0) ++f;
  }
  EXPECT_EQ(v, mesh.vertices.size());
  EXPECT_EQ(f, mesh.faces.size());
  EXPECT_GT(std::filesystem::file_size(ply), mesh.vertices.size() * 12 + mesh.faces.size() * 13);
  EXPECT_THROW(WriteMesh((dir / "x.stl").string(), mesh), InvalidArgument);
  std::filesystem::remove(obj);
  std::filesystem::remove(ply);
}

}  // namespace
}  // namespace hairgan
