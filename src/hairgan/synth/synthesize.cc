#include "hairgan/synth/synthesize.h"

#include <cmath>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/core/threads.h"
#include "hairgan/synth/front_view.h"

namespace hairgan {
namespace {

// Blends the image orientation map into the field voxels just behind the front surface.
void WarpFieldWithImageMap(const ImageWarpOptions& options, const Maps& maps,
                           const RoughShape& shape, GrowthField* field) {
  const VoxelGrid& grid = shape.grid();
  const int layers = std::max(1, static_cast<int>(std::lround(options.depth / grid.step())));
  const int px_per_voxel = std::max(1, maps.width / grid.width());
  ParallelFor(0, int64_t{grid.height()} * grid.width(), [&](int64_t column) {
    const int h = int(column / grid.width()), w = int(column % grid.width());
    // Image direction of the voxel column: the mean of its pixels.
    Eigen::Vector2d dir;
    double confidence = 0;
    if (!synth_internal::MeanMapDirection(maps, w * px_per_voxel, h * px_per_voxel,
                                          (w + 1) * px_per_voxel, (h + 1) * px_per_voxel,
                                          options.min_confidence, 0, &dir, &confidence))
      return;
    confidence = std::min(1.0, confidence);
    const double a = options.strength * confidence;
    int front = -1;
    for (int d = 0; d < grid.depth(); ++d)
      if (shape.Occupied(d, h, w)) {
        front = d;
        break;
      }
    if (front < 0) return;
    for (int d = front; d < std::min(grid.depth(), front + layers); ++d) {
      const Eigen::Vector3f v = field->At(d, h, w);
      if (v.squaredNorm() == 0) continue;
      const double m = std::hypot(v.x(), v.y());
      Eigen::Vector2d img = dir;
      if (img.dot(Eigen::Vector2d(v.x(), v.y())) < 0) img = -img;  // unsigned, like the tracer
      const Eigen::Vector3d target(m * img.x(), m * img.y(), v.z());
      const Eigen::Vector3d blended = (1 - a) * v.cast<double>() + a * target;
      if (blended.norm() > 1e-6) field->Set(d, h, w, blended.normalized().cast<float>());
    }
  });
}

// True when the strand begins in the crown cover's layer: within 2 voxels of its root along its
// first segment, a voxel the cover added (`added`, CoverCrown) and none of `volume`'s own.
bool StartsInAddedLayer(const Strand& strand, const VoxelGrid& grid, const Volume& volume,
                        const std::vector<uint8_t>& added) {
  if (strand.size() < 2) return false;
  const Eigen::Vector3d root = strand[0].cast<double>();
  const Eigen::Vector3d along = (strand[1] - strand[0]).cast<double>().normalized();
  bool in_volume = false, in_added = false;
  for (double t : {0.5, 1.0, 1.5, 2.0}) {
    int d, h, w;
    if (!grid.PointToIndex(root + t * grid.step() * along, &d, &h, &w)) continue;
    in_volume |= volume.Occupied(d, h, w);
    in_added |= added[(static_cast<size_t>(d) * grid.height() + h) * grid.width() + w] != 0;
  }
  return in_added && !in_volume;
}

}  // namespace

void ImageWarpOptions::Check() const {
  CheckArgument(depth >= 0, "image warp: depth must be >= 0 m");
  CheckArgument(strength >= 0 && strength <= 1, "image warp: strength must be in [0, 1]");
  CheckArgument(min_confidence >= 0 && min_confidence <= 1,
                "image warp: min_confidence must be in [0, 1]");
}

void SynthesisOptions::Check() const {
  crown.Check();
  rough_shape.Check();
  field.Check();
  image_warp.Check();
  growth.Check();
  deform.Check();
  fit.Check();
  fill.Check();
  trim.Check();
}

void CheckOrientationVolume(const Volume& volume, const std::string& name) {
  auto shape = [&]() {
    return "[" + std::to_string(volume.channels) + ", " + std::to_string(volume.depth) + ", " +
           std::to_string(volume.height) + ", " + std::to_string(volume.width) + "]";
  };
  CheckArgument(volume.channels == 3,
                name + ": an orientation volume must have shape [3, D, H, W], got " + shape());
  CheckArgument(
      volume.height > 0 && volume.height == volume.width && volume.depth * 4 == volume.height * 3,
      name + ": volume shape " + shape() +
          " is not a voxel grid of the model box (need H = W and D = 3/4 H, e.g. [3, 96, 128, "
          "128])");
  CheckArgument(volume.data.size() == static_cast<size_t>(3 * volume.VoxelCount()),
                name + ": volume data size does not match its shape " + shape());
  int64_t occupied = 0;
  for (size_t i = 0; i < volume.data.size(); ++i)
    CheckArgument(std::isfinite(volume.data[i]),
                  name + ": non-finite value at element " + std::to_string(i) + " of the volume");
  for (int d = 0; d < volume.depth; ++d)
    for (int h = 0; h < volume.height; ++h)
      for (int w = 0; w < volume.width; ++w) occupied += volume.Occupied(d, h, w);
  CheckArgument(
      occupied > 0,
      name +
          ": the volume has no occupied voxel (no vector longer than 0.5): no hair to synthesise");
}

SynthesisResult SynthesizeHair(const SynthesisOptions& options, const Volume& volume,
                               const Bust& bust, const Maps* maps, const std::string& volume_name) {
  options.Check();
  CheckOrientationVolume(volume, volume_name);
  if (maps) {
    CheckArgument(maps->channels >= 3 && maps->width == maps->height && maps->width >= volume.width,
                  "maps: need [>= 3, S, S] with S >= the volume width");
  }
  Stopwatch stopwatch;
  CrownCoverStats crown_stats;
  const bool front_view = maps && maps->channels >= 4;  // mask, directions and bust depth
  std::vector<uint8_t> added;                           // the voxels the crown cover's layer filled
  const Volume covered =
      CoverCrown(options.crown, volume, bust, &crown_stats, front_view ? maps : nullptr, &added);
  RoughShape shape = BuildRoughShape(options.rough_shape, covered);
  const double t_shape = stopwatch.Lap();
  GrowthField field = BuildGrowthField(options.field, covered, shape);
  if (maps && options.image_warp.enabled)
    WarpFieldWithImageMap(options.image_warp, *maps, shape, &field);
  const double t_field = stopwatch.Lap();
  // The hidden back and the seen scalp add roots rather than taking them from the hair the
  // volume holds (growth spreads strand_count roots over the covered scalp): the count grows with
  // the covered scalp, at most twice, so the front keeps its density and its silhouette.
  GrowthOptions growth = options.growth;
  if (crown_stats.back + crown_stats.seen > 0) {
    const double before = std::max<int64_t>(1, crown_stats.covered + crown_stats.enclosed);
    const double factor = std::min(2.0, (before + crown_stats.back + crown_stats.seen) / before);
    growth.strand_count = static_cast<int>(std::min(1e6, std::round(growth.strand_count * factor)));
  }
  GrowthStats stats;
  HairModel hair = GrowStrands(growth, field, shape, bust, &stats);
  DeformStats deform_stats;
  if (maps && options.deform.enabled)
    deform_stats = DeformStrandsToImage(options.deform, *maps, shape, &bust, &hair);
  FitStats fit_stats;
  if (front_view && options.fit.enabled)
    fit_stats = FitStrandsToMask(options.fit, *maps, bust, &hair);
  FillStats fill_stats;
  if (front_view && options.fill.enabled) {
    // The fill traces the photo's orientation where the volume's own hair leaves the mask bare;
    // the strands the crown cover's layer grew (their start in an added voxel) follow the smoothed
    // field and do not count as that cover.
    const VoxelGrid grid(volume.depth, volume.height, volume.width);
    HairModel own;
    for (const Strand& strand : hair.strands)
      if (!StartsInAddedLayer(strand, grid, volume, added)) own.strands.push_back(strand);
    const size_t kept = own.strands.size();
    fill_stats = FillBareMask(options.fill, *maps, bust, &own);
    for (size_t i = kept; i < own.strands.size(); ++i)
      hair.strands.push_back(std::move(own.strands[i]));
  }
  TrimStats trim_stats;
  if (front_view && options.trim.enabled)
    trim_stats = TrimStrandsToMask(options.trim, *maps, &hair);
  SynthesisResult result{std::move(hair), shape,     stats,      crown_stats,
                         deform_stats,    fit_stats, fill_stats, trim_stats};
  result.seconds_shape = t_shape;
  result.seconds_field = t_field;
  result.seconds_growth = stopwatch.Lap();
  return result;
}

}  // namespace hairgan
