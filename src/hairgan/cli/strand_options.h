// Command-line options shared by the commands that read strand files (convert, info) and that
// write them (synthesize, reconstruct).
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/io/strand_io.h"

namespace hairgan::cli {

// --lowercase-hair-frame NAME ("neuralhdhair" or "model"; see io/cyhair.h LowerCaseHairFrame).
inline void AddLowercaseHairFrameOption(CLI::App* cmd, std::string* frame) {
  cmd->add_option(
         "--lowercase-hair-frame", *frame,
         "Frame of the points in a lower-case \"hair\" .hair file: neuralhdhair = the lab's "
         "grid frame, converted to model space; model = already model space")
      ->check(CLI::IsMember({"neuralhdhair", "model"}))
      ->capture_default_str();
}

// --formats LIST into `*list`: the strand files to write as hair.<ext>, comma-separated names
// without the dot. ParseStrandFormats reads the list.
inline void AddStrandFormatsOption(CLI::App* cmd, std::string* list) {
  cmd->add_option(
         "--formats", *list,
         "Strand files to write as hair.<ext>, comma-separated: data, hair, usda, ply, obj")
      ->capture_default_str();
}

// The extensions (".data", ...) of a --formats list, in its order. Throws InvalidArgument for an
// empty list or a name that is not one of io/strand_io.h WritableStrandExtensions().
inline std::vector<std::string> ParseStrandFormats(const std::string& list) {
  const std::vector<std::string> known = WritableStrandExtensions();
  std::string names;
  for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k.substr(1);
  std::vector<std::string> out;
  std::stringstream stream(list);
  for (std::string f; std::getline(stream, f, ',');) {
    CheckArgument(std::find(known.begin(), known.end(), "." + f) != known.end(),
                  "--formats: unknown format '" + f + "' (known: " + names + ")");
    out.push_back("." + f);
  }
  CheckArgument(!out.empty(), "--formats: empty list");
  return out;
}

}  // namespace hairgan::cli
