#include "hairgan/synth/warp_volume.h"

#include "hairgan/bust/cranium_map.h"
#include "hairgan/core/resample_volume.h"

namespace hairgan {

Volume WarpVolumeToCranium(const Volume& volume, const Eigen::Isometry3d& pose,
                           const BustOptions& fitted) {
  if (CraniumMapIsIdentity(fitted)) return volume;
  const Eigen::Isometry3d to_bust = pose.inverse();
  return ResampleVolume(volume, ResampleRule::kSignedLength, [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q0 = CraniumFitUnmap(fitted, to_bust * p);
    Eigen::Matrix3d jacobian;
    CraniumFitMap(fitted, q0, &jacobian);
    return ResampleSource{pose * q0, pose.linear() * jacobian * to_bust.linear()};
  });
}

}  // namespace hairgan
