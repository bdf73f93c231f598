// Command-line options of the bust, shared by every command that puts hair on one (photo,
// reconstruct, synthesize, render, view, voxelize): `--bust OBJ` always means "this bust mesh (OBJ,
// model space) instead of the procedural bust", and `--no-bust`, where a command can work without
// one, means none. (`hairgan bust` exports the bust; its `--from OBJ` loads one to export.)
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "hairgan/bust/bust.h"

namespace hairgan::cli {

// --bust OBJ into `*obj` ("" = the procedural bust). The words `none` and `procedural` (what
// voxelize's --bust took) are refused with the spelling that says them now. `obj` must outlive the
// parse (it lives in the command's shared arguments).
inline CLI::Option* AddBustOption(CLI::App* cmd, std::string* obj) {
  return cmd
      ->add_option("--bust", *obj,
                   "Bust mesh (Wavefront OBJ, model space: metres, y up) instead of the procedural "
                   "bust")
      ->check(
          [](const std::string& value) -> std::string {
            if (value == "none") return "--bust takes a bust OBJ file; for no bust give --no-bust";
            if (value == "procedural")
              return "--bust takes a bust OBJ file; leave it out for the procedural bust";
            return "";
          },
          "OBJ");
}

// --no-bust into `*no_bust`, excluding --bust (`bust_option`, from AddBustOption).
inline void AddNoBustFlag(CLI::App* cmd, bool* no_bust, CLI::Option* bust_option,
                          const std::string& help) {
  cmd->add_flag("--no-bust", *no_bust, help)->excludes(bust_option);
}

// A hidden option under an old name that fails with the name to use now (a usage error, exit 2).
inline void AddRenamedOption(CLI::App* cmd, const std::string& old_name,
                             const std::string& new_name) {
  cmd->add_option_function<std::string>(old_name,
                                        [old_name, new_name](const std::string&) {
                                          throw CLI::ValidationError(old_name,
                                                                     "renamed: use " + new_name);
                                        })
      ->group("");
}

// The procedural bust when `obj` is empty, else Bust::FromObj(obj) (IoError / FormatError naming
// the file).
inline Bust LoadBust(const std::string& obj) {
  return obj.empty() ? Bust::Procedural() : Bust::FromObj(obj);
}

}  // namespace hairgan::cli
