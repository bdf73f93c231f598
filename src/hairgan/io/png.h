// PNG pictures (previews, maps, masks) through libpng.
//
// Image layout as in core/types.h: interleaved channels, row 0 at the top, RGB(A) order, float
// samples in [0, 1] (written as 8-bit, clamped and rounded; read as value / 255).
#pragma once

#include <map>
#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

// Latin-1 text chunks (tEXt): keyword (1–79 printable characters, no leading/trailing space) →
// text (no NUL). Image editors may drop them when a picture is saved again.
using PngText = std::map<std::string, std::string>;

// Writes 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA) channels, 8 bits each, and `text` as
// tEXt chunks right after the header. Atomic. Throws InvalidArgument for a bad keyword or text.
void WritePng(const std::string& path, const Image& image, const PngText& text = {});
// Reads any PNG (palette, grey, 16-bit, alpha...) as 8-bit samples with its own channel count
// (1, 2, 3 or 4). Throws IoError / FormatError naming the file; FormatError, from the header,
// for a picture of more than kMaxImagePixels (io/picture_size.h).
Image ReadPng(const std::string& path);
// The tEXt chunks of a PNG file (zTXt / iTXt are not read). Throws IoError / FormatError naming
// the file when it is not a PNG.
PngText ReadPngText(const std::string& path);

}  // namespace hairgan
