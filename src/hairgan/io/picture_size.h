// The size limit of pictures read from files (photos, masks, maps), checked from the file's header
// before any decoder allocates the pixels, so an oversized or forged header fails fast with a clear
// error instead of an allocation failure or a decoder's assertion text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hairgan {

// The most pixels a picture read from a file may have: 100 million, more than a camera's full-size
// photo and 1.2 GB as a float RGB Image (core/types.h). OpenCV's own limit is 2^30 pixels.
constexpr int64_t kMaxImagePixels = 100'000'000;

// Throws FormatError(path) naming the size and the limit when width x height is not positive or
// exceeds kMaxImagePixels; `format` names the file type in the message ("PNG", "JPEG").
void CheckImageSize(const std::string& path, const std::string& format, int64_t width,
                    int64_t height);

// CheckImageSize on the width and height that the header of a PNG or JPEG in `bytes` (a whole
// file, or at least its header) gives; other content, or a JPEG header that cannot be walked,
// passes and is left to the decoder.
void CheckPictureHeaderSize(const std::vector<uint8_t>& bytes, const std::string& path);

}  // namespace hairgan
