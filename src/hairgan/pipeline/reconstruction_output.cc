#include "hairgan/pipeline/reconstruction_output.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/shipped_files.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/core/threads.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/io/volume_npy.h"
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

nlohmann::json MetricsJson(const ReconstructionMetrics& m) {
  return {{"silhouette_iou", m.image.silhouette_iou},
          {"silhouette_precision", m.image.precision},
          {"silhouette_recall", m.image.recall},
          {"orientation_error_undirected_deg", m.image.undirected_angle_deg},
          {"orientation_error_directed_deg", m.image.directed_angle_deg},
          {"points_inside_bust", m.points_inside_bust},
          {"scalp_hole_front_px", m.scalp_holes_front.largest},
          {"scalp_hole_back_px", m.scalp_holes_back.largest},
          {"standing_strands", m.standing.standing},
          {"upper_head_strands", m.standing.upper_head_strands}};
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

std::vector<std::string> WriteReconstruction(const OutputOptions& options, const Reconstruction& r,
                                             const ReconstructionMetrics& metrics,
                                             const std::string& output_dir,
                                             std::vector<StageTime>* timings) {
  options.Check();
  const Stopwatch stopwatch;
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
    // The views of views.png that MeasureReconstruction did not draw render on the worker threads
    // while the files before views.png are written here (in turn, with --threads 1).
    const int s = r.photo.x.width;
    const TriangleMesh turned_mesh = r.photo.posed_bust.Mesh();
    const RenderOptions preview = PreviewRenderOptions(r, options.preview_size);
    const bool reuse = options.preview_size == s && metrics.front_view.width == s &&
                       metrics.back_view.width == s;  // measured front and back, drawn like this
    std::future<std::vector<RenderResult>> rendering =
        std::async(ThreadCount() > 1 ? std::launch::async : std::launch::deferred, [&] {
          const std::vector<View> views =
              reuse ? std::vector<View>{View::kLeft, View::kRight}
                    : std::vector<View>{View::kFront, View::kLeft, View::kBack, View::kRight};
          return RenderViews(preview, r.hair, &turned_mesh, views);
        });
    for (const std::string& ext : options.strand_formats)
      WriteHairModel(path("hair" + ext), r.hair);
    if (options.write_bust) WriteMeshObj(path("bust.obj"), turned_mesh);
    WriteVolumeNpy(path("volume.npy"), r.volume, false);
#if HAIRGAN_HAS_VDB
    if (options.write_vdb) WriteVolumeVdb(path("volume.vdb"), r.volume);
#endif
    WriteMapsNpy(path("x.npy"), r.photo.x);
    WritePng(path("aligned.png"), r.photo.aligned);
    WriteAlignedMaskPng(path("mask.png"), r.photo.mask, s);
    if (!r.photo.person.pixels.empty()) WritePng(path("person.png"), r.photo.person);
    const Image orientation = DirectionColorView(r.photo.directions, r.photo.mask);
    WritePng(path("orientation.png"), orientation);
    WritePng(path("confidence.png"), MapChannel(r.photo.x, 2));
    WritePng(path("depth.png"), MapChannel(r.photo.x, 3));
    WritePng(path("overlay.png"), TileImages({Rgb(r.photo.aligned), PhotoOverlay(r.photo)}));
    // The hair colour of the photo (the median inside the mask and the photo): the previews and
    // the interactive page draw the strands in it.
    const std::optional<Eigen::Vector3f> hair_color = PhotoHairColor(r.photo);
    {
      const std::vector<RenderResult> rendered = rendering.get();
      std::vector<Image> pictures;
      if (reuse) {
        pictures = {metrics.front_view, rendered[0].color, metrics.back_view, rendered[1].color};
      } else {
        for (const RenderResult& v : rendered) pictures.push_back(v.color);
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
    const CraniumFit& cranium = r.photo.cranium;
    report["cranium"] = {{"width_scale", cranium.scale},
                         {"shift_m", cranium.shift_m},
                         {"hair_on_bust", cranium.hair_on_bust},
                         {"rows_measured", cranium.rows_measured},
                         {"margin_right_m", cranium.margin_right_m},
                         {"margin_left_m", cranium.margin_left_m}};
    report["strands"] = StatsJson(r.hair);
    const CrownCoverStats& c = r.scalp_cover;
    report["scalp_cover"] = {
        {"probes", c.probes},     {"covered", c.covered},
        {"enclosed", c.enclosed}, {"top_covered_fraction", c.TopCoveredFraction()},
        {"back", c.back},         {"seen", c.seen}};
    report["hair_color_srgb"] =
        hair_color ? nlohmann::json{hair_color->x(), hair_color->y(), hair_color->z()}
                   : nlohmann::json();
    report["metrics"] = MetricsJson(metrics);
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
  if (timings) timings->push_back({"write", stopwatch.Seconds()});
  std::vector<std::string> written;
  for (const std::string& name : names) written.push_back((out / name).string());
  return written;
}

}  // namespace hairgan
