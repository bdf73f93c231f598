// USC-HairSalon strand files (`.data`).
//
// Layout, little endian, no header or padding:
//   int32 n                         number of strands (one per scalp root)
//   n × { int32 m; float32 xyz[m][3] }   points of each strand, root first, tip last
// Points are in model space (metres, y up, +z towards the camera; DESIGN.md §2). A strand with one
// point means "no hair at this root"; it is kept as a 1-point strand. Strands with 0 points are
// accepted and kept too, so every file the reader accepts is re-written byte for byte.
//
// The reader is strict: negative counts, counts that the rest of the file cannot hold, NaN/±Inf
// coordinates and bytes after the last strand raise FormatError naming the file and the byte
// offset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

// Parses the bytes of a `.data` file; `path` only names the file in errors.
HairModel ParseUscData(const std::vector<uint8_t>& bytes, const std::string& path);
// The bytes of a `.data` file holding `model`. Throws InvalidArgument (naming `path`) for a
// non-finite coordinate or more than 2^31 − 1 strands / points per strand.
std::vector<uint8_t> SerializeUscData(const HairModel& model, const std::string& path = "<memory>");

// File versions: IoError when the file cannot be read / written, FormatError as above. The writer
// is atomic (core/file_util.h): on any failure nothing appears under `path`.
HairModel ReadUscDataFile(const std::string& path);
void WriteUscDataFile(const std::string& path, const HairModel& model);

}  // namespace hairgan
