// Photo → 3D strand hair: the main job of hairgan (paper §6, DESIGN.md §1).
//
//   photo ──photo/ PhotoToMaps──► aligned photo (S × S model-space image), hair mask,
//          maps X [4, S, S], head rotation r (the bust is turned by it)
//   X ──net/ generator (FastGeneratorForward)──► Y [3, D, H, W], in the frame of the turned bust
//   Y, X, turned bust ──synth/ SynthesizeHair (image-orientation warp + deformation)──► strands
//          (model space, metres, y up, root first)
//   ──WriteReconstruction──► the output folder (see WriteReconstruction)
//
// The network was trained on hair and bust turned together (dataset/pose.h), so its output lives
// in the frame of the turned bust; strands are grown from that bust's scalp and stay in that frame
// (they match the photo when rendered with the fixed camera of DESIGN.md §2).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"
#include "hairgan/dataset/pose.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/eval/hair_defects.h"
#include "hairgan/eval/image_metrics.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/model_file.h"
#include "hairgan/photo/photo_to_maps.h"
#include "hairgan/synth/synthesize.h"

namespace hairgan {

struct ReconstructOptions {
  // Photo → X. Its preset is replaced by the generator's preset.
  PhotoOptions photo;
  // Volume → strands.
  SynthesisOptions synthesis;
  // Generator model file; "" = DefaultModelPath().
  std::string model_path;
  // How the generator runs (net/inference.h; e.g. bfloat16).
  net::FastForwardOptions forward;
  // Throws InvalidArgument naming the field.
  void Check() const;
};

// Wall-clock seconds of one stage, in the order the stages ran.
struct StageTime {
  std::string stage;
  double seconds = 0;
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
  std::vector<StageTime> timings;
};

// Where the shipped default model models/hairgan-cpu.pt is looked for, first existing wins: the
// search order of core/shipped_files.h ($HAIRGAN_MODEL; models/ above the executable's folder,
// build/hairgan → models/; the source tree's; the install prefix's share/hairgan/). Returns the
// first candidate when none exists (so the error names it).
std::string DefaultModelPath();
std::vector<std::string> DefaultModelCandidates();

// The generator of `path`; throws InvalidArgument "model file not found: PATH" when it is missing
// (the message tells how to pass --model), else LoadGenerator's errors.
net::LoadedGenerator LoadModelForReconstruction(const std::string& path);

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

// The synthesis step of both: r->volume, r->photo.x and r->photo.posed_bust → r->hair, r->growth,
// r->deform and a "synthesis" timing. `volume_name` names the volume in error messages.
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

// The maps of a training sample as a PhotoResult (for measuring the pipeline on synthetic data):
// X as stored, the mask and directions decoded from it (orient/direction.h DecodeMaps), the bust
// turned by the sample's pose (dataset/pose.h PoseBust), the aligned image = X's direction colours.
PhotoResult PhotoResultFromSample(const Maps& x, const Eigen::Vector3d& rotation_deg,
                                  const Bust& bust);

struct OutputOptions {
  // Strand formats written as hair.<ext>: any of WritableStrandExtensions().
  std::vector<std::string> strand_formats = {".data", ".hair", ".usda", ".ply"};
  int preview_size = 512;  // pixels per view of views.png, 64 .. 2048
  bool write_vdb = true;   // volume.vdb too (only in builds with OpenVDB)
  // bust.obj: the mesh of the turned bust the strands were grown on (model space, metres, y up),
  // so a DCC tool shows the hair on its head (scripts/blender_import_hair.py --bust).
  bool write_bust = true;
  void Check() const;
};

// Where scripts/blender_import_hair.py is looked for, first existing wins: the search order of
// core/shipped_files.h without an environment variable (scripts/ above the executable's folder,
// build/hairgan → scripts/; the source tree's; the install prefix's). "" when none exists.
std::string BlenderImportScriptPath();

// The command line that opens a reconstruction written by WriteReconstruction into `output_dir`
// in Blender: `blender --python SCRIPT -- OUTPUT_DIR/hair.data --bust OUTPUT_DIR/bust.obj` (the
// .hair file when no .data is written; no --bust without bust.obj), paths quoted for a POSIX shell
// where needed. "" when `script` is empty or neither a .data nor a .hair file is written.
std::string BlenderCommand(const OutputOptions& options, const std::string& output_dir,
                           const std::string& script);

// Writes the folder `output_dir`: new, empty, or an earlier reconstruction (with report.json),
// which is replaced as a whole; any other existing folder is refused (InvalidArgument). Contents:
//   hair.data / .hair / .usda / .ply   strands (model space, metres, root first)
//   bust.obj      the turned bust's mesh, the head the strands sit on (OutputOptions::write_bust)
//   volume.npy [3, D, H, W] float32 (+ volume.vdb)     x.npy [4, S, S] uint8 (maps × 255)
//   aligned.png   the photo warped into the S × S model-space image
//   mask.png      the hair mask (white = hair), editable and usable as --mask
//   person.png    the person matte that bounds the automatic mask (PhotoResult::person, white =
//                 person), when it was computed
//   orientation.png, confidence.png, depth.png         the maps X as pictures
//   overlay.png   [aligned photo | PhotoOverlay: mask tinted, directions, detected (green) and bust
//                 (red) landmarks]
//   views.png     front, left, back and right renders of the result on the turned bust, the
//                 strands in the photo's hair colour (as viewer.html); front and back are
//                 metrics.front_view / back_view when they are preview_size pixels wide
//   viewer.html   interactive 3D page (viewer/viewer.h): strands, turned bust, aligned.png as the
//                 backdrop, hair in the photo's hair colour (MedianMaskedColor of the aligned
//                 photo inside the mask, also in report.json as hair_color_srgb; none: the
//                 viewer's default brown)
//   report.json   photo, model, face count, alignment, timings, metrics, strand statistics,
//                 "warnings" (PhotoResult::warnings: doubts about the mask; [] when none)
// Everything is written to a temporary sibling folder first and renamed into place only when
// complete: on an error `output_dir` is left as it was and no temporary folder remains. Returns the
// paths written (in `output_dir`).
std::vector<std::string> WriteReconstruction(const OutputOptions& options,
                                             const Reconstruction& reconstruction,
                                             const ReconstructionMetrics& metrics,
                                             const std::string& output_dir,
                                             std::vector<StageTime>* timings = nullptr);

}  // namespace hairgan
