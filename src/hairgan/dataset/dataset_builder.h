// `hairgan dataset`: training pairs for every hairstyle × mirror × pose of a hairstyle folder,
// written as sample files plus a manifest (dataset/samples.h; paper §4.2).
//
// Samples are numbered k = (hairstyle · M + mirror) · P + pose (M = 2 with mirroring, else 1;
// P poses; hairstyles sorted by file name). Sample k's pose is drawn from Rng::ForTask(seed, k)
// and everything else random in it from Rng::ForTask(seed ^ c, k), so a sample does not depend
// on which other samples a run makes: shards (--shard i/n makes the samples with k mod n = i)
// and resumed runs (complete samples are skipped) give exactly the samples of one whole run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/pose.h"
#include "hairgan/dataset/pairs.h"
#include "hairgan/dataset/samples.h"

namespace hairgan {

struct DatasetOptions {
  std::string hairstyles_dir;  // folder of strand files (.data / .hair), e.g. `hairgan hairstyles`
  std::string output_dir;      // dataset folder (created)
  int poses = 12;              // poses per hairstyle (and per mirror image), ≥ 1
  bool mirror = true;          // also use each hairstyle's mirror image (x → −x), as the paper
  uint64_t seed = 1;
  int shard_index = 0, shard_count = 1;  // this run makes samples k with k mod count = index
  double val_fraction = 0.1, test_fraction = 0.1;  // share of hairstyles per split
  int previews = 0;        // write previews/<id>.png for the first N samples of this run
  int max_hairstyles = 0;  // use at most this many hairstyles (0 = all)
  PoseOptions pose;        // rotation ranges (its mirror_probability is not used)
  PairOptions pair;        // preset, orientation, voxelisation, render look
  bool quiet = false;
  void Check() const;  // throws InvalidArgument naming the field
};

struct DatasetSummary {
  int64_t samples = 0;  // samples of this shard
  int64_t written = 0;  // made by this run
  int64_t skipped = 0;  // already complete (resume)
  double seconds = 0;
  int64_t bytes = 0;     // bytes of this shard's sample files
  std::string manifest;  // path of the manifest written
};

// The hairstyles of `options.hairstyles_dir` are those of dataset/hairstyle_set.h
// ListHairstyleFiles (a hairstyle set's non-mirrored files, or every strand file of the folder).
DatasetSummary BuildDataset(const DatasetOptions& options);

// `hairgan dataset merge`: joins the shard manifests found in `dataset_dir` into manifest.json and
// returns it. Throws InvalidArgument when there are none, when shards disagree, or, unless
// `partial`, when some of the shards their names count are missing (`partial`: a dataset of the
// shards made so far, whose samples cover every hairstyle and split, since shard i holds the
// samples k ≡ i mod n; merging again once all are there gives the whole one).
DatasetManifest MergeShardManifests(const std::string& dataset_dir, bool partial = false);

}  // namespace hairgan
