#include "hairgan/dataset/hairstyle_set.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/core/random.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/io/png.h"
#include "hairgan/io/usc_data.h"
#include "hairgan/render/contact_sheet.h"
#include "hairgan/render/render.h"
#include "hairgan/render/views.h"

namespace hairgan {

namespace fs = std::filesystem;

namespace {

std::string IndexedName(int k, const std::string& suffix) {
  char name[64];
  std::snprintf(name, sizeof name, "hairstyle_%05d%s", k, suffix.c_str());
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

}  // namespace

void HairstyleSetOptions::Check() const {
  CheckArgument(count >= 1, "--count must be ≥ 1 (got " + std::to_string(count) + ")");
  CheckArgument(strands >= 1, "--strands must be ≥ 1 (got " + std::to_string(strands) + ")");
  CheckArgument(points >= 2, "--points must be ≥ 2 (got " + std::to_string(points) + ")");
  CheckArgument(!output.empty(), "-o/--output is required");
  CheckArgument(preview_size >= 16 && preview_size <= 4096,
                "--preview-size must be in [16, 4096] (got " + std::to_string(preview_size) + ")");
  if (!family.empty()) ParseFamily(family);  // throws with the list of valid names
}

namespace {

// The options that decide a set's bytes (all of the manifest but its list). `count` is left out:
// a larger count extends a smaller one.
nlohmann::json SetHeader(const HairstyleSetOptions& options) {
  nlohmann::json header;
  header["generator"] = "hairgan hairstyles";
  header["seed"] = options.seed;
  header["strands"] = options.strands;
  header["points"] = options.points;
  header["family"] = options.family.empty() ? "mix" : options.family;
  header["mirror"] = options.mirror;
  header["preview"] = options.preview ? options.preview_size : 0;
  return header;
}

// The folder's resume record (kHairstyleResumeFile): written before the first hairstyle, it says
// which options the files already there were made with. Returns whether files of an interrupted run
// with the same options may be kept; throws InvalidArgument when the folder holds a set made with
// other options.
bool PrepareResume(const HairstyleSetOptions& options, const nlohmann::json& header) {
  const std::string record = options.output + "/" + kHairstyleResumeFile;
  if (fs::exists(record)) {
    const std::vector<uint8_t> bytes = ReadFileBytes(record);
    const nlohmann::json old = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (old == header) return true;
    throw InvalidArgument(options.output + " holds hairstyles made with other options (" + record +
                          ": " + old.dump() + "); write to another folder or delete it");
  }
  AtomicWrite(record, [&](std::ostream& out) { out << header.dump(2) << "\n"; });
  return false;
}

}  // namespace

HairstyleSetSummary WriteHairstyleSet(const HairstyleSetOptions& options) {
  options.Check();
  MakeDirectories(options.output);
  const Bust bust = Bust::Procedural();
  const nlohmann::json header = SetHeader(options);
  const bool resume = PrepareResume(options, header);
  nlohmann::json manifest = header;
  manifest.erase("preview");
  manifest["count"] = options.count;
  nlohmann::json& list = manifest["hairstyles"];
  list = nlohmann::json::array();
  HairstyleSetSummary summary;
  Progress progress("hairstyles", options.count, options.quiet);
  for (int k = 0; k < options.count; ++k) {
    Rng rng = Rng::ForTask(options.seed, static_cast<uint64_t>(k));
    HairstyleParams params = options.family.empty()
                                 ? SampleHairstyleParams(rng)
                                 : RandomHairstyleParams(ParseFamily(options.family), rng);
    params.strand_count = options.strands;
    params.points_per_strand = options.points;
    // When the last file written for hairstyle k exists, an interrupted run wrote all of its files
    // (each write is atomic), and they are kept.
    const std::string last = IndexedName(
        k, std::string(options.mirror ? "_mirror" : "") + (options.preview ? ".png" : ".data"));
    const bool done = resume && fs::exists(options.output + "/" + last);
    HairModel model;
    if (!done) model = GenerateHairstyle(params, bust);
    auto write = [&](const HairModel& m, const std::string& suffix, bool mirrored) {
      const std::string file = IndexedName(k, suffix + ".data");
      if (!done) WriteUscDataFile(options.output + "/" + file, m);
      ++summary.files;
      nlohmann::json entry;
      entry["index"] = k;
      entry["file"] = file;
      entry["family"] = FamilyName(params.family);
      entry["seed"] = params.seed;
      entry["mirrored"] = mirrored;
      entry["params"] = ToJson(params);
      if (options.preview) {
        const std::string png = IndexedName(k, suffix + ".png");
        if (!done) WritePng(options.output + "/" + png, Preview(m, bust, options.preview_size));
        entry["preview"] = png;
      }
      list.push_back(entry);
    };
    write(model, "", false);
    if (options.mirror) write(done ? model : MirrorHairModel(model), "_mirror", true);
    ++summary.hairstyles;
    summary.kept += done ? 1 : 0;
    progress.SetStatus(FamilyName(params.family));
    progress.Advance();
  }
  progress.Finish();
  summary.manifest = options.output + "/manifest.json";
  AtomicWrite(summary.manifest, [&](std::ostream& out) { out << manifest.dump(2) << "\n"; });
  return summary;
}

std::vector<std::string> ListHairstyleFiles(const std::string& dir) {
  std::vector<std::string> files;
  const fs::path manifest = fs::path(dir) / "manifest.json";
  if (fs::exists(manifest)) {
    const std::vector<uint8_t> bytes = ReadFileBytes(manifest.string());
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(bytes.begin(), bytes.end());
    } catch (const nlohmann::json::exception& e) {
      throw FormatError(manifest.string(), -1, std::string("not valid JSON: ") + e.what());
    }
    if (j.contains("hairstyles") && j["hairstyles"].is_array()) {
      for (const auto& e : j["hairstyles"]) {
        if (e.value("mirrored", false)) continue;
        const std::string file = e.value("file", "");
        if (file.empty())
          throw FormatError(manifest.string(), -1, "hairstyle entry without 'file'");
        files.push_back((fs::path(dir) / file).string());
      }
    }
  }
  if (files.empty()) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string ext = FileExtension(e.path().string());
      if (ext == ".data" || ext == ".hair") files.push_back(e.path().string());
    }
    if (ec) throw IoError(dir + ": cannot list folder: " + ec.message());
  }
  std::sort(files.begin(), files.end());
  CheckArgument(!files.empty(), dir + ": no hairstyles (.data / .hair files) found");
  return files;
}

}  // namespace hairgan
