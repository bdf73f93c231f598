#include "hairgan/dataset/voxelize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/dataset/test_hair.h"
#include "hairgan/io/volume_npy.h"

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
  for (const double merge_angle : {3.0, 0.0}) {
    VoxelizeOptions options;
    options.merge_angle_deg = merge_angle;
    const Volume v = VoxelizeStrandsExcluding(options, hair, grid, NoExclusion(grid));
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
    std::printf(
        "arc (merge angle %.0f deg): %lld voxels, mean angle error %.2f deg, worst %.2f deg\n",
        merge_angle, static_cast<long long>(count), sum / count, worst);
    EXPECT_GT(count, 40);
    // Merging runs of segments into chords costs at most about the merge angle.
    EXPECT_LT(sum / count, merge_angle > 0 ? 1.5 : 0.1);
    EXPECT_LT(worst, merge_angle > 0 ? 4.0 : 0.5);
  }
}

TEST(VoxelizeTest, OpposingStrandsCancelAndAreFilledFromNeighbours) {
  const VoxelGrid grid(GetPreset("cpu"));
  HairModel hair;
  // Two strands down the same line in opposite directions over the middle part only, plus a long
  // downward strand two voxels beside them (beyond the splat radius of 0.9 voxels, so it adds no
  // weight to their voxels) that gives the neighbours a direction.
  const double side = 2.0 * grid.step();
  hair.strands.push_back(testing::StraightStrand({side, 1.80, 0.0}, {side, 1.50, 0.0}, 50));
  hair.strands.push_back(testing::StraightStrand({0.0, 1.70, 0.0}, {0.0, 1.60, 0.0}, 30));
  hair.strands.push_back(testing::StraightStrand({0.0, 1.60, 0.0}, {0.0, 1.70, 0.0}, 30));
  VoxelizeStats stats;
  const Volume v = VoxelizeStrandsExcluding({}, hair, grid, NoExclusion(grid), &stats);
  ExpectUnitOrZero(v);
  // The pair's voxels cancel and take the direction of their neighbours: down.
  EXPECT_GT(stats.cancelled, 0);
  int d, h, w;
  ASSERT_TRUE(grid.PointToIndex({0.0, 1.65, 0.0}, &d, &h, &w));
  ASSERT_TRUE(v.Occupied(d, h, w));
  const double filled_error = AngleDeg(v.Vector(d, h, w).cast<double>(), {0, -1, 0});
  std::printf("cancelled %lld voxels; the middle one points %.2f deg from down\n",
              static_cast<long long>(stats.cancelled), filled_error);
  EXPECT_LT(filled_error, 10.0);
  // With only the two opposing strands every splatted voxel cancels; all stay occupied with a
  // unit vector.
  HairModel opposing;
  opposing.strands.assign(hair.strands.begin() + 1, hair.strands.end());
  const Volume u = VoxelizeStrandsExcluding({}, opposing, grid, NoExclusion(grid), &stats);
  ExpectUnitOrZero(u);
  EXPECT_GT(stats.cancelled, 0);
  EXPECT_EQ(stats.cancelled, stats.splatted);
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
  // Upper bound: the closing lies inside the dilation of the raw occupancy by its radius, and the
  // cavity fill adds stats.cavities voxels.
  const double r = VoxelizeOptions{}.closing_radius / grid.step();
  const std::vector<float> dist = SquaredDistanceTransform(raw_mask);
  int64_t dilated = 0, outside_dilation = 0;
  for (size_t i = 0; i < dist.size(); ++i) {
    const bool in = dist[i] <= r * r + 1e-4;
    dilated += in;
    outside_dilation += occupied.data[i] && !in;
  }
  EXPECT_LE(outside_dilation, stats.cavities);
  std::printf("hairstyle: dilation bound %.4f\n", double(dilated) / raw_mask.VoxelCount());
  // Band: the strands fill a layer 2–30 mm thick (plus waves) around a 19 cm head down to 10–35 cm
  // below the roots; measured 0.152 of the 48x64x64 box at seed 3 (raw splat 0.140, dilation
  // bound 0.21). The band (±12 %) admits kernel tweaks but not a closing that fails (≈ raw) or
  // bleeds (≈ dilation).
  EXPECT_GT(fraction, 0.134);
  EXPECT_LT(fraction, 0.170);
}

// The options are in metres: the paper and cpu presets describe the same hair volume.
TEST(VoxelizeTest, PresetsAgreeInModelSpace) {
  const testing::SyntheticHead head;
  const HairModel hair = testing::SyntheticHairstyle(head, 3000, 60, 21);
  const VoxelGrid paper(GetPreset("paper")), cpu(GetPreset("cpu"));
  const Volume fine = VoxelizeStrandsExcluding(
      {}, hair, paper, testing::SphereMask(paper, head.centre, head.radius));
  const Volume coarse =
      VoxelizeStrandsExcluding({}, hair, cpu, testing::SphereMask(cpu, head.centre, head.radius));
  // Each cpu voxel is 2x2x2 paper voxels: occupied when at least half of them are.
  int64_t both = 0, either = 0;
  double angle_sum = 0;
  for (int d = 0; d < cpu.depth(); ++d) {
    for (int h = 0; h < cpu.height(); ++h) {
      for (int w = 0; w < cpu.width(); ++w) {
        int count = 0;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int k = 0; k < 8; ++k) {
          const int fd = 2 * d + (k & 1), fh = 2 * h + ((k >> 1) & 1), fw = 2 * w + (k >> 2);
          if (!fine.Occupied(fd, fh, fw)) continue;
          ++count;
          sum += fine.Vector(fd, fh, fw).cast<double>();
        }
        const bool a = count >= 4, b = coarse.Occupied(d, h, w);
        both += a && b;
        either += a || b;
        if (a && b && sum.norm() > 0.5) {
          angle_sum += AngleDeg(sum, coarse.Vector(d, h, w).cast<double>());
        }
      }
    }
  }
  const double iou = double(both) / either;
  std::printf("presets: IoU(paper downsampled, cpu) %.3f, mean direction difference %.2f deg\n",
              iou, angle_sum / both);
  EXPECT_GT(iou, 0.8);
  EXPECT_LT(angle_sum / both, 20.0);
}

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/hairgan_dataset_test_" + name;
}

// The volume written as .npy is a plain NumPy array [3, D, H, W]: header bytes checked here, and
// loaded with numpy itself (python3-numpy is installed by scripts/setup.sh).
TEST(VoxelizeTest, NpyFileIsAPlainNumpyArray) {
  const VoxelGrid grid(GetPreset("tiny"));
  const testing::SyntheticHead head;
  const HairModel hair = testing::SyntheticHairstyle(head, 1500, 40, 8);
  VoxelizeStats stats;
  const Volume v = VoxelizeStrandsExcluding(
      {}, hair, grid, testing::SphereMask(grid, head.centre, head.radius), &stats);
  ASSERT_GT(stats.occupied, 50);
  const std::string path = TempPath("volume.npy");
  WriteVolumeNpy(path, v);
  const std::vector<uint8_t> bytes = ReadFileBytes(path);
  ASSERT_GT(bytes.size(), 10u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 6), "\x93NUMPY");
  const size_t header_len = bytes[8] | (size_t(bytes[9]) << 8);  // version 1.0 layout
  ASSERT_EQ(bytes[6], 1);
  const std::string header(bytes.begin() + 10, bytes.begin() + 10 + header_len);
  EXPECT_NE(header.find("'descr': '<f4'"), std::string::npos) << header;
  EXPECT_NE(header.find("'fortran_order': False"), std::string::npos) << header;
  EXPECT_NE(header.find("'shape': (3, 12, 16, 16)"), std::string::npos) << header;
  EXPECT_EQ((10 + header_len) % 64, 0u);
  ASSERT_EQ(bytes.size(), 10 + header_len + 4 * v.data.size());
  EXPECT_EQ(std::memcmp(bytes.data() + 10 + header_len, v.data.data(), 4 * v.data.size()), 0);
  // numpy: shape, dtype, unit vectors inside, exact zeros outside, same occupied count.
  const std::string script =
      "import numpy, sys; a = numpy.load(sys.argv[1]); "
      "assert a.shape == (3, 12, 16, 16) and a.dtype == numpy.float32; "
      "n = numpy.linalg.norm(a, axis=0); occ = n > 0.5; "
      "assert numpy.allclose(n[occ], 1, atol=1e-4) and (a[:, ~occ] == 0).all(); "
      "print(int(occ.sum()))";
  // Debian's interpreter first (where setup.sh installs python3-numpy), then whatever is on PATH.
  std::string python;
  for (const char* candidate : {"/usr/bin/python3", "python3"}) {
    const std::string probe = std::string(candidate) + " -c 'import numpy' > /dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) {
      python = candidate;
      break;
    }
  }
  if (python.empty()) {
    std::remove(path.c_str());
    // scripts/setup.sh installs python3-numpy, so a missing numpy is a broken setup, not a reason
    // to pass; builds made without it can opt out explicitly.
    if (std::getenv("HAIRGAN_ALLOW_NO_NUMPY") != nullptr) {
      GTEST_SKIP() << "HAIRGAN_ALLOW_NO_NUMPY is set and there is no python3 with numpy";
    }
    FAIL() << "no python3 with numpy (scripts/setup.sh installs python3-numpy; set "
              "HAIRGAN_ALLOW_NO_NUMPY=1 to skip this check)";
  }
  const std::string command = python + " -c \"" + script + "\" " + path;
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[64] = {0};
  const bool got = std::fgets(line, sizeof line, pipe) != nullptr;
  EXPECT_EQ(pclose(pipe), 0) << command;
  ASSERT_TRUE(got);
  EXPECT_EQ(std::atoll(line), stats.occupied);
  std::remove(path.c_str());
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
