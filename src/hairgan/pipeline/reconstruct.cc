#include "hairgan/pipeline/reconstruct.h"

#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/npy.h"
#include "hairgan/core/shipped_files.h"
#include "hairgan/core/threads.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/net/inference.h"
#include "hairgan/orient/direction.h"
#include "hairgan/render/contact_sheet.h"
#include "hairgan/render/render.h"
#include "hairgan/render/views.h"
#include "hairgan/viewer/viewer.h"
#if HAIRGAN_HAS_VDB
#include "hairgan/io/volume_vdb.h"
#endif

namespace hairgan {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDefaultModelName = "hairgan-cpu.pt";

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One channel of X as a grey picture.
Image MapChannel(const Maps& x, int channel) {
  Image image(x.width, x.height, 1);
  for (int v = 0; v < x.height; ++v)
    for (int u = 0; u < x.width; ++u) image.at(u, v) = x.at(channel, v, u);
  return image;
}

Image Rgb(const Image& image) {
  if (image.channels == 3) return image;
  Image out(image.width, image.height, 3);
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u)
      for (int c = 0; c < 3; ++c) out.at(u, v, c) = image.at(u, v, std::min(c, image.channels - 1));
  return out;
}

nlohmann::json StatsJson(const HairModel& hair) {
  int64_t points = 0, strands = 0;
  for (const Strand& s : hair.strands) {
    if (s.size() < 2) continue;
    ++strands;
    points += static_cast<int64_t>(s.size());
  }
  return {{"strands", strands}, {"points", points}};
}

}  // namespace

void ReconstructOptions::Check() const {
  photo.Check();
  synthesis.Check();
}

void OutputOptions::Check() const {
  CheckArgument(preview_size >= 64 && preview_size <= 2048,
                "preview size must be in 64 .. 2048, got " + std::to_string(preview_size));
  const std::vector<std::string> known = WritableStrandExtensions();
  for (const std::string& f : strand_formats) {
    CheckArgument(std::find(known.begin(), known.end(), f) != known.end(),
                  "unknown strand format '" + f + "'");
  }
}

std::vector<std::string> DefaultModelCandidates() {
  return ShippedFileCandidates(std::string("models/") + kDefaultModelName, "HAIRGAN_MODEL");
}

std::string DefaultModelPath() {
  const std::vector<std::string> candidates = DefaultModelCandidates();
  const std::string found = FindShippedFile(candidates);
  if (!found.empty()) return found;
  return candidates.empty() ? std::string("models/") + kDefaultModelName : candidates.front();
}

std::string BlenderImportScriptPath() {
  return FindShippedFile(ShippedFileCandidates("scripts/blender_import_hair.py"));
}

std::string BlenderCommand(const OutputOptions& options, const std::string& output_dir,
                           const std::string& script) {
  const auto& formats = options.strand_formats;
  const auto writes = [&](const char* ext) {
    return std::find(formats.begin(), formats.end(), ext) != formats.end();
  };
  const char* hair = writes(".data") ? "hair.data" : writes(".hair") ? "hair.hair" : nullptr;
  if (script.empty() || !hair) return "";
  // A word as a POSIX shell reads it: as is when it holds only safe characters, else quoted.
  const auto quote = [](const std::string& word) {
    const bool safe = !word.empty() && word.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_./+-=:,@%") == std::string::npos;
    if (safe) return word;
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
  };
  std::string command =
      "blender --python " + quote(script) + " -- " + quote((fs::path(output_dir) / hair).string());
  if (options.write_bust)
    command += " --bust " + quote((fs::path(output_dir) / "bust.obj").string());
  return command;
}

net::LoadedGenerator LoadModelForReconstruction(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw InvalidArgument("model file not found: " + path +
                          " (pass --model FILE, a generator written by `hairgan train`)");
  }
  return net::LoadGenerator(path);
}

namespace {

// Checks the options and that the maps fit `preset`; the result holds the photo and its timings.
Reconstruction StartReconstruction(const ReconstructOptions& options, PhotoResult photo,
                                   const Preset& preset, const std::string& preset_role) {
  options.Check();
  CheckArgument(photo.x.width == preset.image_size && photo.x.channels == 4,
                "maps X are " + std::to_string(photo.x.width) + "², " + preset_role + " (" +
                    preset.name + ") expects " + std::to_string(preset.image_size) + "²");
  Reconstruction r(std::move(photo));
  r.preset = preset;
  for (const auto& [stage, seconds] : r.photo.timings) r.timings.push_back({stage, seconds});
  return r;
}

}  // namespace

Reconstruction ReconstructFromMaps(const ReconstructOptions& options, PhotoResult photo,
                                   const net::LoadedGenerator& generator) {
  Reconstruction r =
      StartReconstruction(options, std::move(photo), generator.preset, "the model's preset");

  auto start = std::chrono::steady_clock::now();
  at::set_num_threads(ThreadCount());
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor in = net::TensorFromMaps(r.photo.x);
    net::Generator g = generator.generator;  // shares the module
    r.volume = net::VolumeFromTensor(net::FastGeneratorForward(g, in, options.forward));
  }
  r.timings.push_back({"generator", SecondsSince(start)});
  SynthesizeReconstruction(options, "the network's output volume", &r);
  return r;
}

Reconstruction ReconstructFromVolume(const ReconstructOptions& options, PhotoResult photo,
                                     Volume volume, const Preset& preset) {
  Reconstruction r = StartReconstruction(options, std::move(photo), preset, "preset");
  r.volume = std::move(volume);
  SynthesizeReconstruction(options, "the given volume", &r);
  return r;
}

void SynthesizeReconstruction(const ReconstructOptions& options, const std::string& volume_name,
                              Reconstruction* out) {
  Reconstruction& r = *out;
  const auto start = std::chrono::steady_clock::now();
  SynthesisResult synthesis =
      SynthesizeHair(options.synthesis, r.volume, r.photo.posed_bust, &r.photo.x, volume_name);
  r.hair = std::move(synthesis.hair);
  r.growth = synthesis.stats;
  r.deform = synthesis.deform_stats;
  CheckArgument(!r.hair.strands.empty(),
                volume_name + " covers no part of the scalp: no strand could grow");
  r.timings.push_back({"synthesis", SecondsSince(start)});
}

PhotoOptions PhotoOptionsForModel(const PhotoOptions& options,
                                  const net::LoadedGenerator& generator,
                                  const std::string& model_path) {
  PhotoOptions out = options;
  out.preset = generator.preset.name;
  const OrientRecipe recipe = generator.meta.contains("orient")
                                  ? OrientRecipeFromJson(generator.meta["orient"], model_path)
                                  : OrientRecipe();
  out.orient = ApplyOrientRecipe(recipe, out.orient);
  return out;
}

Reconstruction Reconstruct(const ReconstructOptions& options, const std::string& photo_path,
                           const Bust& bust) {
  options.Check();
  const std::string model_path =
      options.model_path.empty() ? DefaultModelPath() : options.model_path;
  auto start = std::chrono::steady_clock::now();
  const net::LoadedGenerator generator = LoadModelForReconstruction(model_path);
  const double load_seconds = SecondsSince(start);
  const PhotoOptions photo_options = PhotoOptionsForModel(options.photo, generator, model_path);
  PhotoResult photo = PhotoToMaps(photo_options, photo_path, bust);
  photo.timings.insert(photo.timings.begin(), {"load model", load_seconds});
  Reconstruction r = ReconstructFromMaps(options, std::move(photo), generator);
  r.photo_path = photo_path;
  r.model_path = model_path;
  return r;
}

PhotoResult PhotoResultFromSample(const Maps& x, const Eigen::Vector3d& rotation_deg,
                                  const Bust& bust) {
  CheckArgument(x.channels == 4 && x.width == x.height, "sample maps must be [4, S, S]");
  PhotoResult r(bust);
  Pose pose;
  pose.angle_x_deg = rotation_deg.x();
  pose.angle_y_deg = rotation_deg.y();
  pose.angle_z_deg = rotation_deg.z();
  r.posed_bust = PoseBust(pose, bust);
  r.alignment.size = x.width;
  r.alignment.pose = pose;
  r.x = x;
  r.directions = DecodeMaps(x, &r.mask);  // mask: pixels with a direction in X
  r.aligned = DirectionColorView(r.directions, r.mask);
  r.face.face_count = 0;
  return r;
}

namespace {

// How views.png and the metrics' front and back renders are drawn: `size` pixels, the turned bust
// drawn, the strands in the photo's hair colour (MedianMaskedColor; RenderOptions' brown when the
// mask is empty).
RenderOptions PreviewRenderOptions(const Reconstruction& r, int size) {
  RenderOptions ro;
  ro.size = size;
  if (const auto color = MedianMaskedColor(r.photo.aligned, r.photo.mask)) ro.hair_color = *color;
  return ro;
}

}  // namespace

ReconstructionMetrics MeasureReconstruction(const Reconstruction& r) {
  ReconstructionMetrics m;
  const int s = r.photo.x.width;
  const Bust& turned = r.photo.posed_bust;
  // Front and back at S on the turned bust, which hides the hair behind it as the head does in the
  // photo and in X (drawing the bust changes no hair pixel: mask and directions are those of the
  // hair alone).
  const std::vector<RenderResult> seen =
      RenderViews(PreviewRenderOptions(r, s), r.hair, &turned, {View::kFront, View::kBack});
  const RenderResult& render = seen[0];
  std::vector<uint8_t> rendered(static_cast<size_t>(s) * s);
  std::vector<float> rdx(rendered.size()), rdy(rendered.size());
  for (size_t i = 0; i < rendered.size(); ++i) {
    rendered[i] = render.mask.pixels[i] > 0.5f;
    rdx[i] = render.direction.pixels[2 * i];
    rdy[i] = render.direction.pixels[2 * i + 1];
  }
  const DirectionField& photo_dirs = r.photo.directions;  // what X's channels 0–1 encode
  m.image = CompareImages(r.photo.mask, photo_dirs.dx, photo_dirs.dy, rendered, rdx, rdy);
  int64_t points = 0, inside = 0;
  for (const Strand& strand : r.hair.strands) {
    for (const Eigen::Vector3f& p : strand) {
      ++points;
      inside += turned.SignedDistance(p.cast<double>()) < -1e-4;  // roots sit on the scalp
    }
  }
  m.points_inside_bust = points ? double(inside) / points : 0.0;
  // Bare scalp inside the hair, seen from the front and the back.
  const ImageCamera camera(s);
  double brow_top = s;
  const std::vector<Eigen::Vector3d> landmarks = turned.Landmarks();
  for (int i = 17; i <= 26; ++i)
    brow_top = std::min(brow_top, camera.PointToPixel(landmarks[i]).y());
  m.scalp_holes_front =
      FindScalpHoles(seen[0].mask, seen[0].bust_mask, static_cast<int>(std::floor(brow_top)));
  m.scalp_holes_back = FindScalpHoles(seen[1].mask, seen[1].bust_mask);
  m.standing = CountStandingStrands(r.hair, turned.HeadCenter().y());
  m.front_view = seen[0].color;
  m.back_view = seen[1].color;
  return m;
}

std::vector<std::string> WriteReconstruction(const OutputOptions& options, const Reconstruction& r,
                                             const ReconstructionMetrics& metrics,
                                             const std::string& output_dir,
                                             std::vector<StageTime>* timings) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = fs::absolute(output_dir).lexically_normal();
  CheckArgument(!out.filename().empty(), "output folder '" + output_dir + "' has no name");
  CheckArgument(!fs::exists(out) || fs::is_directory(out),
                output_dir + ": exists and is not a folder");
  CheckArgument(!fs::exists(out) || fs::is_empty(out) || fs::exists(out / "report.json"),
                output_dir +
                    ": exists and holds files that are not a hairgan reconstruction "
                    "(no report.json); choose an empty or new folder");
  MakeDirectories(out.parent_path().string());
  const fs::path staging =
      out.parent_path() / ("." + out.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::remove_all(staging);
  MakeDirectories(staging.string());
  std::vector<std::string> names;
  try {
    auto path = [&](const std::string& name) {
      names.push_back(name);
      return (staging / name).string();
    };
    for (const std::string& ext : options.strand_formats)
      WriteHairModel(path("hair" + ext), r.hair);
    if (options.write_bust) WriteMeshObj(path("bust.obj"), r.photo.posed_bust.Mesh());
    WriteVolumeNpy(path("volume.npy"), r.volume, false);
#if HAIRGAN_HAS_VDB
    if (options.write_vdb) WriteVolumeVdb(path("volume.vdb"), r.volume);
#endif
    const int s = r.photo.x.width;
    WriteMapsNpy(path("x.npy"), r.photo.x);
    WritePng(path("aligned.png"), r.photo.aligned);
    WriteAlignedMaskPng(path("mask.png"), r.photo.mask, s);
    if (!r.photo.person.pixels.empty()) WritePng(path("person.png"), r.photo.person);
    const Image orientation = DirectionColorView(r.photo.directions, r.photo.mask);
    WritePng(path("orientation.png"), orientation);
    WritePng(path("confidence.png"), MapChannel(r.photo.x, 2));
    WritePng(path("depth.png"), MapChannel(r.photo.x, 3));
    WritePng(path("overlay.png"), TileImages({Rgb(r.photo.aligned), PhotoOverlay(r.photo)}));
    // The hair colour of the photo (the median inside the mask): the previews and the
    // interactive page draw the strands in it.
    const std::optional<Eigen::Vector3f> hair_color =
        MedianMaskedColor(r.photo.aligned, r.photo.mask);
    {
      const RenderOptions ro = PreviewRenderOptions(r, options.preview_size);
      const Bust& turned = r.photo.posed_bust;
      std::vector<Image> pictures;
      if (options.preview_size == s && metrics.front_view.width == s &&
          metrics.back_view.width == s) {  // MeasureReconstruction drew front and back like this
        const std::vector<RenderResult> sides =
            RenderViews(ro, r.hair, &turned, {View::kLeft, View::kRight});
        pictures = {metrics.front_view, sides[0].color, metrics.back_view, sides[1].color};
      } else {
        for (const RenderResult& v : RenderViews(
                 ro, r.hair, &turned, {View::kFront, View::kLeft, View::kBack, View::kRight}))
          pictures.push_back(v.color);
      }
      WritePng(path("views.png"), TileImages(pictures));
    }
    // The interactive page: the turned bust, the aligned photo as its backdrop, the hair in the
    // photo's hair colour.
    {
      ViewerOptions vo;
      const std::string photo_name = fs::path(r.photo_path).filename().string();
      vo.title = "hairgan: " + (photo_name.empty() ? std::string("reconstruction") : photo_name);
      vo.source = photo_name.empty() ? "" : photo_name + " (reconstruction)";
      if (hair_color) vo.hair_color = *hair_color;
      vo.head_center = r.photo.posed_bust.HeadCenter();
      vo.photo_path = (staging / "aligned.png").string();
      const TriangleMesh turned_mesh = r.photo.posed_bust.Mesh();
      WriteViewerPage(vo, r.hair, &turned_mesh, path("viewer.html"));
    }
    nlohmann::json report;
    report["photo"] = r.photo_path;
    report["model"] = r.model_path;
    report["preset"] = r.preset.name;
    report["faces_found"] = r.photo.face.face_count;
    const Alignment& a = r.photo.alignment;
    report["alignment"] = {
        {"scale", a.scale},
        {"translation_px", {a.translation.x(), a.translation.y()}},
        {"head_rotation_deg", {a.pose.angle_x_deg, a.pose.angle_y_deg, a.pose.angle_z_deg}},
        {"clamped", a.clamped},
        {"landmark_rms_px", a.landmark_rms_px}};
    report["mask_share"] = [&] {
      int64_t n = 0;
      for (uint8_t m : r.photo.mask) n += m != 0;
      return double(n) / std::max<size_t>(1, r.photo.mask.size());
    }();
    report["warnings"] = r.photo.warnings;
    report["strands"] = StatsJson(r.hair);
    report["hair_color_srgb"] =
        hair_color ? nlohmann::json{hair_color->x(), hair_color->y(), hair_color->z()}
                   : nlohmann::json();
    report["metrics"] = {{"silhouette_iou", metrics.image.silhouette_iou},
                         {"silhouette_precision", metrics.image.precision},
                         {"silhouette_recall", metrics.image.recall},
                         {"orientation_error_undirected_deg", metrics.image.undirected_angle_deg},
                         {"orientation_error_directed_deg", metrics.image.directed_angle_deg},
                         {"points_inside_bust", metrics.points_inside_bust},
                         {"scalp_hole_front_px", metrics.scalp_holes_front.largest},
                         {"scalp_hole_back_px", metrics.scalp_holes_back.largest},
                         {"standing_strands", metrics.standing.standing},
                         {"upper_head_strands", metrics.standing.upper_head_strands}};
    nlohmann::json stages = nlohmann::json::array();
    for (const StageTime& t : r.timings)
      stages.push_back({{"stage", t.stage}, {"seconds", t.seconds}});
    report["timings"] = stages;
    const std::string text = report.dump(2) + "\n";
    AtomicWrite(path("report.json"), [&](std::ostream& o) { o << text; });

    // Move the finished folder into place: a rename when `out` does not exist (or is empty); an
    // earlier reconstruction there is swapped out by two renames and then deleted.
    if (fs::exists(out) && fs::is_empty(out)) fs::remove(out);
    if (!fs::exists(out)) {
      fs::rename(staging, out);
    } else {
      const fs::path old =
          out.parent_path() / ("." + out.filename().string() + ".old-" + std::to_string(getpid()));
      fs::remove_all(old);
      fs::rename(out, old);
      fs::rename(staging, out);
      fs::remove_all(old);
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    throw;
  }
  if (timings) timings->push_back({"write", SecondsSince(start)});
  std::vector<std::string> written;
  for (const std::string& name : names) written.push_back((out / name).string());
  return written;
}

}  // namespace hairgan
