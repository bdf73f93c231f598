// A hairstyle set on disk: the folder `hairgan hairstyles` writes and `hairgan dataset` reads
// (the input of the training data, DESIGN.md §1 "training data").
//
//   DIR/hairstyle_KKKKK.data          hairstyle k (USC-HairSalon .data, model space, root first)
//   DIR/hairstyle_KKKKK_mirror.data   its mirror image x → −x (with `mirror`)
//   DIR/hairstyle_KKKKK[_mirror].png  front, right and back renders side by side (with `preview`)
//   DIR/manifest.json
//     { "generator": "hairgan hairstyles", "seed": 1, "count": N, "strands": 10000, "points": 100,
//       "family": "mix" (or the family name), "mirror": false,
//       "hairstyles": [ {"index": k, "file": "hairstyle_00000.data", "family": "bob",
//                        "seed": <the params' seed>, "mirrored": false,
//                        "params": {...hairgen/hairstyle_params.h ToJson...},
//                        "preview": "hairstyle_00000.png"}, ... ] }
//     (entries in file order: each hairstyle, then its mirror image; "preview" only with previews)
//   DIR/resume.json                   the options the files were made with (kHairstyleResumeFile)
//
// manifest.json is written last. A run that is interrupted and started again with the same
// options keeps the hairstyles whose files are all there (every write is atomic) and makes the
// rest; a folder made with other options is refused rather than mixed.
//
// Hairstyle k draws its parameters from Rng::ForTask(seed, k) (SampleHairstyleParams from the
// USC-HairSalon mix, or RandomHairstyleParams of one family), so the same options give the same
// bytes, and a larger count extends a smaller one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hairgan {

struct HairstyleSetOptions {
  int count = 1;           // hairstyles to write, ≥ 1
  uint64_t seed = 1;       // hairstyle k draws its parameters from Rng::ForTask(seed, k)
  std::string output;      // output folder (created)
  int strands = 10000;     // strands per hairstyle, ≥ 1
  int points = 100;        // points per strand, ≥ 2
  std::string family;      // "" = draw from the USC mix; else a family name (ParseFamily)
  bool mirror = false;     // also write the mirror image (x → −x) of each hairstyle
  bool preview = true;     // write a preview PNG per file
  int preview_size = 256;  // pixels per preview panel, 16 .. 4096
  bool quiet = false;      // no progress bar
  void Check() const;      // throws InvalidArgument naming the flag
};

inline constexpr const char* kHairstyleResumeFile = "resume.json";

struct HairstyleSetSummary {
  int64_t hairstyles = 0;  // hairstyles in the set (count)
  int64_t kept = 0;        // of them, kept from an interrupted run with the same options
  int64_t files = 0;       // strand files written (count, twice that with mirror)
  std::string manifest;    // path of manifest.json
};

// Generates and writes the set of the header comment on the procedural bust. Throws
// InvalidArgument for bad options, IoError when a file cannot be written.
HairstyleSetSummary WriteHairstyleSet(const HairstyleSetOptions& options);

// Strand files of a folder, sorted by name: the non-mirrored entries of its manifest.json when it
// is a hairstyle set (mirroring is done by the dataset's poses), else every .data / .hair file.
// Throws IoError when the folder cannot be read, FormatError for a manifest that is not JSON or
// has an entry without "file", InvalidArgument when the folder holds no hairstyle.
std::vector<std::string> ListHairstyleFiles(const std::string& dir);

}  // namespace hairgan
