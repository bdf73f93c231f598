// The bust-dependent part of the poses (links the bust layer).
#include "hairgan/bust/bust.h"
#include "hairgan/dataset/pose.h"

namespace hairgan {

Bust PoseBust(const Pose& pose, const Bust& bust) {
  return bust.Posed(pose.Rotation() * bust.pose());
}

}  // namespace hairgan
