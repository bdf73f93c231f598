#include "hairgan/core/model_space.h"

#include <cmath>

#include "hairgan/core/errors.h"

namespace hairgan {

bool ModelBox::Contains(const Eigen::Vector3d& p) {
  const Eigen::Vector3d lo = Origin(), hi = Max();
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

int Preset::Channels(int paper_channels) const {
  const int c =
      static_cast<int>(std::lround(static_cast<double>(paper_channels) / channel_divisor));
  return c < 1 ? 1 : c;
}

namespace {
const std::vector<Preset>& AllPresets() {
  static const std::vector<Preset> presets = {
      {"paper", 1024, 96, 128, 128, ModelBox::kPaperStep, 1},
      {"cpu", 512, 48, 64, 64, ModelBox::kPaperStep * 2, 4},
      {"tiny", 128, 12, 16, 16, ModelBox::kPaperStep * 8, 16},
  };
  return presets;
}
}  // namespace

const Preset& GetPreset(const std::string& name) {
  for (const Preset& p : AllPresets()) {
    if (p.name == name) return p;
  }
  throw InvalidArgument("unknown preset '" + name + "' (known: paper, cpu, tiny)");
}

std::vector<std::string> PresetNames() {
  std::vector<std::string> names;
  for (const Preset& p : AllPresets()) names.push_back(p.name);
  return names;
}

VoxelGrid::VoxelGrid(const Preset& preset) : VoxelGrid(preset.depth, preset.height, preset.width) {}

VoxelGrid::VoxelGrid(int depth, int height, int width)
    : depth_(depth), height_(height), width_(width) {
  CheckArgument(depth > 0 && height > 0 && width > 0, "voxel grid sizes must be positive");
  CheckArgument(height == width, "voxel grid must be square in rows and columns (H == W)");
  CheckArgument(depth * 4 == height * 3,
                "voxel grid depth must be 3/4 of its height (D:H = 96:128)");
  step_ = ModelBox::kPaperStep * ModelBox::kPaperRows / height;
}

Eigen::Vector3d VoxelGrid::PointToVoxel(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d o = ModelBox::Origin();
  return {(p.x() - o.x()) / step_, height_ - (p.y() - o.y()) / step_,
          depth_ - (p.z() - o.z()) / step_};
}

Eigen::Vector3d VoxelGrid::VoxelToPoint(const Eigen::Vector3d& c) const {
  const Eigen::Vector3d o = ModelBox::Origin();
  return {o.x() + c.x() * step_, o.y() + (height_ - c.y()) * step_,
          o.z() + (depth_ - c.z()) * step_};
}

Eigen::Vector3d VoxelGrid::VoxelCenter(int d, int h, int w) const {
  return VoxelToPoint({w + 0.5, h + 0.5, d + 0.5});
}

bool VoxelGrid::PointToIndex(const Eigen::Vector3d& p, int* d, int* h, int* w) const {
  const Eigen::Vector3d c = PointToVoxel(p);
  const double fc = std::floor(c.x()), fr = std::floor(c.y()), fd = std::floor(c.z());
  if (fc < 0 || fr < 0 || fd < 0 || fc >= width_ || fr >= height_ || fd >= depth_) return false;
  *w = static_cast<int>(fc);
  *h = static_cast<int>(fr);
  *d = static_cast<int>(fd);
  return true;
}

ImageCamera::ImageCamera(int size) : size_(size) {
  CheckArgument(size > 0, "image size must be positive, got " + std::to_string(size));
  pixel_size_ = ModelBox::Size().x() / size;
}

Eigen::Vector2d ImageCamera::PointToPixel(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d o = ModelBox::Origin();
  return {(p.x() - o.x()) / pixel_size_, (ModelBox::Max().y() - p.y()) / pixel_size_};
}

Eigen::Vector2d ImageCamera::PixelToPoint(const Eigen::Vector2d& uv) const {
  const Eigen::Vector3d o = ModelBox::Origin();
  return {o.x() + uv.x() * pixel_size_, ModelBox::Max().y() - uv.y() * pixel_size_};
}

}  // namespace hairgan
