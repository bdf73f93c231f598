// Face detection and the 68 facial landmarks of a photo (paper §6.1; dlib).
//
// Detector: dlib's frontal face detector (HOG + linear SVM, finds faces of about 80 × 80 pixels
// and larger, frontal to about ±30° of yaw). Landmarks: dlib's shape predictor (an ensemble of
// regression trees, Kazemi & Sullivan 2014) with the 68-point model that Debian ships in
// libdlib-data, in dlib's 68-point order: jaw 0–16, brows 17–26, nose 27–35, eyes 36–47 (right eye
// of the person 36–41 = left in the picture), mouth 48–67. The model file is loaded once per
// process and path (cached; loading the 100 MB file takes about a second).
//
// Coordinates: photo pixels, continuous, pixel (u, v)'s centre at (u + 0.5, v + 0.5) (the model-
// space convention of core/model_space.h; dlib's integer positions are shifted by +0.5).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/types.h"

namespace hairgan {

// No face was found in a photo (or none large enough).
class FaceNotFound : public Error {
 public:
  explicit FaceNotFound(const std::string& message) : Error(message) {}
};

struct FaceOptions {
  // dlib 68-landmark shape predictor model (Debian: libdlib-data).
  std::string predictor_path = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  // The detector runs on a copy of the photo scaled down so that its longer side is at most this
  // many pixels (speed; faces stay far above the detector's 80 px minimum); landmarks are then
  // fitted on the full-resolution photo. Pixels, ≥ 128.
  int detection_max_side = 1024;
  // dlib pyramid up-sampling steps before detection (0 .. 2): each doubles the detection image and
  // finds faces half as large, at 4× the time.
  int upsample = 0;
  // A photo whose width or height is under this is refused (InvalidArgument); pixels, ≥ 32.
  int min_image_side = 128;
  // The largest face's box must be at least this wide (photo pixels), else InvalidArgument with
  // its size; ≥ 16. (Below that the landmarks are too coarse for the alignment and the hair too
  // coarse for the Gabor filters.) Faces under the detector's 80 px are found by detecting again
  // on the photo doubled (beyond `upsample`, up to 2 doublings in all, while a doubling reaches
  // faces of min_face_side), and their landmarks are fitted on the photo up-sampled (bilinear,
  // by a power of 2) until the face is ≥ 80 px wide.
  int min_face_side = 40;

  void Check() const;  // throws InvalidArgument naming the field
};

struct FaceBox {
  double left = 0, top = 0, right = 0, bottom = 0;  // photo pixels (continuous)
  double Width() const { return right - left; }
  double Height() const { return bottom - top; }
};

// Which face is the person's: of the detections scoring at least half the best score (dlib's SVM
// margin; a false detection on a pattern scores near 0 where faces score 1–2), the largest box.
struct FaceDetection {
  int face_count = 0;                      // detections (all sizes and scores)
  FaceBox box;                             // the person's face: the largest sure one (above)
  std::vector<FaceBox> other_boxes;        // the other sure faces, photo pixels
  std::vector<Eigen::Vector2d> landmarks;  // its 68 landmarks, photo pixels, dlib order
};

// Detects faces in `photo` (RGB, core Image) and fits the landmarks of the largest. Throws
// InvalidArgument when the photo is smaller than min_image_side (message with both sizes),
// FaceNotFound "no face found in PHOTO" (PHOTO = photo_name_for_errors) when there is none,
// InvalidArgument "no face found in PHOTO large enough: the largest face is N pixels wide, at
// least M needed" when the largest is under min_face_side, IoError / FormatError naming the
// predictor file when it is missing or malformed.
FaceDetection DetectFace(const FaceOptions& options, const Image& photo,
                         const std::string& photo_name_for_errors);

// Group photos and collages: photo pixel (u, v) belongs to the face of `detection.box` when no
// face of detection.other_boxes is nearer, the distance from the pixel's centre to a box's
// centre being measured in that box's widths (so a larger, nearer face claims more: the regions
// are those of a multiplicatively weighted Voronoi diagram; two faces of one size split the
// photo along the perpendicular bisector of their centres). Returns width × height bytes
// [v·width + u], 1 = the face's, all 1 without other faces. InvalidArgument for a size < 1 or an
// empty box.
std::vector<uint8_t> NearestFaceRegion(const FaceDetection& detection, int width, int height);

// Loads (once per process and path) the detector and the shape predictor that DetectFace uses, so
// callers can time or pay the one-off cost (about a second for the 100 MB model) up front. Throws
// IoError / FormatError naming the predictor file.
void LoadFaceModels(const FaceOptions& options);

// Landmark index groups of the dlib 68-point layout.
namespace landmarks68 {
constexpr int kJawBegin = 0, kJawEnd = 17;
constexpr int kBrowBegin = 17, kBrowEnd = 27;
constexpr int kNoseBegin = 27, kNoseEnd = 36;
constexpr int kEyeBegin = 36, kEyeEnd = 48;
constexpr int kMouthBegin = 48, kMouthEnd = 68;
constexpr int kCount = 68;
}  // namespace landmarks68

}  // namespace hairgan
