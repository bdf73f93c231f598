// hairgan dataset: training pairs (X, Y) from a folder of hairstyles (dataset/dataset_builder.h).
#include <cstdio>
#include <string>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/orient_options.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/progress.h"
#include "hairgan/dataset/dataset_builder.h"
#include "hairgan/dataset/samples.h"

namespace hairgan::cli {

namespace {

// "i/n" (1-based i) → 0-based index and count.
void ParseShard(const std::string& text, int* index, int* count) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const int i = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
    if (n < 1 || i < 1 || i > n) throw std::invalid_argument("range");
    *index = i - 1;
    *count = n;
  } catch (const std::exception&) {
    throw InvalidArgument("--shard '" + text + "': expected i/n with 1 ≤ i ≤ n, e.g. 3/8");
  }
}

}  // namespace

void AddDatasetCommand(CLI::App& app) {
  auto o = std::make_shared<DatasetOptions>();
  auto shard = std::make_shared<std::string>("1/1");
  CLI::App* cmd = app.add_subcommand(
      "dataset",
      "Make training pairs: every hairstyle (and its mirror image) in random poses is rendered, "
      "its orientation maps computed with the photo code (X) and its strands voxelised (Y). "
      "Resumable (complete samples are skipped); `--shard i/n` splits the work, "
      "`hairgan dataset merge DATA` joins the shard manifests.");
  cmd->add_option("--hairstyles", o->hairstyles_dir,
                  "Folder of strand files (from `hairgan hairstyles`)");
  cmd->add_option("-o,--output", o->output_dir, "Dataset folder (created)");
  cmd->add_option("--preset", o->pair.preset, "Sizes: paper, cpu or tiny")->capture_default_str();
  cmd->add_option("--poses", o->poses, "Random poses per hairstyle and mirror image")
      ->capture_default_str();
  cmd->add_flag("!--no-mirror", o->mirror,
                "Do not add the mirror image (x → −x) of each hairstyle");
  cmd->add_option("--seed", o->seed, "Seed of poses and render looks")->capture_default_str();
  cmd->add_option("--shard", *shard, "Make only shard i of n (1-based), e.g. 2/8")
      ->capture_default_str();
  cmd->add_option("--val", o->val_fraction, "Share of hairstyles in the validation split")
      ->capture_default_str();
  cmd->add_option("--test", o->test_fraction, "Share of hairstyles in the test split")
      ->capture_default_str();
  cmd->add_option("--previews", o->previews, "Write previews/<id>.png for the first N samples")
      ->capture_default_str();
  cmd->add_option("--max-hairstyles", o->max_hairstyles, "Use at most N hairstyles (0 = all)")
      ->capture_default_str();
  cmd->add_option("--max-angle-x", o->pose.max_angle_x_deg,
                  "Pose rotation range about x, ± degrees")
      ->capture_default_str();
  cmd->add_option("--max-angle-y", o->pose.max_angle_y_deg,
                  "Pose rotation range about y, ± degrees")
      ->capture_default_str();
  cmd->add_option("--max-angle-z", o->pose.max_angle_z_deg,
                  "Pose rotation range about z, ± degrees")
      ->capture_default_str();
  cmd->add_option("--min-iterations", o->pair.min_orient_iterations,
                  "Fewest orientation iterations")
      ->capture_default_str();
  cmd->add_option("--max-iterations", o->pair.max_orient_iterations, "Most orientation iterations")
      ->capture_default_str();
  AddOrientMethodOptions(cmd, &o->pair.orient, "--min-iterations 1 --max-iterations 1",
                         "Recorded in the manifest and, by training, in the model, so reconstruct "
                         "orients photos the same way");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");

  auto merge_dir = std::make_shared<std::string>();
  CLI::App* merge = cmd->add_subcommand(
      "merge", "Join the shard manifests of a dataset folder into manifest.json");
  merge->add_option("DATA", *merge_dir, "Dataset folder")->required();
  auto partial = std::make_shared<bool>(false);
  merge->add_flag("--partial", *partial,
                  "Merge the shards made so far when some are missing (a smaller dataset over "
                  "every hairstyle; merge again when all are there)");
  merge->callback([merge_dir, partial]() {
    const DatasetManifest m = MergeShardManifests(*merge_dir, *partial);
    std::printf("merged %zu samples into %s/manifest.json\n", m.samples.size(), merge_dir->c_str());
  });

  cmd->callback([cmd, merge, o, shard]() {
    if (merge->parsed()) return;
    if (o->hairstyles_dir.empty() || o->output_dir.empty()) {
      throw InvalidArgument("dataset: --hairstyles DIR and -o DATA are required (see --help)");
    }
    ParseShard(*shard, &o->shard_index, &o->shard_count);
    const DatasetSummary s = BuildDataset(*o);
    std::printf(
        "%lld samples (%lld made, %lld already complete) in %s; %.1f MB, %.0f bytes/sample\n",
        static_cast<long long>(s.samples), static_cast<long long>(s.written),
        static_cast<long long>(s.skipped), FormatDuration(s.seconds).c_str(), s.bytes / 1e6,
        s.samples > 0 ? double(s.bytes) / s.samples : 0.0);
    if (s.written > 0) std::printf("%.1f pairs/minute\n", s.written / s.seconds * 60);
    std::printf("manifest: %s\n", s.manifest.c_str());
  });
}

}  // namespace hairgan::cli
