// Hair masks given by the user (`--mask`) and the mask files hairgan writes (mask.png).
//
// A mask is a PNG, grey or colour, > 127 on the luminance = hair. It lives in one of two spaces:
//   photo    the original photo's pixels (width × height of the photo, row 0 at the top): a mask
//            painted over the photo; it is warped into the aligned image like the photo itself.
//   aligned  the S × S aligned model-space image of the preset (DESIGN.md §2): mask.png of a
//            reconstruction, edited. hairgan writes such files with the PNG text chunk
//            kMaskSpaceKey = "aligned", so they are recognised when they come back.
// The space is the user's to say (MaskSpace::kPhoto / kAligned); kAuto decides from the file:
// the text chunk when present (image editors may drop it), else the photo's size, else S × S.
// So a photo-sized mask is read in photo space even when the photo happens to be S × S (512 × 512
// at the cpu preset), and an edited mask.png of an S × S photo whose editor dropped the chunk
// needs kAligned.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hairgan {

enum class MaskSpace { kAuto, kPhoto, kAligned };

// "auto", "photo", "aligned" ↔ MaskSpace; ParseMaskSpace throws InvalidArgument for others.
MaskSpace ParseMaskSpace(const std::string& name);
const char* MaskSpaceName(MaskSpace space);

// The PNG text keyword and value that mark an aligned-space mask file.
inline constexpr const char* kMaskSpaceKey = "hairgan:mask-space";

struct UserMask {
  std::vector<uint8_t> pixels;  // width·height bytes [v·width + u], 1 = hair
  int width = 0, height = 0;
  MaskSpace space = MaskSpace::kPhoto;  // resolved: kPhoto or kAligned, never kAuto
};

// Reads `path` for a photo of photo_width × photo_height and the aligned size S = aligned_size,
// in `space` (kAuto: see the header comment). Throws IoError / FormatError naming the file, and
// InvalidArgument naming the file, its size and the size(s) it should have when it fits neither
// (kAuto) or not the space asked for.
UserMask ReadUserMask(const std::string& path, MaskSpace space, int aligned_size, int photo_width,
                      int photo_height);

// Writes an S × S aligned-space mask (S·S bytes, non-zero = hair) as a grey PNG marked with
// kMaskSpaceKey = "aligned". Atomic.
void WriteAlignedMaskPng(const std::string& path, const std::vector<uint8_t>& mask, int size);

}  // namespace hairgan
