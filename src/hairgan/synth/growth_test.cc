#include "hairgan/synth/growth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/synth/orientation_field.h"
#include "hairgan/synth/rough_shape.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A volume of the preset: occupied where inside(p) at the voxel centre, with vector field(p).
Volume MakeVolume(const Preset& preset, const std::function<bool(const Eigen::Vector3d&)>& inside,
                  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& field) {
  const VoxelGrid grid(preset);
  Volume v(3, grid.depth(), grid.height(), grid.width());
  for (int d = 0; d < grid.depth(); ++d)
    for (int h = 0; h < grid.height(); ++h)
      for (int w = 0; w < grid.width(); ++w) {
        const Eigen::Vector3d p = grid.VoxelCenter(d, h, w);
        if (!inside(p)) continue;
        const Eigen::Vector3d f = field(p).normalized();
        for (int c = 0; c < 3; ++c) v.at(c, d, h, w) = static_cast<float>(f[c]);
      }
  return v;
}

TEST(Growth, ConstantFieldGivesStraightStrandsOfTheExpectedLength) {
  const Preset& preset = GetPreset("paper");
  const double y_bottom = 1.40;
  const Volume volume = MakeVolume(
      preset,
      [&](const Eigen::Vector3d& p) {
        return std::abs(p.x()) < 0.1 && std::abs(p.z()) < 0.1 && p.y() > y_bottom && p.y() < 1.85;
      },
      [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, -1, 0); });
  const RoughShape shape = BuildRoughShape({}, volume);
  const GrowthField field = BuildGrowthField({}, volume, shape);
  const Eigen::Vector3d start(0.01, 1.80, 0.02);
  for (int integrator : {2, 4}) {
    GrowthOptions options;
    options.integrator = integrator;
    options.max_length = 0.3;
    const Strand strand = TraceStrand(options, field, shape, nullptr, start, {0, -1, 0});
    EXPECT_NEAR(StrandLength(strand), 0.3, 1e-6);
    EXPECT_NEAR(strand.back().y(), 1.50, 1e-5);
    for (const auto& p : strand) {
      EXPECT_NEAR(p.x(), start.x(), 1e-6);
      EXPECT_NEAR(p.z(), start.z(), 1e-6);
    }
    // Without the length limit the strand stops at the bottom face of the rough shape: the
    // lowest occupied voxel's bottom face, within one step.
    options.max_length = 1.0;
    const Strand to_exit = TraceStrand(options, field, shape, nullptr, start, {0, -1, 0});
    const VoxelGrid grid(preset);
    double lowest_face = 1e9;
    for (int h = 0; h < grid.height(); ++h)
      if (shape.Occupied(grid.depth() / 2, h, grid.width() / 2))
        lowest_face =
            std::min(lowest_face, grid.VoxelCenter(grid.depth() / 2, h, grid.width() / 2).y() -
                                      0.5 * grid.step());
    EXPECT_NEAR(StrandLength(to_exit), start.y() - lowest_face, 0.5 * grid.step() + 1e-6);
  }
}

TEST(Growth, RotatingFieldGivesCirclesOfTheExpectedRadius) {
  const Preset& preset = GetPreset("paper");
  const Eigen::Vector3d axis_point(0, 1.6, 0);
  auto radius_of = [&](const Eigen::Vector3d& p) {
    return std::hypot(p.x() - axis_point.x(), p.y() - axis_point.y());
  };
  const Volume volume = MakeVolume(
      preset,
      [&](const Eigen::Vector3d& p) {
        const double r = radius_of(p);
        return r > 0.03 && r < 0.15 && std::abs(p.z()) < 0.05;
      },
      [&](const Eigen::Vector3d& p) {  // counter-clockwise about +z
        return Eigen::Vector3d(-(p.y() - axis_point.y()), p.x() - axis_point.x(), 0);
      });
  const RoughShape shape = BuildRoughShape({}, volume);
  const GrowthField field = BuildGrowthField({}, volume, shape);
  for (double radius : {0.06, 0.1}) {
    GrowthOptions options;
    options.max_length = 2 * kPi * radius;  // exactly one turn
    const Eigen::Vector3d start = axis_point + Eigen::Vector3d(radius, 0, 0.01);
    const Strand strand = TraceStrand(options, field, shape, nullptr, start, {0, 1, 0});
    EXPECT_NEAR(StrandLength(strand), options.max_length, 1e-6);
    double worst = 0;
    for (const auto& p : strand) {
      worst = std::max(worst, std::abs(radius_of(p.cast<double>()) - radius));
      EXPECT_NEAR(p.z(), 0.01, 1e-5);
    }
    EXPECT_LT(worst, 0.001) << "radius " << radius;  // < 0.2 voxel after a full turn
    EXPECT_LT((strand.back().cast<double>() - start).norm(), 0.004) << "the circle closes";
    // The strand went round counter-clockwise: a quarter turn in, it is at the top.
    const Eigen::Vector3d quarter = strand[strand.size() / 4].cast<double>() - axis_point;
    EXPECT_GT(quarter.y(), 0.9 * radius);
  }
}

TEST(Growth, StopsOnSharpBendsAndWithoutData) {
  const Preset& preset = GetPreset("cpu");
  // Two slabs with opposite... perpendicular fields meeting at y = 1.6: a 90° corner.
  const Volume volume = MakeVolume(
      preset,
      [](const Eigen::Vector3d& p) {
        return std::abs(p.x()) < 0.15 && std::abs(p.z()) < 0.1 && p.y() > 1.3 && p.y() < 1.9;
      },
      [](const Eigen::Vector3d& p) {
        return p.y() > 1.6 ? Eigen::Vector3d(0, -1, 0) : Eigen::Vector3d(1, 0, 0);
      });
  FieldOptions no_smoothing;
  no_smoothing.smoothing_iterations = 0;
  const RoughShape shape = BuildRoughShape({}, volume);
  const GrowthField field = BuildGrowthField(no_smoothing, volume, shape);
  GrowthOptions options;
  options.max_bend_degrees = 10;
  const Strand strand = TraceStrand(options, field, shape, nullptr, {0, 1.8, 0}, {0, -1, 0});
  EXPECT_GT(strand.back().y(), 1.6 - 2 * shape.grid().step());
  EXPECT_LT(strand.back().y(), 1.6 + 2 * shape.grid().step());
  options.max_bend_degrees = 60;
  const Strand turns = TraceStrand(options, field, shape, nullptr, {0, 1.8, 0}, {0, -1, 0});
  EXPECT_GT(turns.back().x(), 0.1) << "follows the corner when the bend limit allows";
  // Far outside the shape there is no field: the strand is only its start point.
  EXPECT_EQ(field.SampleField(Eigen::Vector3d(0.3, 1.3, 0.25)).norm(), 0.0);
  EXPECT_EQ(TraceStrand(options, field, shape, nullptr, {0.3, 1.3, 0.25}, {0, -1, 0}).size(), 1u);
}

TEST(Growth, RootsTakeTheVolumesGrowthSign) {
  // Hair combed straight back (−z) in a shell over the scalp: at every root the field is nearly
  // tangent, so its sign cannot come from the scalp normal. Grown with the volume's sign, every
  // strand goes back; aligned with the normal instead, the roots in front of the crown go forward.
  const Preset& preset = GetPreset("cpu");
  const Bust bust = Bust::Procedural();
  const Volume volume = MakeVolume(
      preset,
      [&](const Eigen::Vector3d& p) {
        const double sd = bust.SignedDistance(p);
        return sd > 0 && sd < 0.04 && p.y() > 1.62;
      },
      [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 0, -1); });
  const RoughShape shape = BuildRoughShape({}, volume);
  const GrowthField field = BuildGrowthField({}, volume, shape);
  auto forward_share = [&](bool signed_roots) {
    GrowthOptions options;
    options.strand_count = 1500;
    options.fill_fraction = 0;
    options.root_sign_from_field = signed_roots;
    const HairModel hair = GrowStrands(options, field, shape, bust);
    int forward = 0, moved = 0;
    for (const Strand& s : hair.strands) {
      const double dz = s.back().z() - s.front().z();
      if (std::abs(dz) < 0.01) continue;
      ++moved;
      forward += dz > 0;
    }
    EXPECT_GT(moved, 500);
    return double(forward) / std::max(1, moved);
  };
  const double signed_share = forward_share(true), unsigned_share = forward_share(false);
  // Measured: 0.1 % forward with the volume's sign, 41 % aligned with the normal.
  EXPECT_LT(signed_share, 0.02);
  EXPECT_GT(unsigned_share, 0.1) << "the test field must be ambiguous for the normal";
}

TEST(Growth, ASmallPatchGetsRootsAtMostFourTimesAsDenseAsTheWholeScalp) {
  // Hair on a patch of the scalp (a lock under a cap): strand_count roots there would be many
  // times as dense as on a full head; max_root_density bounds it (4× the whole-scalp density).
  const Preset& preset = GetPreset("cpu");
  const Bust bust = Bust::Procedural();
  const Eigen::Vector3d top(0, BustOptions{}.head_top_y, 0);
  auto patch_volume = [&](double radius) {
    return MakeVolume(
        preset,
        [&](const Eigen::Vector3d& p) {
          const double sd = bust.SignedDistance(p);
          return sd > 0 && sd < 0.03 && (p - top).norm() < radius;
        },
        [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 0, -1); });
  };
  GrowthOptions options;
  options.strand_count = 2000;
  options.fill_fraction = 0;
  auto grow = [&](double radius, GrowthStats* st) {
    const Volume v = patch_volume(radius);
    const RoughShape shape = BuildRoughShape({}, v);
    return GrowStrands(options, BuildGrowthField({}, v, shape), shape, bust, st);
  };
  GrowthStats small, large;
  grow(0.04, &small);  // about 50 cm² of about 700 cm² of scalp
  grow(0.12, &large);  // most of the upper head
  std::printf("roots kept: small patch %lld of %lld sampled, large %lld of %lld\n",
              (long long)small.roots_covered, (long long)small.roots_sampled,
              (long long)large.roots_covered, (long long)large.roots_sampled);
  EXPECT_EQ(small.roots_sampled, 4 * options.strand_count);
  EXPECT_LT(small.roots_covered, options.strand_count / 2);
  EXPECT_GT(small.roots_covered, 0);
  EXPECT_NEAR(double(large.roots_covered), options.strand_count, 0.15 * options.strand_count);
}

TEST(Growth, ResampleKeepsEndsAndSpacesEvenly) {
  Strand s = {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.1f, 0, 0),
              Eigen::Vector3f(0.1f, 0.3f, 0)};
  const Strand r = ResampleStrand(s, 9);
  ASSERT_EQ(r.size(), 9u);
  EXPECT_EQ(r.front(), s.front());
  EXPECT_EQ(r.back(), s.back());
  for (size_t i = 1; i < r.size(); ++i) EXPECT_NEAR((r[i] - r[i - 1]).norm(), 0.05, 1e-6);
  EXPECT_NEAR(StrandLength(r), 0.4, 1e-6);
  EXPECT_THROW(ResampleStrand(s, 1), InvalidArgument);
}

TEST(Growth, OptionsAreChecked) {
  GrowthOptions o;
  o.integrator = 3;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = {};
  o.min_length = 2;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = {};
  o.max_root_density = 0.5;
  EXPECT_THROW(o.Check(), InvalidArgument);
  FieldOptions f;
  f.smoothing_iterations = -1;
  EXPECT_THROW(f.Check(), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
