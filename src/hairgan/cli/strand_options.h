// Command-line options shared by the commands that read strand files (convert, info).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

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

}  // namespace hairgan::cli
