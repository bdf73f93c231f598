// A bust in a pose (core/pose.h): the bust layer's half of the poses.
#pragma once

#include "hairgan/bust/bust.h"
#include "hairgan/core/pose.h"

namespace hairgan {

// The bust moved by the pose's rotation: bust.Posed(pose.Rotation()), which composes the rotation
// after the bust's current pose; the mirror is ignored (the procedural bust is its own mirror
// image; see core/pose.h).
Bust PoseBust(const Pose& pose, const Bust& bust);

}  // namespace hairgan
