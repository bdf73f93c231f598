// Poses are core/pose.h (Pose, PoseOptions, RandomPose, ApplyPose) and bust/pose_bust.h
// (PoseBust); this header includes both. Include those directly.
#pragma once

#include "hairgan/bust/pose_bust.h"
#include "hairgan/core/pose.h"
