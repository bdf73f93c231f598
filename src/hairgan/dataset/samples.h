// Training samples on disk: one folder per dataset (DESIGN.md §3 "training samples").
//
//   DATA/manifest.json          the dataset manifest (below)
//   DATA/samples/<id>.x.npy     X, uint8 [4, S, S]: round(255 · maps), DESIGN.md §3 channel order
//                               (io/maps_io.h, the one x.npy format)
//   DATA/samples/<id>.y.npy     Y, int8 [3, D, H, W]: round(127 · unit direction), 0 outside hair
//   DATA/previews/<id>.png      optional previews
//
// Every file loads with plain `numpy.load`; the manifest is plain JSON:
//   { "format": "hairgan-dataset", "version": 1, "preset": "cpu", "image_size": 512,
//     "volume_shape": [3, 48, 64, 64], "box": {"origin": [...], "size": [...]},
//     "seed": 1, "poses_per_hairstyle": 12, "shard": {"index": 0, "count": 1},
//     "split_fractions": {"val": 0.1, "test": 0.1},
//     "orient": {"quadrature": false, "mask_fill_sigma": 0, "min_iterations": 3,
//                "max_iterations": 5},
//     "samples": [ {"id": "h0001_m0_p03", "hairstyle": "h0001", "mirror": false, "pose": 3,
//                   "split": "train", "x": "samples/h0001_m0_p03.x.npy",
//                   "y": "samples/h0001_m0_p03.y.npy", "rotation_deg": [rx, ry, rz],
//                   "orient_iterations": 4, "seed": 1234567}, ... ] }
// The split is decided by hairstyle (a mirrored copy shares its original's split), never by pose,
// so no test hairstyle is seen in training under another pose.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hairgan/core/types.h"
#include "hairgan/dataset/orient_recipe.h"

namespace hairgan {

struct SampleRecord {
  std::string id;         // unique within the dataset; also the file stem
  std::string hairstyle;  // source hairstyle name (split key)
  bool mirror = false;    // hairstyle mirrored x → −x before posing
  int pose = 0;           // pose index within the hairstyle
  std::string split;      // "train", "val" or "test"
  std::string x_path;     // relative to the dataset folder
  std::string y_path;
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();  // about X, Y, Z through the box centre
  int orient_iterations = 3;
  uint64_t seed = 0;  // seed of everything random in this sample (render look, iterations)
};

struct DatasetManifest {
  std::string preset;  // preset name (core/model_space.h)
  uint64_t seed = 0;
  int poses_per_hairstyle = 0;
  int shard_index = 0, shard_count = 1;
  double val_fraction = 0.1, test_fraction = 0.1;
  OrientRecipe orient;  // dataset/orient_recipe.h
  std::vector<SampleRecord> samples;

  // Samples of one split ("train", "val", "test"; "all" gives every sample), manifest order.
  std::vector<SampleRecord> Split(const std::string& split) const;
};

// Split of a hairstyle: a deterministic hash of (hairstyle, seed) mapped to [0, 1): below
// test_fraction → "test", below test + val → "val", else "train".
std::string SplitOfHairstyle(const std::string& hairstyle, uint64_t seed, double val_fraction,
                             double test_fraction);

// Reads DATA/manifest.json; throws IoError / FormatError naming the file and the field.
DatasetManifest ReadManifest(const std::string& dataset_dir);
// Writes DATA/manifest.json atomically.
void WriteManifest(const std::string& dataset_dir, const DatasetManifest& manifest);
// The same for any manifest file (shards write DATA/manifest.shard-III-of-NNN.json).
DatasetManifest ReadManifestFile(const std::string& path);
void WriteManifestFile(const std::string& path, const DatasetManifest& manifest);
// File name of a shard's manifest: "manifest.json" when shard_count is 1, else
// "manifest.shard-III-of-NNN.json" (1-based III).
std::string ManifestFileName(int shard_index, int shard_count);
// Joins shard manifests of one dataset: same preset, seed, poses and orientation recipe required
// (InvalidArgument otherwise); samples are ordered by id, duplicates (same id) must be identical
// and are kept once.
DatasetManifest MergeManifests(const std::vector<DatasetManifest>& shards);

// min(count, size) indices spread evenly over [0, size): floor(i·size/n), i = 0 .. n−1. Manifests
// are sorted by sample id, so the first n samples of a split are a few hairstyles in all their
// poses; a validation or --limit subset takes these instead.
std::vector<int64_t> EvenlySpacedIndices(int64_t size, int64_t count);

// Writes X and Y of a sample (quantised as in the header comment), each atomically. `x` is
// [4, S, S] in [0, 1]; `y` is [3, D, H, W].
void WriteSample(const std::string& dataset_dir, const SampleRecord& record, const Maps& x,
                 const Volume& y);
// True when both files of the sample exist and have the expected shapes (a resumed run skips it).
bool SampleComplete(const std::string& dataset_dir, const SampleRecord& record, int image_size,
                    int depth, int height, int width);
// Reads X as floats in [0, 1] ([4, S, S], io/maps_io.h ReadMapsNpy) and Y as floats (÷ 127,
// [3, D, H, W]).
Maps ReadSampleX(const std::string& dataset_dir, const SampleRecord& record);
Volume ReadSampleY(const std::string& dataset_dir, const SampleRecord& record);

}  // namespace hairgan
