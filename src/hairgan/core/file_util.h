// Whole-file reads and atomic writes.
//
// hairgan's file writers go through AtomicWrite: the content is written to a temporary file in
// the destination's folder and renamed into place only when complete, so a failed or interrupted
// write never leaves a half-written file under the final name. Two write their own way: .vdb files
// (io/volume_vdb.cc: OpenVDB writes a temporary file, renamed the same way) and the training logs
// (appended a row at a time, and cut back to the checkpoint's step on resume).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace hairgan {

// The bytes of a file; throws IoError naming the path when it is a folder or cannot be opened or
// read.
std::vector<uint8_t> ReadFileBytes(const std::string& path);

// Throws IoError "<path>: is a folder, not a file" when `path` names a folder (an ifstream opens a
// folder without complaint on Linux and reports a nonsense size for it). For readers that look at
// a path before they read it.
void RefuseFolder(const std::string& path);

// Calls write(stream) on a temporary file next to `path`, then renames it to `path`. If `write`
// throws, or the stream fails, the temporary file is removed and the error propagates (IoError for
// stream failures). The parent folder must exist.
void AtomicWrite(const std::string& path, const std::function<void(std::ostream&)>& write);

// Lower-case extension of a path including the dot (".data"), or "" when there is none.
std::string FileExtension(const std::string& path);

// Creates a folder and its parents; throws IoError on failure. No-op when it exists.
void MakeDirectories(const std::string& path);

}  // namespace hairgan
