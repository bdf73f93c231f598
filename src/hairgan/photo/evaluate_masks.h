// The automatic hair mask measured against reference masks (`hairgan evaluate-masks`; the
// development set of real portraits, tests/data/hair_masks/README.md).
//
// For each photo: PhotoToMaps (photo_to_maps.h) makes the mask in the aligned S × S model-space
// image; MaskToPhoto brings it back into the photo's pixels through the alignment's inverse warp,
// so the comparison is in photo pixels and hair outside the aligned window counts as missed; the
// reference is either a hand-drawn polygon file (eval/reference_mask.h) or a photo-sized PNG
// (grey or colour, > 127 on the luminance = hair). Photo and reference are matched by file stem:
// photos_dir/NAME.{jpg,jpeg,png,bmp,tif,tiff,webp} ↔ masks_dir/NAME.json, else masks_dir/NAME.png.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/eval/image_metrics.h"
#include "hairgan/photo/align.h"
#include "hairgan/photo/photo_to_maps.h"

namespace hairgan {

struct EvaluateMasksOptions {
  // The chain that makes the mask (preset = S, face, alignment, mask options). mask_path must be
  // empty and landmarks empty: the automatic mask of the detected face is what is measured.
  PhotoOptions photo;
  // When set, EvaluateMask writes OVERLAY_DIR/NAME.png: the photo with the agreed hair tinted
  // green, the predicted-only hair red and the missed hair blue (a folder it creates).
  std::string overlay_dir;

  void Check() const;  // throws InvalidArgument naming the field
};

struct MaskEvaluation {
  std::string photo_path, reference_path;
  int width = 0, height = 0;  // the photo's size (after its EXIF orientation)
  // false when no usable face was found (FaceNotFound, or a photo or face too small for the
  // detector): `error` says why and the metrics are left at 0.
  bool evaluated = false;
  std::string error;
  MaskMetrics metrics;      // predicted vs reference, photo pixels
  double seconds = 0;       // PhotoToMaps, the whole photo chain (the face model loaded already)
  double mask_seconds = 0;  // its "mask" stage alone
  int face_count = 0;       // faces the detector found
  std::vector<std::string> warnings;  // PhotoResult::warnings (doubts about the mask)
  double matte_seconds = 0;           // its "matte" stage alone (the person matte)
};

struct MaskEvaluationSummary {
  std::vector<MaskEvaluation> photos;  // in file-name order
  int evaluated = 0;                   // photos with metrics
  // Over the evaluated photos (0 when there are none).
  double mean_iou = 0, mean_precision = 0, mean_recall = 0, min_iou = 0;
  double mean_seconds = 0, mean_mask_seconds = 0;
  // Photos in photos_dir that have no reference (skipped), file names.
  std::vector<std::string> without_reference;
};

// The S × S model-space mask (mask[v·S + u], non-zero = set; S = size, alignment of any size) in
// the photo's pixels: photo pixel (u, v) samples the mask bilinearly at PhotoToModel(u + ½, v + ½)
// (the mask as 0 / 1, 0 outside the S × S image) and is set when the sample is ≥ ½. width·height
// bytes, 1 = set. Throws InvalidArgument for a mask that is not size² bytes.
std::vector<uint8_t> MaskToPhoto(const std::vector<uint8_t>& mask, int size,
                                 const Alignment& alignment, int width, int height);

// The reference for a photo of width × height: a .json polygon file or a PNG (by extension).
// Throws IoError / FormatError naming the file, InvalidArgument naming the file and both sizes
// when its size is not the photo's.
std::vector<uint8_t> ReadReferenceForPhoto(const std::string& reference_path, int width,
                                           int height);

// One photo against one reference. OpenCV's global random generator is seeded with 0 first, so the
// result does not depend on what ran before (today's GrabCut mask draws from it: between seeds its
// IoU moves by up to 0.2 on some photos of the development set). Throws ReadPhoto's and
// ReadReferenceForPhoto's errors; a photo without a usable face gives evaluated = false (not an
// error).
MaskEvaluation EvaluateMask(const EvaluateMasksOptions& options, const std::string& photo_path,
                            const std::string& reference_path, const Bust& bust);

// Means and minimum over the evaluated entries of `photos`.
MaskEvaluationSummary SummarizeMaskEvaluations(std::vector<MaskEvaluation> photos);

// Every photo of photos_dir that has a reference in masks_dir (header comment), in file-name
// order, with the procedural bust. Throws IoError when a folder cannot be listed,
// InvalidArgument "no photo in DIR has a reference in MASKS ..." when there is no pair, and
// EvaluateMask's errors.
MaskEvaluationSummary EvaluateMasks(const EvaluateMasksOptions& options,
                                    const std::string& photos_dir, const std::string& masks_dir);

}  // namespace hairgan
