// The output folder of `hairgan reconstruct`: what WriteReconstruction writes, and the command
// line that opens it in Blender.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hairgan/pipeline/reconstruct.h"

namespace hairgan {

// The metrics as report.json's "metrics" object (and evaluate-reconstruction's per sample):
// {"silhouette_iou", "silhouette_precision", "silhouette_recall",
//  "orientation_error_undirected_deg", "orientation_error_directed_deg", "points_inside_bust",
//  "scalp_hole_front_px", "scalp_hole_back_px", "standing_strands", "upper_head_strands"}.
nlohmann::json MetricsJson(const ReconstructionMetrics& metrics);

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
