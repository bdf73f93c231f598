// Photo → network input X (paper §6.1, DESIGN.md §1, §3, §7).
//
//   photo file ──ReadPhoto (EXIF orientation, RGB)──► photo
//   photo ──DetectFace (dlib: largest face, 68 landmarks)──► landmarks
//   landmarks ──AlignToBust──► s, t (for the image) and the head rotation r (for the bust)
//   photo ──WarpToModelSpace(s, t)──► aligned S × S image (the model-space camera of the box)
//   bust ──PoseBust(r) (bust/pose_bust.h: turned about the box centre)──► posed bust ──► depth
//   photo, landmarks ──ComputeFaceMatte (MediaPipe selfie model on a selfie-framed square around
//     the face, or the whole photo)──∩ NearestFaceRegion (other faces found: a group photo, a
//     collage)──WarpToModelSpace──► person matte
//   aligned image, person matte ──EstimateHairMask (hair_mask.h) or mask_path──► mask
//   aligned image, mask ──EstimateOrientation──ResolveAmbiguity(growth prior)──DiffuseDirections──
//     EncodeMaps(depth)──► X [4, S, S]
//   person matte (or mask), posed bust ──FitCranium (cranium_fit.h; the procedural bust only)──►
//     posed bust with a narrower or moved cranium, SynthesisMaps() (X with its depth) for synthesis
// The orientation chain and its options are those of the training pairs (dataset/pairs.cc), so
// photo X and training X are computed alike; only the ambiguity reference differs (the strand
// directions there, the growth prior here). The training pairs draw 3 to 5 orientation
// iterations per sample; photos use `orient.iterations` (default 3, inside that range).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/core/types.h"
#include "hairgan/orient/direction.h"
#include "hairgan/orient/orientation.h"
#include "hairgan/photo/align.h"
#include "hairgan/photo/cranium_fit.h"
#include "hairgan/photo/face.h"
#include "hairgan/photo/growth_prior.h"
#include "hairgan/photo/hair_mask.h"
#include "hairgan/photo/person_matte.h"
#include "hairgan/photo/user_mask.h"

namespace hairgan {

struct PhotoOptions {
  std::string preset = "cpu";  // S = the preset's image size (core/model_space.h)
  FaceOptions face;
  AlignOptions align;
  HairMaskOptions mask;
  // The automatic mask is bounded by the learned person matte (person_matte.h) when the build has
  // it (PersonMatteBuilt()) and this is true; else the mask is the landmark + bust GrabCut alone
  // (hair_mask.h), with a warning saying so when the build lacks the matte.
  bool person_matte = true;
  PersonMatteOptions matte;
  // A user hair mask PNG (> 127 = hair) replacing the automatic one; "" = automatic.
  std::string mask_path;
  // Its space (photo/user_mask.h): the photo's pixels (warped like the photo) or the aligned
  // S × S image; kAuto = the file's own mark, else the photo's size, else S × S.
  MaskSpace mask_space = MaskSpace::kAuto;
  // The 68 landmarks (dlib order, photo pixels) when the caller has them (e.g. a rendered portrait
  // in tests, or landmarks fixed by hand): face detection is skipped and face_count is 1. Empty =
  // detect.
  std::vector<Eigen::Vector2d> landmarks;
  OrientOptions orient;
  DiffuseOptions diffuse;
  GrowthPriorOptions prior;
  // The procedural bust's cranium narrowed to the head's width in the photo (cranium_fit.h); a
  // bust from a file is used as given.
  CraniumFitOptions cranium;

  void Check() const;  // throws InvalidArgument naming the field
};

struct PhotoResult {
  explicit PhotoResult(const Bust& bust) : posed_bust(bust) {}

  Image aligned;                  // S × S RGB in [0, 1], model-space camera
  std::vector<uint8_t> coverage;  // S·S, 1 where the aligned image lies inside the photo
  std::vector<uint8_t> mask;      // S·S hair mask [v·S + u], 1 = hair
  bool mask_from_file = false;    // mask_path was used
  HairMaskSeeds mask_seeds;       // GrabCut seeds (empty when mask_from_file)
  // The space the mask file was read in (kAuto when not from file).
  MaskSpace mask_space = MaskSpace::kAuto;
  // S × S, 1 channel: the person matte, 0 where another face found is nearer (NearestFaceRegion),
  // warped like the photo (0 outside it); empty when not
  // computed (mask_from_file, person_matte false, or a build without it).
  Image person;
  // Doubts about the automatic mask (hair touching the edge, headwear suspected, an unusual hair
  // area, no person matte), for the user: printed and written to report.json; not errors.
  std::vector<std::string> warnings;
  Maps x;                                          // [4, S, S], DESIGN.md §3
  FaceDetection face;                              // in photo pixels
  std::vector<Eigen::Vector2d> aligned_landmarks;  // the 68 landmarks in model-image pixels at S
  Alignment alignment;                             // at size S
  // The bust after the head rotation, its cranium fitted to the photo (`cranium`): what the hair is
  // grown on and shown with.
  Bust posed_bust;
  CraniumFit cranium;  // scale 1, shift 0: the bust as given
  // S·S depth map of the posed bust as given, before the cranium fit (= X channel 3: the network
  // sees the bust it was trained with).
  std::vector<float> bust_depth;
  // X with channel 3 the fitted bust's depth map, for the synthesis (its trim tells the hair seen
  // from the hair hidden by the bust the hair is grown on); empty when the cranium is as given.
  Maps fitted_x;
  const Maps& SynthesisMaps() const { return fitted_x.data.empty() ? x : fitted_x; }
  DirectionField directions;  // directed, diffused (what X channels 0–2 encode)
  int photo_width = 0, photo_height = 0;
  // Seconds per stage, in pipeline order: read, models (the one-off dlib and person-matte model
  // loads, 0 once cached in the process), detect, align, warp, matte (the person matte of the
  // photo and its warp; 0 when not computed), depth, mask, orient,
  // prior (growth prior field), directions (ambiguity + diffusion), encode, cranium (the fit and
  // the fitted bust).
  std::vector<StageTime> timings;
};

// Whether this build has the person matte (it needs libtorch's net layer).
bool PersonMatteBuilt();

// The chain of the header comment. `bust` is the unposed bust (Bust::Procedural() or an OBJ).
// Errors: ReadPhoto's (IoError / FormatError naming the file), DetectFace's (FaceNotFound "no face
// found in PHOTO", InvalidArgument for a too small photo or face, with sizes), ReadUserMask's
// (wrong size: InvalidArgument naming the file and the sizes), InvalidArgument for options.
PhotoResult PhotoToMaps(const PhotoOptions& options, const std::string& photo_path,
                        const Bust& bust);

// For eyes: the aligned image with the hair mask tinted, the directions (DirectionColorView)
// blended into the mask, the detected landmarks (green) and the bust's projected landmarks (red)
// drawn; S × S RGB.
Image PhotoOverlay(const PhotoResult& result);

}  // namespace hairgan
