// One entry point for strand files, choosing the format by the file extension (case-insensitive).
//
//   extension  read  write  format
//   .data      yes   yes    USC-HairSalon (usc_data.h)
//   .hair      yes   yes    cyHair, and the lab's "hair" / header-less variants on reading
//   (cyhair.h) .usda      –     yes    USD ASCII BasisCurves (strand_export.h) .ply       –     yes
//   PLY vertices + edges (strand_export.h) .obj       –     yes    OBJ `l` polylines
//   (strand_export.h)
//
// Strands are model-space polylines, root first (core/types.h). Errors: InvalidArgument for an
// extension the operation does not know (the message lists the known ones), IoError when the file
// cannot be read or written, FormatError (file + byte offset) for a malformed file. Writes are
// atomic: on failure nothing appears under the path.
#pragma once

#include <string>
#include <vector>

#include "hairgan/core/types.h"
#include "hairgan/io/cyhair.h"
#include "hairgan/io/strand_export.h"

namespace hairgan {

struct StrandReadOptions {
  HairFileReadOptions hair;  // `.hair`: frame of lower-case "hair" files
};

struct StrandWriteOptions {
  UsdaWriteOptions usda;  // `.usda`: widths, colour
  PlyWriteOptions ply;    // `.ply`: binary or ASCII
  ObjWriteOptions obj;    // `.obj`: polylines or two-index segment lines
};

// Extensions (with the dot) that ReadHairModel / WriteHairModel accept.
std::vector<std::string> ReadableStrandExtensions();
std::vector<std::string> WritableStrandExtensions();

// Reads .data or .hair by the extension. Throws IoError for a folder or an unreadable file,
// InvalidArgument for another extension (naming the readable ones), FormatError from the reader.
HairModel ReadHairModel(const std::string& path, const StrandReadOptions& options = {});
void WriteHairModel(const std::string& path, const HairModel& model,
                    const StrandWriteOptions& options = {});

}  // namespace hairgan
