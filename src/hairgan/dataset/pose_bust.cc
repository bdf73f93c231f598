// The bust-dependent part of the poses (links the bust layer).
#include "hairgan/bust/bust.h"
#include "hairgan/dataset/pose.h"

namespace hairgan {

// Bust::Posed composes the given transform after the bust's current pose.
Bust PoseBust(const Pose& pose, const Bust& bust) { return bust.Posed(pose.Rotation()); }

}  // namespace hairgan
