#include "hairgan/dataset/samples.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/npy.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/volume_npy.h"

namespace hairgan {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<SampleRecord> DatasetManifest::Split(const std::string& split) const {
  std::vector<SampleRecord> out;
  for (const SampleRecord& r : samples) {
    if (split == "all" || r.split == split) out.push_back(r);
  }
  return out;
}

std::string SplitOfHairstyle(const std::string& hairstyle, uint64_t seed, double val_fraction,
                             double test_fraction) {
  // FNV-1a over the name, mixed with the seed (SplitMix64 finaliser): stable across platforms.
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : hairstyle) h = (h ^ c) * 1099511628211ULL;
  h ^= seed + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  h ^= h >> 31;
  const double u = (h >> 11) * 0x1.0p-53;
  if (u < test_fraction) return "test";
  if (u < test_fraction + val_fraction) return "val";
  return "train";
}

namespace {

const std::string kManifestName = "manifest.json";

template <typename T>
T Field(const json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) throw FormatError(path, -1, "missing field '" + key + "'");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception& e) {
    throw FormatError(path, -1, "field '" + key + "' has the wrong type: " + e.what());
  }
}

json ToJson(const SampleRecord& r) {
  return {{"id", r.id},
          {"hairstyle", r.hairstyle},
          {"mirror", r.mirror},
          {"pose", r.pose},
          {"split", r.split},
          {"x", r.x_path},
          {"y", r.y_path},
          {"rotation_deg", {r.rotation_deg.x(), r.rotation_deg.y(), r.rotation_deg.z()}},
          {"orient_iterations", r.orient_iterations},
          {"seed", r.seed}};
}

SampleRecord RecordFromJson(const json& j, const std::string& path) {
  SampleRecord r;
  r.id = Field<std::string>(j, "id", path);
  r.hairstyle = Field<std::string>(j, "hairstyle", path);
  r.mirror = Field<bool>(j, "mirror", path);
  r.pose = Field<int>(j, "pose", path);
  r.split = Field<std::string>(j, "split", path);
  r.x_path = Field<std::string>(j, "x", path);
  r.y_path = Field<std::string>(j, "y", path);
  const auto rot = Field<std::vector<double>>(j, "rotation_deg", path);
  if (rot.size() != 3)
    throw FormatError(path, -1, "sample " + r.id + ": rotation_deg needs 3 values");
  r.rotation_deg = {rot[0], rot[1], rot[2]};
  r.orient_iterations = Field<int>(j, "orient_iterations", path);
  r.seed = Field<uint64_t>(j, "seed", path);
  if (r.split != "train" && r.split != "val" && r.split != "test") {
    throw FormatError(path, -1, "sample " + r.id + ": unknown split '" + r.split + "'");
  }
  return r;
}

bool SameRecord(const SampleRecord& a, const SampleRecord& b) { return ToJson(a) == ToJson(b); }

}  // namespace

std::string ManifestFileName(int shard_index, int shard_count) {
  if (shard_count <= 1) return kManifestName;
  char name[64];
  std::snprintf(name, sizeof(name), "manifest.shard-%03d-of-%03d.json", shard_index + 1,
                shard_count);
  return name;
}

void WriteManifest(const std::string& dir, const DatasetManifest& m) {
  WriteManifestFile((fs::path(dir) / kManifestName).string(), m);
}

DatasetManifest ReadManifest(const std::string& dir) {
  return ReadManifestFile((fs::path(dir) / kManifestName).string());
}

void WriteManifestFile(const std::string& path, const DatasetManifest& m) {
  const Preset& p = GetPreset(m.preset);
  const Eigen::Vector3d o = ModelBox::Origin(), s = ModelBox::Size();
  json j = {{"format", "hairgan-dataset"},
            {"version", 1},
            {"preset", m.preset},
            {"image_size", p.image_size},
            {"volume_shape", {3, p.depth, p.height, p.width}},
            {"box", {{"origin", {o.x(), o.y(), o.z()}}, {"size", {s.x(), s.y(), s.z()}}}},
            {"seed", m.seed},
            {"poses_per_hairstyle", m.poses_per_hairstyle},
            {"shard", {{"index", m.shard_index}, {"count", m.shard_count}}},
            {"split_fractions", {{"val", m.val_fraction}, {"test", m.test_fraction}}},
            {"orient", ToJson(m.orient)},
            {"samples", json::array()}};
  for (const SampleRecord& r : m.samples) j["samples"].push_back(ToJson(r));
  const std::string text = j.dump(1);
  AtomicWrite(path, [&](std::ostream& out) { out << text << "\n"; });
}

DatasetManifest ReadManifestFile(const std::string& path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path);
  json j;
  try {
    j = json::parse(bytes.begin(), bytes.end());
  } catch (const json::parse_error& e) {
    throw FormatError(path, static_cast<int64_t>(e.byte), "not valid JSON");
  }
  if (!j.is_object() || j.value("format", "") != "hairgan-dataset") {
    throw FormatError(path, -1, "not a hairgan dataset manifest (format != hairgan-dataset)");
  }
  DatasetManifest m;
  m.preset = Field<std::string>(j, "preset", path);
  try {
    GetPreset(m.preset);
  } catch (const InvalidArgument& e) {
    throw FormatError(path, -1, e.what());
  }
  m.seed = Field<uint64_t>(j, "seed", path);
  m.poses_per_hairstyle = Field<int>(j, "poses_per_hairstyle", path);
  if (j.contains("shard")) {
    m.shard_index = Field<int>(j["shard"], "index", path);
    m.shard_count = Field<int>(j["shard"], "count", path);
  }
  if (j.contains("split_fractions")) {
    m.val_fraction = Field<double>(j["split_fractions"], "val", path);
    m.test_fraction = Field<double>(j["split_fractions"], "test", path);
  }
  if (j.contains("orient")) m.orient = OrientRecipeFromJson(j["orient"], path);
  const json& samples = j.contains("samples") ? j["samples"] : json();
  if (!samples.is_array()) throw FormatError(path, -1, "field 'samples' must be an array");
  for (const json& s : samples) m.samples.push_back(RecordFromJson(s, path));
  return m;
}

std::vector<int64_t> EvenlySpacedIndices(int64_t size, int64_t count) {
  const int64_t n = std::max<int64_t>(0, std::min(size, count));
  std::vector<int64_t> out(n);
  for (int64_t i = 0; i < n; ++i) out[i] = i * size / n;
  return out;
}

DatasetManifest MergeManifests(const std::vector<DatasetManifest>& shards) {
  CheckArgument(!shards.empty(), "dataset merge: no shards given");
  DatasetManifest out = shards.front();
  out.samples.clear();
  out.shard_index = 0;
  out.shard_count = 1;
  std::map<std::string, SampleRecord> by_id;
  for (const DatasetManifest& s : shards) {
    CheckArgument(s.preset == out.preset, "dataset merge: shards have different presets (" +
                                              out.preset + " vs " + s.preset + ")");
    CheckArgument(s.seed == out.seed, "dataset merge: shards have different seeds");
    CheckArgument(s.poses_per_hairstyle == out.poses_per_hairstyle,
                  "dataset merge: shards have different poses per hairstyle");
    CheckArgument(s.orient == out.orient,
                  "dataset merge: shards have different orientation recipes (" +
                      ToJson(out.orient).dump() + " vs " + ToJson(s.orient).dump() + ")");
    for (const SampleRecord& r : s.samples) {
      auto it = by_id.find(r.id);
      if (it == by_id.end()) {
        by_id.emplace(r.id, r);
      } else {
        CheckArgument(SameRecord(it->second, r),
                      "dataset merge: sample " + r.id + " differs between shards");
      }
    }
  }
  for (auto& [id, r] : by_id) out.samples.push_back(r);
  return out;
}

void WriteSample(const std::string& dir, const SampleRecord& r, const Maps& x, const Volume& y) {
  CheckArgument(x.channels == 4 && x.height == x.width, "sample " + r.id + ": X must be [4, S, S]");
  CheckArgument(y.channels == 3, "sample " + r.id + ": Y must be [3, D, H, W]");
  const fs::path x_path = fs::path(dir) / r.x_path, y_path = fs::path(dir) / r.y_path;
  MakeDirectories(x_path.parent_path().string());
  MakeDirectories(y_path.parent_path().string());
  // Y first, X last: SampleComplete checks both, so an interrupted write is redone on resume.
  WriteVolumeNpy(y_path.string(), y, /*int8=*/true);
  WriteMapsNpy(x_path.string(), x);
}

bool SampleComplete(const std::string& dir, const SampleRecord& r, int s, int d, int h, int w) {
  try {
    const NpyArray x = ReadNpy((fs::path(dir) / r.x_path).string());
    const NpyArray y = ReadNpy((fs::path(dir) / r.y_path).string());
    return x.type == NpyType::kUint8 && x.shape == std::vector<int64_t>{4, s, s} &&
           y.type == NpyType::kInt8 && y.shape == std::vector<int64_t>{3, d, h, w};
  } catch (const Error&) {
    return false;
  }
}

Maps ReadSampleX(const std::string& dir, const SampleRecord& r) {
  return ReadMapsNpy((fs::path(dir) / r.x_path).string());
}

Volume ReadSampleY(const std::string& dir, const SampleRecord& r) {
  const std::string path = (fs::path(dir) / r.y_path).string();
  Volume y = ReadVolumeNpy(path);
  if (y.channels != 3) throw FormatError(path, -1, "sample Y must have 3 channels");
  return y;
}

}  // namespace hairgan
