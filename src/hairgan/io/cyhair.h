// cyHair strand files (`.hair`, Cem Yuksel's HAIR format) and the Hair-GANs / NeuralHDHair lab's
// variants of it.
//
// cyHair layout, little endian. A 128-byte header:
//   bytes   0–3   signature "HAIR"
//           4–7   uint32 strand count n
//           8–11  uint32 total point count P
//          12–15  uint32 flags, a bit array of the arrays present:
//                   bit 0 segments, bit 1 points, bit 2 thickness, bit 3 transparency, bit 4
//                   colours
//                 (other bits are kept but ignored, as the reference reader does)
//          16–19  uint32 default segment count (used when the segments array is absent)
//          20–23  float default thickness      24–27  float default transparency
//          28–39  float[3] default colour (RGB)
//          40–127 88 bytes of free information text
// then the arrays present, in this order:
//   uint16 segments[n]   (segments = points − 1 of each strand)
//   float  points[P][3]  (xyz, root first)
//   float  thickness[P]  float transparency[P]  float colour[P][3] (RGB)
// Without the segments array every strand has default-segment-count + 1 points, and P must equal
// n × (default + 1). A 0-segment (1-point) strand means "no hair at this root".
//
// Lab variants (found in the published NeuralHDHair code, Code/Tools/utils.py; nothing from there
// is copied here):
//  * lower-case signature "hair" (their `hair1.hair`): the same header and arrays (flags 3, default
//    segments 0, the info text filled with ASCII '0'), BUT the points are not in model space: the
//    writer maps model space onto their 128 × 128 × 96 grid of 0.01015625 m voxels centred on the
//    origin: p' = (p − o) · 0.01015625 / 0.00567194 + (−0.65, −0.65, −0.4875), with o = (−0.370396,
//    1.22352, −0.261034) as printed there (the paper grid origin has x = −0.3700396; the 0.36 mm
//    difference is theirs). HairModelFromHairFile undoes that map by default (see
//    LowerCaseHairFrame); the raw stored values stay in HairFileContents::points.
//  * header-less (their `hair.hair`, also MonoHair's): uint32 n, uint32 P, uint16 point count (not
//    segments) per strand, float points[P][3], nothing else; points in model space. It is
//    recognised when the file has no "HAIR"/"hair" signature and its size is exactly 8 + 2n + 12P
//    with the counts summing to P.
//
// Byte-exactness: ParseHairFile keeps every header field, the info text, all optional arrays and
// unknown flag bits, so SerializeHairFile(ParseHairFile(bytes)) == bytes for EVERY file the parser
// accepts (all three variants). The model-level writer (WriteHairFile) writes a canonical file from
// a HairModel; reading it back and writing again gives the same bytes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

enum class HairFileVariant {
  kCyHair,         // signature "HAIR"
  kLabLowerCase,   // signature "hair", points in the NeuralHDHair grid frame
  kLabHeaderless,  // no header: uint32 n, uint32 P, uint16 point counts, points
};

// Flag bits of the cyHair header.
constexpr uint32_t kHairHasSegments = 1u << 0;
constexpr uint32_t kHairHasPoints = 1u << 1;
constexpr uint32_t kHairHasThickness = 1u << 2;
constexpr uint32_t kHairHasTransparency = 1u << 3;
constexpr uint32_t kHairHasColors = 1u << 4;

// Everything a `.hair` file holds, as stored.
struct HairFileContents {
  HairFileVariant variant = HairFileVariant::kCyHair;
  // Header fields (unused for kLabHeaderless). `flags` as stored, unknown bits included.
  uint32_t flags = kHairHasPoints;
  uint32_t default_segment_count = 0;
  float default_thickness = 1.0f;
  float default_transparency = 0.0f;
  std::array<float, 3> default_color = {1.0f, 1.0f, 1.0f};
  std::array<char, 88> info{};  // free text, not necessarily NUL-terminated
  // Points of each strand (size n; each ≥ 1 for the cyHair variants, ≤ 65536 where the segments /
  // counts array is stored). Derived from the segments array or the default segment count.
  std::vector<uint32_t> point_counts;
  // [P × 3] xyz as stored (model space, except for kLabLowerCase: see the header comment).
  std::vector<float> points;
  std::vector<float> thickness;     // [P] or empty when the flag is clear
  std::vector<float> transparency;  // [P] or empty when the flag is clear
  std::vector<float> colors;        // [P × 3] RGB or empty when the flag is clear

  size_t PointCount() const { return points.size() / 3; }
};

// Frame of the points of a lower-case "hair" file.
enum class LowerCaseHairFrame {
  kNeuralHdHair,  // the lab's grid frame (default): converted to model space on reading
  kModel,         // already model space: taken as stored
};

struct HairFileReadOptions {
  LowerCaseHairFrame lower_case_frame = LowerCaseHairFrame::kNeuralHdHair;
};

// Parses the bytes of a `.hair` file (any variant). FormatError naming `path` and the byte offset
// for a wrong signature, a truncated file, counts the file cannot hold, a segments array that
// disagrees with the point count, a missing points array, NaN/±Inf coordinates or trailing bytes.
HairFileContents ParseHairFile(const std::vector<uint8_t>& bytes, const std::string& path);
// The bytes of a file with these contents. InvalidArgument when they are inconsistent (array sizes
// that disagree with the counts and flags, a strand of 0 points, more than 65536 points in a strand
// where the segments array is stored).
std::vector<uint8_t> SerializeHairFile(const HairFileContents& contents);

// The strands of a file, in model space (lower-case variant converted per `options`).
HairModel HairModelFromHairFile(const HairFileContents& contents,
                                const HairFileReadOptions& options = {});
// The canonical contents hairgan writes for a model: signature "HAIR", the points array, the
// segments array only when the strands differ in length (otherwise the default segment count),
// default thickness 1e-4 (m, the same hair width as the .usda writer), transparency 0, colour
// (0.30, 0.20, 0.12), info "hairgan: model space, metres, y up, +z towards the camera".
// InvalidArgument (naming `path`) for a strand of 0 points, a non-finite coordinate, more than
// 65536 points in a strand when lengths differ, or counts beyond uint32.
HairFileContents MakeHairFileContents(const HairModel& model, const std::string& path = "<memory>");

// Model-space conversion of a point stored in a lower-case "hair" file (see the header comment).
Eigen::Vector3f NeuralHdHairFrameToModel(const Eigen::Vector3f& p);

// File versions. IoError when the file cannot be read / written; writes are atomic.
HairFileContents ReadHairFileContents(const std::string& path);
void WriteHairFileContents(const std::string& path, const HairFileContents& contents);
HairModel ReadHairFile(const std::string& path, const HairFileReadOptions& options = {});
void WriteHairFile(const std::string& path, const HairModel& model);

}  // namespace hairgan
