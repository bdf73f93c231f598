#include "hairgan/bust/pose_bust.h"

namespace hairgan {

Bust PoseBust(const Pose& pose, const Bust& bust) { return bust.Posed(pose.Rotation()); }

}  // namespace hairgan
