#include <cstdio>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/version.h"

namespace hairgan::cli {

void AddVersionCommand(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("version", "Print the hairgan version and build configuration");
  cmd->callback([]() {
    std::printf("hairgan %s\n", kVersion);
    std::printf("build: torch=%s vision=%s\n", kWithTorch ? "on" : "off",
                kWithVision ? "on" : "off");
  });
}

}  // namespace hairgan::cli
