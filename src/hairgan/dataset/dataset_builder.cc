#include "hairgan/dataset/dataset_builder.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/core/random.h"
#include "hairgan/dataset/hairstyle_set.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"

namespace hairgan {

namespace fs = std::filesystem;

void DatasetOptions::Check() const {
  CheckArgument(!hairstyles_dir.empty(), "dataset: --hairstyles is required");
  CheckArgument(!output_dir.empty(), "dataset: -o is required");
  CheckArgument(poses >= 1, "dataset: --poses must be ≥ 1");
  CheckArgument(shard_count >= 1 && shard_index >= 0 && shard_index < shard_count,
                "dataset: --shard must be i/n with 1 ≤ i ≤ n");
  CheckArgument(val_fraction >= 0 && test_fraction >= 0 && val_fraction + test_fraction < 1,
                "dataset: split fractions must be ≥ 0 and sum to < 1");
  CheckArgument(previews >= 0 && max_hairstyles >= 0, "dataset: counts must be ≥ 0");
  pose.Check();
  pair.Check();
}

namespace {

constexpr uint64_t kPairSeedSalt = 0x70616972ULL;

int64_t DirectoryBytes(const std::vector<std::string>& paths) {
  int64_t total = 0;
  for (const std::string& p : paths) {
    std::error_code ec;
    const auto n = fs::file_size(p, ec);
    if (!ec) total += static_cast<int64_t>(n);
  }
  return total;
}

}  // namespace

DatasetSummary BuildDataset(const DatasetOptions& options) {
  options.Check();
  const Preset& preset = GetPreset(options.pair.preset);
  std::vector<std::string> files = ListHairstyleFiles(options.hairstyles_dir);
  if (options.max_hairstyles > 0 && static_cast<int>(files.size()) > options.max_hairstyles) {
    files.resize(options.max_hairstyles);
  }
  MakeDirectories(options.output_dir);
  const int mirrors = options.mirror ? 2 : 1;
  DatasetManifest manifest;
  manifest.preset = preset.name;
  manifest.seed = options.seed;
  manifest.poses_per_hairstyle = options.poses;
  manifest.shard_index = options.shard_index;
  manifest.shard_count = options.shard_count;
  manifest.val_fraction = options.val_fraction;
  manifest.test_fraction = options.test_fraction;
  manifest.orient = OrientRecipeOf(options.pair.orient, options.pair.min_orient_iterations,
                                   options.pair.max_orient_iterations);

  const int64_t total = static_cast<int64_t>(files.size()) * mirrors * options.poses;
  int64_t mine = 0;
  for (int64_t k = options.shard_index; k < total; k += options.shard_count) ++mine;
  DatasetSummary summary;
  summary.samples = mine;
  const Bust bust = Bust::Procedural();
  Progress progress("dataset", mine, options.quiet);
  std::vector<std::string> written_paths;
  int previews_left = options.previews;
  for (size_t h = 0; h < files.size(); ++h) {
    const std::string stem = fs::path(files[h]).stem().string();
    const std::string split =
        SplitOfHairstyle(stem, options.seed, options.val_fraction, options.test_fraction);
    HairModel hair;
    bool loaded = false;
    for (int m = 0; m < mirrors; ++m) {
      for (int p = 0; p < options.poses; ++p) {
        const int64_t k = (static_cast<int64_t>(h) * mirrors + m) * options.poses + p;
        if (k % options.shard_count != options.shard_index) continue;
        Rng pose_rng = Rng::ForTask(options.seed, static_cast<uint64_t>(k));
        PoseOptions po = options.pose;
        po.mirror_probability = 0;
        Pose pose = RandomPose(pose_rng, po);
        pose.mirror = m == 1;
        SampleRecord r;
        char id[256];
        std::snprintf(id, sizeof(id), "%s_m%d_p%02d", stem.c_str(), m, p);
        r.id = id;
        r.hairstyle = stem;
        r.mirror = pose.mirror;
        r.pose = p;
        r.split = split;
        r.x_path = "samples/" + r.id + ".x.npy";
        r.y_path = "samples/" + r.id + ".y.npy";
        r.rotation_deg = {pose.angle_x_deg, pose.angle_y_deg, pose.angle_z_deg};
        r.seed = Rng::ForTask(options.seed ^ kPairSeedSalt, static_cast<uint64_t>(k)).NextU64();
        r.orient_iterations = OrientIterations(options.pair, r.seed);
        const bool complete = SampleComplete(options.output_dir, r, preset.image_size, preset.depth,
                                             preset.height, preset.width);
        if (complete) {
          ++summary.skipped;
        } else {
          if (!loaded) {
            hair = ReadHairModel(files[h]);
            loaded = true;
          }
          const TrainingPair pair = MakeTrainingPair(options.pair, hair, bust, pose, r.seed);
          WriteSample(options.output_dir, r, pair.x, pair.y);
          if (previews_left > 0) {
            --previews_left;
            const fs::path dir = fs::path(options.output_dir) / "previews";
            MakeDirectories(dir.string());
            WritePng((dir / (r.id + ".png")).string(), PairPreview(pair));
          }
          ++summary.written;
        }
        written_paths.push_back((fs::path(options.output_dir) / r.x_path).string());
        written_paths.push_back((fs::path(options.output_dir) / r.y_path).string());
        manifest.samples.push_back(r);
        progress.SetStatus(r.id);
        progress.Advance();
      }
    }
  }
  progress.Finish();
  const fs::path manifest_path =
      fs::path(options.output_dir) / ManifestFileName(options.shard_index, options.shard_count);
  WriteManifestFile(manifest_path.string(), manifest);
  summary.manifest = manifest_path.string();
  summary.bytes = DirectoryBytes(written_paths);
  summary.seconds = progress.ElapsedSeconds();
  return summary;
}

DatasetManifest MergeShardManifests(const std::string& dir, bool partial) {
  std::vector<DatasetManifest> shards;
  std::error_code ec;
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("manifest.shard-", 0) == 0 && e.path().extension() == ".json") {
      paths.push_back(e.path());
    }
  }
  if (ec) throw IoError(dir + ": cannot list folder: " + ec.message());
  std::sort(paths.begin(), paths.end());
  CheckArgument(!paths.empty(), dir + ": no shard manifests (manifest.shard-*.json) to merge");
  for (const fs::path& p : paths) shards.push_back(ReadManifestFile(p.string()));
  CheckArgument(partial || static_cast<int>(shards.size()) == shards.front().shard_count,
                dir + ": found " + std::to_string(shards.size()) +
                    " shard manifests but the shards say " +
                    std::to_string(shards.front().shard_count) +
                    " (make the missing ones, or merge with --partial)");
  const DatasetManifest merged = MergeManifests(shards);
  WriteManifest(dir, merged);
  return merged;
}

}  // namespace hairgan
