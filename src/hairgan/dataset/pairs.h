// Training pairs (X, Y) from one hairstyle and one pose (paper §4.2, DESIGN.md §1, §3, §6, §7).
//
//   hair, bust ──pose (about the box centre; mirror)──► posed hair + posed bust
//   posed hair ──render (random colour / light / specular, bust underneath)──► strand image,
//                hair mask, projected growth direction of the front-most strand
//   image ──orient (3–5 iterations, random per sample; the SAME code that runs on photos)──►
//          undirected orientation + confidence
//          ──180° ambiguity resolved against the projected strand direction──► directions
//          ──diffusion of confident directions into the rest of the mask──►
//          ──encoding with the posed bust's depth map──► X [4, S, S]
//   posed hair ──voxelise (posed bust excluded)──► Y [3, D, H, W]
//
// Everything random in a pair is drawn from Rng(seed), so a pair is a pure function of its inputs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/pose.h"
#include "hairgan/core/types.h"
#include "hairgan/dataset/voxelize.h"
#include "hairgan/orient/direction.h"
#include "hairgan/orient/orientation.h"
#include "hairgan/render/render.h"

namespace hairgan {

class Bust;

struct PairOptions {
  std::string preset = "cpu";     // sizes S, D, H, W (core/model_space.h)
  int min_orient_iterations = 3;  // orientation iterations drawn uniformly in [min, max]
  int max_orient_iterations = 5;  // (the paper: "randomly ranges from 3 to 5")
  bool random_look = true;        // random hair colour / light / specular per pair
  RenderOptions render;           // base render options (size is set from the preset)
  OrientOptions orient;           // iterations are set per pair
  DiffuseOptions diffuse;
  VoxelizeOptions voxelize;
  void Check() const;  // throws InvalidArgument naming the field
};

struct TrainingPair {
  Maps x;                     // [4, S, S] in [0, 1], DESIGN.md §3
  Volume y;                   // [3, D, H, W]
  RenderResult render;        // the rendered strand image and its per-pixel maps (for previews)
  std::vector<uint8_t> mask;  // hair mask used for X (render mask > 0.5), [v·S + u]
  int orient_iterations = 0;
};

// The orientation iteration count of the pair with this seed, uniform in [min, max].
int OrientIterations(const PairOptions& options, uint64_t seed);

// The pair of `hair` (unposed, model space) on `bust` (unposed) at `pose`.
TrainingPair MakeTrainingPair(const PairOptions& options, const HairModel& hair, const Bust& bust,
                              const Pose& pose, uint64_t seed);

// A preview of a pair, one RGB row for eyes only: [rendered image | X direction colour-coded
// (orient/direction.h DirectionColorView) | X confidence | X bust depth | Y middle depth slice |
// Y middle column slice (dataset/volume_preview.h colours)].
Image PairPreview(const TrainingPair& pair);

}  // namespace hairgan
