#include "hairgan/dataset/voxelize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/npy.h"
#include "hairgan/dataset/test_hair.h"

namespace hairgan {
namespace {

using testing::AngleDeg;
using testing::PointSegmentDistance;

VoxelMask NoExclusion(const VoxelGrid& grid) {
  return VoxelMask(grid.depth(), grid.height(), grid.width());
}

// Every voxel either holds a unit vector or exactly (0, 0, 0).
void ExpectUnitOrZero(const Volume& v) {
  int64_t bad = 0;
  for (int d = 0; d < v.depth; ++d) {
    for (int h = 0; h < v.height; ++h) {
      for (int w = 0; w < v.width; ++w) {
        const Eigen::Vector3f x = v.Vector(d, h, w);
        const float n = x.norm();
        if (!(n == 0.0f || std::abs(n - 1.0f) < 1e-4f)) ++bad;
      }
    }
  }
  EXPECT_EQ(bad, 0);
}

class StraightStrandTest : public ::testing::TestWithParam<std::string> {};

TEST_P(StraightStrandTest, OccupiesOnlyVoxelsAlongTheLineWithItsDirection) {
  const VoxelGrid grid(GetPreset(GetParam()));
  const Eigen::Vector3d a(-0.10, 1.85, 0.12), b(0.12, 1.40, -0.15);  // not axis-aligned
  HairModel hair;
  hair.strands.push_back(testing::StraightStrand(a, b, 37));
  VoxelizeStats stats;
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid, NoExclusion(grid), &stats);
  ExpectUnitOrZero(v);
  const Eigen::Vector3d dir = (b - a).normalized();
  int64_t occupied = 0, near_missing = 0;
  double worst_angle = 0, worst_distance = 0;
  for (int d = 0; d < grid.depth(); ++d) {
    for (int h = 0; h < grid.height(); ++h) {
      for (int w = 0; w < grid.width(); ++w) {
        const double dist = PointSegmentDistance(grid.VoxelCenter(d, h, w), a, b) / grid.step();
        if (v.Occupied(d, h, w)) {
          ++occupied;
          worst_distance = std::max(worst_distance, dist);
          worst_angle = std::max(worst_angle, AngleDeg(v.Vector(d, h, w).cast<double>(), dir));
        } else if (dist <= 0.5) {
          ++near_missing;  // a voxel the line passes close to its centre must be hair
        }
      }
    }
  }
  const double length_voxels = (b - a).norm() / grid.step();
  std::printf(
      "[%s] straight strand: %lld occupied (%.1f per voxel of length), worst distance "
      "%.3f voxels, worst angle %.4f deg\n",
      GetParam().c_str(), static_cast<long long>(occupied), occupied / length_voxels,
      worst_distance, worst_angle);
  EXPECT_LE(worst_distance, 1.0);
  EXPECT_LT(worst_angle, 1.0);
  EXPECT_EQ(near_missing, 0);
  // A tube of radius ~0.9–1 voxel: between 1 and 5 voxels per voxel of length.
  EXPECT_GT(occupied, 1.0 * length_voxels);
  EXPECT_LT(occupied, 5.0 * length_voxels);
  EXPECT_EQ(stats.occupied, occupied);
  EXPECT_EQ(stats.cancelled, 0);
}

INSTANTIATE_TEST_SUITE_P(Presets, StraightStrandTest, ::testing::Values("cpu", "paper", "tiny"));

TEST(VoxelizeTest, ArcDirectionFollowsTheTangentRootToTip) {
  const VoxelGrid grid(GetPreset("cpu"));
  // A half circle of radius 0.15 m in the x-y plane, root at the top, tip at the bottom.
  const Eigen::Vector3d c(0.0, 1.6, 0.0);
  const double radius = 0.15;
  Strand s;
  for (int i = 0; i < 200; ++i) {
    const double t = M_PI * i / 199;  // polar angle from +y
    s.push_back((c + radius * Eigen::Vector3d(std::sin(t), std::cos(t), 0)).cast<float>());
  }
  HairModel hair;
  hair.strands.push_back(s);
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid, NoExclusion(grid));
  double sum = 0, worst = 0;
  int64_t count = 0;
  for (int d = 0; d < grid.depth(); ++d) {
    for (int h = 0; h < grid.height(); ++h) {
      for (int w = 0; w < grid.width(); ++w) {
        if (!v.Occupied(d, h, w)) continue;
        const Eigen::Vector3d p = grid.VoxelCenter(d, h, w) - c;
        const double t = std::atan2(p.x(), p.y());
        if (t < 0.05 || t > M_PI - 0.05) continue;  // leave out the two ends
        const Eigen::Vector3d tangent(std::cos(t), -std::sin(t), 0);
        const double e = AngleDeg(v.Vector(d, h, w).cast<double>(), tangent);
        sum += e;
        worst = std::max(worst, e);
        ++count;
      }
    }
  }
  std::printf("arc: %lld voxels, mean angle error %.2f deg, worst %.2f deg\n",
              static_cast<long long>(count), sum / count, worst);
  EXPECT_GT(count, 40);
  EXPECT_LT(sum / count, 2.0);
  EXPECT_LT(worst, 8.0);
}

TEST(VoxelizeTest, OpposingStrandsCancelAndAreFilledFromNeighbours) {
  const VoxelGrid grid(GetPreset("cpu"));
  HairModel hair;
  // Two strands down the same line in opposite directions over the middle part only, plus a long
  // downward strand next to them that gives the neighbours a direction.
  const Eigen::Vector3d top(0.0, 1.80, 0.0), bottom(0.0, 1.50, 0.0);
  hair.strands.push_back(testing::StraightStrand(top, bottom, 50));
  hair.strands.push_back(testing::StraightStrand({0.0, 1.70, 0.0}, {0.0, 1.60, 0.0}, 30));
  hair.strands.push_back(testing::StraightStrand({0.0, 1.60, 0.0}, {0.0, 1.70, 0.0}, 30));
  VoxelizeStats stats;
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid, NoExclusion(grid), &stats);
  ExpectUnitOrZero(v);
  // Along the middle part the first strand dominates (weight 1 : 2 against... no: 1 down + 1 down
  // + 1 up = net 1 down of 3), so the net direction still points down there.
  int d, h, w;
  ASSERT_TRUE(grid.PointToIndex({0.0, 1.65, 0.0}, &d, &h, &w));
  EXPECT_LT(AngleDeg(v.Vector(d, h, w).cast<double>(), {0, -1, 0}), 1.0);
  // With only the two opposing strands every splatted voxel cancels; all stay occupied with a
  // unit vector.
  HairModel opposing;
  opposing.strands.assign(hair.strands.begin() + 1, hair.strands.end());
  const Volume u = VoxelizeStrandsExcluding({}, opposing, grid, NoExclusion(grid), &stats);
  ExpectUnitOrZero(u);
  EXPECT_GT(stats.cancelled, 0);
  EXPECT_EQ(stats.occupied, stats.splatted + stats.closed + stats.cavities);
  EXPECT_TRUE(u.Occupied(d, h, w));
}

// A hemispherical shell of meridian strands: the occupied volume is known analytically.
TEST(VoxelizeTest, ShellVolumeMatchesGeometry) {
  const VoxelGrid grid(GetPreset("cpu"));
  const Eigen::Vector3d c(0.0, 1.62, 0.0);
  const double r1 = 0.10, r2 = 0.14;
  const HairModel hair = testing::ShellHairstyle(c, r1, r2, M_PI / 2, 3000, 60, 11);
  VoxelizeStats stats;
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid, NoExclusion(grid), &stats);
  ExpectUnitOrZero(v);
  // The splat thickens the shell by the kernel radius r on both sides: expected volume
  // (2/3)π((r2 + r)³ − (r1 − r)³) (the cap at the top is left open by the strands' starting
  // angles, the closing makes up for that). r = 0.9 voxels at cpu.
  const double r = 0.9 * grid.step();
  const double expected = 2.0 / 3.0 * M_PI * (std::pow(r2 + r, 3) - std::pow(r1 - r, 3));
  const double measured = stats.occupied * std::pow(grid.step(), 3);
  double err_sum = 0;
  int64_t n = 0;
  for (int d = 0; d < grid.depth(); ++d) {
    for (int hh = 0; hh < grid.height(); ++hh) {
      for (int w = 0; w < grid.width(); ++w) {
        if (!v.Occupied(d, hh, w)) continue;
        const Eigen::Vector3d p = grid.VoxelCenter(d, hh, w) - c;
        const double rho = std::hypot(p.x(), p.z());
        if (rho < 0.02 || p.y() < 0.01) continue;  // pole and rim: direction undefined
        // Meridian tangent pointing away from the north pole (root → tip).
        const Eigen::Vector3d radial = p.normalized();
        const Eigen::Vector3d tangent =
            (Eigen::Vector3d(p.x(), 0, p.z()).normalized() * radial.y() -
             Eigen::Vector3d::UnitY() * rho / p.norm());
        err_sum += AngleDeg(v.Vector(d, hh, w).cast<double>(), tangent);
        ++n;
      }
    }
  }
  std::printf(
      "shell: measured %.5f m^3, expected %.5f m^3 (ratio %.3f); splatted %lld closed "
      "%lld cavities %lld; mean direction error %.2f deg\n",
      measured, expected, measured / expected, static_cast<long long>(stats.splatted),
      static_cast<long long>(stats.closed), static_cast<long long>(stats.cavities), err_sum / n);
  EXPECT_NEAR(measured / expected, 1.0, 0.15);
  EXPECT_LT(err_sum / n, 5.0);
}

// A closed spherical shell: its inside is a cavity and must be filled (or not, when disabled).
TEST(VoxelizeTest, ClosedShellInsideIsFilled) {
  const VoxelGrid grid(GetPreset("cpu"));
  const Eigen::Vector3d c(0.0, 1.60, 0.0);
  const HairModel hair = testing::ShellHairstyle(c, 0.12, 0.13, M_PI - 0.05, 3000, 80, 5);
  int d, h, w;
  ASSERT_TRUE(grid.PointToIndex(c, &d, &h, &w));
  VoxelizeStats stats;
  const Volume filled = VoxelizeStrandsExcluding({}, hair, grid, NoExclusion(grid), &stats);
  ExpectUnitOrZero(filled);
  EXPECT_TRUE(filled.Occupied(d, h, w));
  const double ball = 4.0 / 3.0 * M_PI * std::pow(0.13 + 0.9 * grid.step(), 3);
  const double measured = stats.occupied * std::pow(grid.step(), 3);
  std::printf("closed shell: measured %.5f m^3, full ball %.5f m^3, cavities %lld voxels\n",
              measured, ball, static_cast<long long>(stats.cavities));
  EXPECT_NEAR(measured / ball, 1.0, 0.1);
  EXPECT_GT(stats.cavities, 0);
  VoxelizeOptions no_fill;
  no_fill.fill_cavities = false;
  const Volume hollow = VoxelizeStrandsExcluding(no_fill, hair, grid, NoExclusion(grid), &stats);
  EXPECT_FALSE(hollow.Occupied(d, h, w));
  EXPECT_EQ(stats.cavities, 0);
  EXPECT_GT(EnclosedVoxels(OccupancyMask(hollow)).Count(), 1000);
}

// A dense curved hairstyle over a sphere head.
TEST(VoxelizeTest, WholeHairstyleIsAFilledVolumeOutsideTheHead) {
  const VoxelGrid grid(GetPreset("cpu"));
  const testing::SyntheticHead head;
  const HairModel hair = testing::SyntheticHairstyle(head, 4000, 60, 3);
  const VoxelMask excluded = testing::SphereMask(grid, head.centre, head.radius);
  VoxelizeStats stats;
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid, excluded, &stats);
  ExpectUnitOrZero(v);
  const VoxelMask occupied = OccupancyMask(v);
  const double fraction = double(occupied.Count()) / occupied.VoxelCount();
  // No occupied voxel inside the head, though strands start on its surface.
  int64_t inside = 0;
  for (size_t i = 0; i < occupied.data.size(); ++i) inside += occupied.data[i] && excluded.data[i];
  EXPECT_EQ(inside, 0);
  // Filled interior: no empty, non-head voxel is enclosed.
  EXPECT_EQ(EnclosedVoxels(occupied, &excluded).Count(), 0);
  // Without closing and cavity filling the same strands leave gaps and enclosed holes.
  VoxelizeOptions raw_options;
  raw_options.closing_radius = 0;
  raw_options.fill_cavities = false;
  VoxelizeStats raw_stats;
  const Volume raw = VoxelizeStrandsExcluding(raw_options, hair, grid, excluded, &raw_stats);
  const VoxelMask raw_mask = OccupancyMask(raw);
  const int64_t raw_enclosed = EnclosedVoxels(raw_mask, &excluded).Count();
  // Structural bounds: raw ⊆ result ⊆ dilation of raw by the closing radius ∪ cavities.
  int64_t not_superset = 0;
  for (size_t i = 0; i < raw_mask.data.size(); ++i)
    not_superset += raw_mask.data[i] && !occupied.data[i];
  EXPECT_EQ(not_superset, 0);
  std::printf(
      "hairstyle: fraction %.4f (raw %.4f, %lld enclosed raw voxels); splatted %lld closed "
      "%lld cavities %lld cancelled %lld\n",
      fraction, double(raw_mask.Count()) / raw_mask.VoxelCount(),
      static_cast<long long>(raw_enclosed), static_cast<long long>(stats.splatted),
      static_cast<long long>(stats.closed), static_cast<long long>(stats.cavities),
      static_cast<long long>(stats.cancelled));
  EXPECT_GT(raw_enclosed, 0);
  EXPECT_GT(fraction, 0.0);
}

TEST(VoxelizeTest, RejectsBadOptionsAndPoints) {
  const VoxelGrid grid(GetPreset("tiny"));
  VoxelizeOptions bad;
  bad.splat_radius = 0;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = {};
  bad.closing_radius = -1;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = {};
  bad.cancel_ratio = 1;
  EXPECT_THROW(bad.Check(), InvalidArgument);
  bad = {};
  bad.smoothing_iterations = -1;
  EXPECT_THROW(VoxelizeStrandsExcluding(bad, HairModel{}, grid, NoExclusion(grid)),
               InvalidArgument);
  HairModel nan_hair;
  nan_hair.strands.push_back({Eigen::Vector3f(0, 1.6f, 0),
                              Eigen::Vector3f(0, std::numeric_limits<float>::quiet_NaN(), 0)});
  try {
    VoxelizeStrandsExcluding({}, nan_hair, grid, NoExclusion(grid));
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("strand 0 point 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VoxelizeStrandsExcluding({}, HairModel{}, grid, VoxelMask(1, 2, 3)),
               InvalidArgument);
}

TEST(VoxelizeTest, EmptyAndOutsideStrandsGiveEmptyVolume) {
  const VoxelGrid grid(GetPreset("tiny"));
  HairModel hair;
  hair.strands.push_back({Eigen::Vector3f(0, 1.6f, 0)});  // 1-point strand: no hair
  hair.strands.push_back(testing::StraightStrand({2, 2, 2}, {3, 3, 3}, 5));  // outside the box
  VoxelizeStats stats;
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid, NoExclusion(grid), &stats);
  EXPECT_EQ(stats.occupied, 0);
  for (float x : v.data) ASSERT_EQ(x, 0.0f);
}

}  // namespace
}  // namespace hairgan
