// `hairgan hairstyles`: procedural hairstyles for training data (dataset/hairstyle_set.h).
#include <cstdio>
#include <memory>
#include <string>

#include "hairgan/cli/commands.h"
#include "hairgan/dataset/hairstyle_set.h"
#include "hairgan/hairgen/hairstyle_params.h"

namespace hairgan::cli {

void AddHairstylesCommand(CLI::App& app) {
  auto options = std::make_shared<HairstyleSetOptions>();
  CLI::App* cmd = app.add_subcommand(
      "hairstyles",
      "Generate procedural hairstyles (USC-HairSalon .data files + manifest.json + previews)");
  cmd->add_option("--count", options->count, "Number of hairstyles")->default_val(1);
  cmd->add_option("--seed", options->seed,
                  "Random seed; hairstyle k uses stream k of it (same seed = same bytes)")
      ->default_val(1);
  cmd->add_option("-o,--output", options->output, "Output folder (created if missing)")->required();
  cmd->add_option("--strands", options->strands, "Strands per hairstyle (scalp roots)")
      ->default_val(10000);
  cmd->add_option("--points", options->points, "Points per strand (root first, tip last)")
      ->default_val(100);
  std::string families;
  for (int f = 0; f < kFamilyCount; ++f)
    families += (f ? ", " : "") + FamilyName(static_cast<Family>(f));
  cmd->add_option("--family", options->family,
                  "Only this family (" + families + "); default: the USC-HairSalon mix");
  cmd->add_flag("--mirror", options->mirror,
                "Also write each hairstyle's mirror image (x -> -x) as hairstyle_K_mirror.data");
  cmd->add_flag("!--no-preview", options->preview, "Do not write the preview PNGs");
  cmd->add_option("--preview-size", options->preview_size,
                  "Preview size per view, pixels (front, right, back side by side)")
      ->default_val(256);
  cmd->callback([options]() {
    const HairstyleSetSummary s = WriteHairstyleSet(*options);
    std::printf(
        "wrote %lld hairstyles (%lld strand files; %lld kept from an interrupted run) and %s\n",
        static_cast<long long>(s.hairstyles), static_cast<long long>(s.files),
        static_cast<long long>(s.kept), s.manifest.c_str());
  });
}

}  // namespace hairgan::cli
