#include "hairgan/io/volume_vdb.h"

#include <openvdb/openvdb.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {

namespace {

void InitializeOpenVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// The VDB transform of a grid with voxel edge `step` (header comment).
openvdb::math::Transform::Ptr ModelBoxTransform(double step) {
  openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(step);
  const Eigen::Vector3d o = ModelBox::Origin() + Eigen::Vector3d::Constant(0.5 * step);
  transform->postTranslate(openvdb::Vec3d(o.x(), o.y(), o.z()));
  return transform;
}

}  // namespace

void WriteVolumeVdb(const std::string& path, const Volume& volume) {
  CheckArgument(volume.channels == 3, "WriteVolumeVdb: " + path +
                                          ": volume must have 3 channels, got " +
                                          std::to_string(volume.channels));
  const VoxelGrid grid(volume.depth, volume.height, volume.width);  // checks the shape
  InitializeOpenVdb();
  const int D = volume.depth, H = volume.height, W = volume.width;
  openvdb::Vec3SGrid::Ptr orientation = openvdb::Vec3SGrid::create(openvdb::Vec3s(0, 0, 0));
  openvdb::FloatGrid::Ptr occupancy = openvdb::FloatGrid::create(0.0f);
  const openvdb::math::Transform::Ptr transform = ModelBoxTransform(grid.step());
  orientation->setTransform(transform);
  occupancy->setTransform(transform->copy());
  orientation->setName("orientation");
  occupancy->setName("occupancy");
  orientation->setVectorType(openvdb::VEC_INVARIANT);
  orientation->setGridClass(openvdb::GRID_UNKNOWN);
  occupancy->setGridClass(openvdb::GRID_FOG_VOLUME);
  orientation->insertMeta("description",
                          openvdb::StringMetadata("hairgan unit growth direction (root to tip), "
                                                  "model space, metres, y up"));
  auto orientation_access = orientation->getAccessor();
  auto occupancy_access = occupancy->getAccessor();
  for (int d = 0; d < D; ++d) {
    for (int h = 0; h < H; ++h) {
      for (int w = 0; w < W; ++w) {
        if (!volume.Occupied(d, h, w)) continue;
        const Eigen::Vector3f v = volume.Vector(d, h, w);
        const openvdb::Coord ijk(w, H - 1 - h, D - 1 - d);
        orientation_access.setValue(ijk, openvdb::Vec3s(v.x(), v.y(), v.z()));
        occupancy_access.setValue(ijk, 1.0f);
      }
    }
  }
  openvdb::GridPtrVec grids{orientation, occupancy};
  // Atomic write: a temporary file in the destination folder, renamed into place.
  const std::filesystem::path target(path);
  std::random_device random;
  const std::filesystem::path temp =
      target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(random()));
  try {
    openvdb::io::File file(temp.string());
    file.write(grids);
    file.close();
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw IoError(path + ": cannot write VDB file: " + e.what());
  }
  std::error_code error;
  std::filesystem::rename(temp, target, error);
  if (error) {
    std::filesystem::remove(temp, error);
    throw IoError(path + ": cannot write VDB file: rename failed");
  }
}

Volume ReadVolumeVdb(const std::string& path) {
  InitializeOpenVdb();
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw IoError(path + ": cannot open VDB file");
  }
  openvdb::GridBase::Ptr base;
  try {
    openvdb::io::File file(path);
    file.open();
    if (!file.hasGrid("orientation")) {
      throw FormatError(path, -1, "no grid named \"orientation\"");
    }
    base = file.readGrid("orientation");
    file.close();
  } catch (const openvdb::Exception& e) {
    throw FormatError(path, -1, std::string("not a readable VDB file: ") + e.what());
  }
  openvdb::Vec3SGrid::Ptr orientation = openvdb::gridPtrCast<openvdb::Vec3SGrid>(base);
  if (!orientation) {
    throw FormatError(path, -1, "grid \"orientation\" is " + base->valueType() + ", not vec3s");
  }
  const openvdb::math::Transform& transform = orientation->transform();
  if (!transform.isLinear() || !transform.hasUniformScale()) {
    throw FormatError(path, -1, "grid \"orientation\" does not have a uniform linear transform");
  }
  const double step = transform.voxelSize()[0];
  const int H = static_cast<int>(std::lround(ModelBox::Size().y() / step));
  const int W = static_cast<int>(std::lround(ModelBox::Size().x() / step));
  const int D = static_cast<int>(std::lround(ModelBox::Size().z() / step));
  if (H < 1 || H != W || 4 * D != 3 * H ||
      std::abs(H * step - ModelBox::Size().y()) > 1e-3 * step) {
    throw FormatError(
        path, -1,
        "voxel size " + std::to_string(step) + " m does not cut the model box into a hairgan grid");
  }
  const VoxelGrid grid(D, H, W);
  Volume volume(3, D, H, W);
  for (auto it = orientation->cbeginValueOn(); it; ++it) {
    openvdb::CoordBBox box;
    it.getBoundingBox(box);
    for (auto ijk = box.begin(); ijk; ++ijk) {
      const openvdb::Vec3d world = transform.indexToWorld(*ijk);
      const Eigen::Vector3d c = grid.PointToVoxel({world.x(), world.y(), world.z()});
      // Voxel centres sit at +0.5 in continuous voxel coordinates.
      const Eigen::Vector3d index = c - Eigen::Vector3d::Constant(0.5);
      const Eigen::Vector3d rounded = index.array().round();
      if ((index - rounded).cwiseAbs().maxCoeff() > 1e-3) {
        throw FormatError(path, -1,
                          "grid \"orientation\" is not aligned with the model-box voxels");
      }
      const int w = static_cast<int>(rounded.x()), h = static_cast<int>(rounded.y()),
                d = static_cast<int>(rounded.z());
      if (w < 0 || h < 0 || d < 0 || w >= W || h >= H || d >= D) {
        throw FormatError(path, -1,
                          "grid \"orientation\" has an active voxel outside the model box");
      }
      const openvdb::Vec3s v = *it;
      volume.at(0, d, h, w) = v.x();
      volume.at(1, d, h, w) = v.y();
      volume.at(2, d, h, w) = v.z();
    }
  }
  return volume;
}

}  // namespace hairgan
