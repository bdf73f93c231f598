// `hairgan hairstyles`: procedural hairstyles for training data (hairgen layer).
#include <cstdio>
#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/cli/commands.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/io/png.h"
#include "hairgan/io/usc_data.h"
#include "hairgan/render/contact_sheet.h"
#include "hairgan/render/render.h"
#include "hairgan/render/views.h"

namespace hairgan::cli {

namespace {

struct HairstylesOptions {
  int count = 1;           // hairstyles to write, ≥ 1
  uint64_t seed = 1;       // hairstyle k draws its parameters from Rng::ForTask(seed, k)
  std::string output;      // output folder (created)
  int strands = 10000;     // strands per hairstyle, ≥ 1
  int points = 100;        // points per strand, ≥ 2
  std::string family;      // "" = draw from the USC mix; else a family name
  bool mirror = false;     // also write the mirror image (x → −x) of each hairstyle
  bool preview = true;     // write a preview PNG per hairstyle
  int preview_size = 256;  // pixels per preview panel

  void Check() const {
    CheckArgument(count >= 1, "--count must be ≥ 1 (got " + std::to_string(count) + ")");
    CheckArgument(strands >= 1, "--strands must be ≥ 1 (got " + std::to_string(strands) + ")");
    CheckArgument(points >= 2, "--points must be ≥ 2 (got " + std::to_string(points) + ")");
    CheckArgument(!output.empty(), "-o/--output is required");
    CheckArgument(
        preview_size >= 16 && preview_size <= 4096,
        "--preview-size must be in [16, 4096] (got " + std::to_string(preview_size) + ")");
    if (!family.empty()) ParseFamily(family);  // throws with the list of valid names
  }
};

std::string IndexedName(int k, const char* suffix) {
  char name[64];
  std::snprintf(name, sizeof name, "hairstyle_%05d%s", k, suffix);
  return name;
}

// Front, right side and back renders (render layer) side by side.
Image Preview(const HairModel& model, const Bust& bust, int size) {
  RenderOptions render;
  render.size = size;
  std::vector<Image> pictures;
  for (const RenderResult& r :
       RenderViews(render, model, &bust, {View::kFront, View::kRight, View::kBack}))
    pictures.push_back(r.color);
  return TileImages(pictures);
}

void RunHairstyles(const HairstylesOptions& options) {
  options.Check();
  MakeDirectories(options.output);
  const Bust bust = Bust::Procedural();
  nlohmann::json manifest;
  manifest["generator"] = "hairgan hairstyles";
  manifest["seed"] = options.seed;
  manifest["count"] = options.count;
  manifest["strands"] = options.strands;
  manifest["points"] = options.points;
  manifest["family"] = options.family.empty() ? "mix" : options.family;
  manifest["mirror"] = options.mirror;
  nlohmann::json& list = manifest["hairstyles"];
  list = nlohmann::json::array();
  Progress progress("hairstyles", options.count);
  for (int k = 0; k < options.count; ++k) {
    Rng rng = Rng::ForTask(options.seed, static_cast<uint64_t>(k));
    HairstyleParams params = options.family.empty()
                                 ? SampleHairstyleParams(rng)
                                 : RandomHairstyleParams(ParseFamily(options.family), rng);
    params.strand_count = options.strands;
    params.points_per_strand = options.points;
    const HairModel model = GenerateHairstyle(params, bust);
    auto write = [&](const HairModel& m, const char* suffix, bool mirrored) {
      const std::string file = IndexedName(k, (std::string(suffix) + ".data").c_str());
      WriteUscDataFile(options.output + "/" + file, m);
      nlohmann::json entry;
      entry["index"] = k;
      entry["file"] = file;
      entry["family"] = FamilyName(params.family);
      entry["seed"] = params.seed;
      entry["mirrored"] = mirrored;
      entry["params"] = ToJson(params);
      if (options.preview) {
        const std::string png = IndexedName(k, (std::string(suffix) + ".png").c_str());
        WritePng(options.output + "/" + png, Preview(m, bust, options.preview_size));
        entry["preview"] = png;
      }
      list.push_back(entry);
    };
    write(model, "", false);
    if (options.mirror) write(MirrorHairModel(model), "_mirror", true);
    progress.SetStatus(FamilyName(params.family));
    progress.Advance();
  }
  progress.Finish();
  AtomicWrite(options.output + "/manifest.json",
              [&](std::ostream& out) { out << manifest.dump(2) << "\n"; });
}

}  // namespace

void AddHairstylesCommand(CLI::App& app) {
  auto options = std::make_shared<HairstylesOptions>();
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
  cmd->callback([options]() { RunHairstyles(*options); });
}

}  // namespace hairgan::cli
