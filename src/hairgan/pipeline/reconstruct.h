// Photo → 3D strand hair: the main job of hairgan (paper §6, DESIGN.md §1).
//
//   photo ──photo/ PhotoToMaps──► aligned photo (S × S model-space image), hair mask,
//          maps X [4, S, S], head rotation r (the bust is turned by it)
//   X ──net/ generator (FastGeneratorForward)──► Y [3, D, H, W], in the frame of the turned bust
//   Y, X, turned bust ──synth/ SynthesizeHair (image-orientation warp + deformation)──► strands
//          (model space, metres, y up, root first)
//   ──WriteReconstruction──► the output folder (pipeline/reconstruction_output.h)
//
// The generator is found and loaded by pipeline/model_lookup.h.
//
// The network was trained on hair and bust turned together (core/pose.h), so its output lives
// in the frame of the turned bust; strands are grown from that bust's scalp and stay in that frame
// (they match the photo when rendered with the fixed camera of DESIGN.md §2).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/core/types.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/eval/hair_defects.h"
#include "hairgan/eval/image_metrics.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/model_file.h"
#include "hairgan/photo/photo_to_maps.h"
#include "hairgan/pipeline/model_lookup.h"
#include "hairgan/render/render.h"
#include "hairgan/synth/synthesize.h"

namespace hairgan {

struct ReconstructOptions {
  // Photo → X. Its preset is replaced by the generator's preset.
  PhotoOptions photo;
  // Volume → strands.
  SynthesisOptions synthesis;
  // Generator model file; "" = DefaultModelPath() (model_lookup.h).
  std::string model_path;
  // How the generator runs (net/inference.h; e.g. bfloat16).
  net::FastForwardOptions forward;
  // Throws InvalidArgument naming the field.
  void Check() const;
};

struct Reconstruction {
  explicit Reconstruction(PhotoResult photo_result) : photo(std::move(photo_result)) {}

  std::string photo_path;
  std::string model_path;
  Preset preset;
  PhotoResult photo;   // aligned photo, mask, X, alignment, face, turned bust (posed_bust)
  Volume volume;       // Y [3, D, H, W], turned-bust frame
  HairModel hair;      // the strands: model space (turned-bust frame), metres, root first
  GrowthStats growth;  // synthesis statistics
  DeformStats deform;
  CrownCoverStats scalp_cover;  // the crown and the hidden back covered (synth/crown_cover.h)
  std::vector<StageTime> timings;
};

// The photo options for a generator: `options` with the generator's preset and the orientation
// recipe of its training data (meta "orient", dataset/orient_recipe.h OrientRecipe; absent = the
// authors' method): quadrature and mask fill as recorded, iterations clamped into the recipe's
// [min, max]. Throws FormatError naming `model_path` for a malformed recipe.
PhotoOptions PhotoOptionsForModel(const PhotoOptions& options,
                                  const net::LoadedGenerator& generator,
                                  const std::string& model_path);

// The whole job. Throws the photo layer's errors (no face, unreadable image, …), the model's and
// the synthesis' (InvalidArgument when the network predicts no hair).
Reconstruction Reconstruct(const ReconstructOptions& options, const std::string& photo_path,
                           const Bust& bust);

// Generator + synthesis on maps already computed (`photo` from PhotoToMaps or built by a caller),
// with a loaded generator. `timings` of `photo` are copied first.
Reconstruction ReconstructFromMaps(const ReconstructOptions& options, PhotoResult photo,
                                   const net::LoadedGenerator& generator);

// Synthesis only, on a given volume Y (e.g. a sample's ground truth, to measure the synthesis apart
// from the network): `volume` must be a voxel grid of `preset`.
Reconstruction ReconstructFromVolume(const ReconstructOptions& options, PhotoResult photo,
                                     Volume volume, const Preset& preset);

// The synthesis step of both: r->volume, r->photo.SynthesisMaps() and r->photo.posed_bust →
// r->hair, r->growth, r->deform, r->scalp_cover and a "synthesis" timing. `volume_name` names the
// volume in error messages.
void SynthesizeReconstruction(const ReconstructOptions& options, const std::string& volume_name,
                              Reconstruction* r);

// The reconstruction rendered at S with the camera of DESIGN.md §2 (front view; the turned bust
// hides the hair behind it, as the head does in the photo), compared with the photo's mask and
// directions (eval/image_metrics.h); plus the share of strand points inside the turned bust (must
// be 0); plus the defects of eval/hair_defects.h: the largest bare-scalp hole inside the hair in
// the front view above the brows and in the back view and the strands standing up from the upper
// head (roots above the head centre, rise > 2 cm).
struct ReconstructionMetrics {
  ImageMetrics image;
  double points_inside_bust = 0;  // share of strand points deeper than 0.1 mm inside
  ScalpHoles scalp_holes_front, scalp_holes_back;  // pixels at S
  StandingStrands standing;
  // The front and back renders measured (S × S RGB, the turned bust drawn, the strands in the
  // photo's hair colour, as views.png draws them): WriteReconstruction puts them into views.png
  // instead of rendering them again when its preview size is S.
  Image front_view, back_view;
};
ReconstructionMetrics MeasureReconstruction(const Reconstruction& reconstruction);

// The photo's hair colour: the median (MedianMaskedColor) of the aligned image over the mask's
// pixels that lie inside the photo (the mask continued past the photo's edge is black there);
// none when there are none.
std::optional<Eigen::Vector3f> PhotoHairColor(const PhotoResult& photo);

// How views.png and the metrics' front and back renders are drawn: `size` pixels, the turned bust
// drawn, the strands in the photo's hair colour (PhotoHairColor; RenderOptions' brown without).
RenderOptions PreviewRenderOptions(const Reconstruction& reconstruction, int size);

// The maps of a training sample as a PhotoResult (for measuring the pipeline on synthetic data):
// X as stored, the mask and directions decoded from it (orient/direction.h DecodeMaps), the bust
// turned by the sample's pose (bust/pose_bust.h PoseBust), the aligned image = X's direction
// colours.
PhotoResult PhotoResultFromSample(const Maps& x, const Eigen::Vector3d& rotation_deg,
                                  const Bust& bust);

}  // namespace hairgan
