#include "hairgan/viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/model_space.h"
#include "hairgan/viewer/viewer_geometry.h"
#include "hairgan/viewer/viewer_page_template.h"

namespace hairgan {

namespace {

void CheckColor(const char* field, const Eigen::Vector3f& c) {
  for (int i = 0; i < 3; ++i) {
    CheckArgument(std::isfinite(c[i]) && c[i] >= 0 && c[i] <= 1,
                  std::string("ViewerOptions.") + field + " has a component " +
                      std::to_string(c[i]) + " outside [0, 1]");
  }
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// JSON that may sit inside a <script> element: "<" only occurs inside strings, where \u003c reads
// the same, so no "</script>" can end the element early.
std::string ScriptSafeJson(const nlohmann::json& j) {
  const std::string text = j.dump();
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

// The template with each placeholder (which must occur exactly once) replaced by its value, in one
// pass, so a value that happens to contain a placeholder's text is left as it is.
std::string FillTemplate(const std::string& page,
                         const std::vector<std::pair<std::string, std::string>>& values) {
  std::vector<std::pair<size_t, size_t>> at;  // (position in page, index into values)
  for (size_t i = 0; i < values.size(); ++i) {
    const std::string& placeholder = values[i].first;
    const size_t found = page.find(placeholder);
    if (found == std::string::npos || page.find(placeholder, found + 1) != std::string::npos)
      throw Error("viewer page template: " + placeholder + " must occur exactly once");
    at.emplace_back(found, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  size_t done = 0;
  for (const auto& [position, i] : at) {
    out.append(page, done, position - done);
    out += values[i].second;
    done = position + values[i].first.size();
  }
  out.append(page, done, std::string::npos);
  return out;
}

struct PhotoFile {
  std::string mime;
  int width = 0, height = 0;
  std::vector<uint8_t> bytes;
};

uint32_t BigEndian(const std::vector<uint8_t>& b, size_t at, int count) {
  uint32_t v = 0;
  for (int i = 0; i < count; ++i) v = v << 8 | b[at + i];
  return v;
}

// The photo's bytes and size, from the PNG IHDR chunk or the JPEG start-of-frame marker.
PhotoFile ReadPhotoFile(const std::string& path) {
  PhotoFile photo;
  photo.bytes = ReadFileBytes(path);
  const std::vector<uint8_t>& b = photo.bytes;
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 24 && std::equal(kPng, kPng + 8, b.begin()) &&
      BigEndian(b, 12, 4) == 0x49484452) {
    photo.mime = "image/png";
    photo.width = static_cast<int>(BigEndian(b, 16, 4));
    photo.height = static_cast<int>(BigEndian(b, 20, 4));
  } else if (b.size() >= 4 && b[0] == 0xff && b[1] == 0xd8) {
    photo.mime = "image/jpeg";
    size_t at = 2;
    while (at + 9 <= b.size() && b[at] == 0xff) {
      const uint8_t marker = b[at + 1];
      if (marker == 0xff) {  // fill byte
        ++at;
        continue;
      }
      const bool start_of_frame =
          marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
      if (start_of_frame) {
        photo.height = static_cast<int>(BigEndian(b, at + 5, 2));
        photo.width = static_cast<int>(BigEndian(b, at + 7, 2));
        break;
      }
      at += 2 + BigEndian(b, at + 2, 2);
    }
    if (photo.width == 0)
      throw FormatError(path, static_cast<int64_t>(at), "JPEG without a frame header");
  } else {
    throw FormatError(path, 0, "not a PNG or JPEG file (the viewer backdrop must be one)");
  }
  if (photo.width <= 0 || photo.width != photo.height) {
    throw FormatError(path, -1,
                      "is " + std::to_string(photo.width) + " × " + std::to_string(photo.height) +
                          " px; the viewer backdrop must be a square image in the model-box "
                          "camera (a reconstruction's aligned.png)");
  }
  return photo;
}

nlohmann::json Vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json Vector(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

void ViewerOptions::Check() const {
  CheckColor("hair_color", hair_color);
  CheckColor("skin_color", skin_color);
  CheckColor("background", background);
  CheckArgument(head_center.allFinite(), "ViewerOptions.head_center must be finite");
  CheckArgument(bust_cell >= 0 && bust_cell <= 0.05,
                "ViewerOptions.bust_cell must be in [0, 0.05] m, got " + std::to_string(bust_cell));
  CheckArgument(quantum >= 1e-6 && quantum <= 1e-2,
                "ViewerOptions.quantum must be in [1e-6, 1e-2] m, got " + std::to_string(quantum));
}

std::string MakeViewerPage(const ViewerOptions& options, const HairModel& hair,
                           const TriangleMesh* bust_mesh, ViewerPageInfo* info) {
  options.Check();
  TriangleMesh simplified;
  if (bust_mesh && options.bust_cell > 0) {
    simplified = ClusterMeshVertices(*bust_mesh, options.bust_cell);
    bust_mesh = &simplified;
  }
  const ViewerGeometry g = EncodeViewerGeometry(hair, bust_mesh, options.quantum);
  nlohmann::json meta;
  meta["format"] = "hairgan-viewer/1";
  meta["title"] = options.title;
  meta["source"] = options.source;
  meta["strands"] = g.strands;
  meta["points"] = g.points;
  meta["quantum"] = g.quantum;
  meta["origin"] = Vector(g.origin);
  meta["sections"] = nlohmann::json::object();
  for (const auto& [name, range] : g.sections) meta["sections"][name] = {range.first, range.second};
  meta["bust"] = bust_mesh ? nlohmann::json{{"vertices", g.bust_vertices},
                                            {"faces", g.bust_faces},
                                            {"index_bytes", g.index_bytes}}
                           : nlohmann::json();
  meta["box"] = {{"min", Vector(ModelBox::Origin())}, {"max", Vector(ModelBox::Max())}};
  meta["hair_color"] = Vector(options.hair_color);
  meta["skin_color"] = Vector(options.skin_color);
  meta["background"] = Vector(options.background);
  meta["head_center"] = Vector(options.head_center);

  std::string photo_element;
  meta["photo"] = nullptr;
  if (!options.photo_path.empty()) {
    const PhotoFile photo = ReadPhotoFile(options.photo_path);
    meta["photo"] = {{"width", photo.width}, {"height", photo.height}};
    photo_element = "<img id=\"hairgan-photo\" alt=\"\" hidden src=\"data:" + photo.mime +
                    ";base64," + EncodeBase64(photo.bytes.data(), photo.bytes.size()) + "\">";
  }

  const std::string page = FillTemplate(
      std::string(reinterpret_cast<const char*>(kViewerPageTemplate), kViewerPageTemplateSize),
      {{"{{TITLE}}", HtmlEscape(options.title)},
       {"{{META}}", ScriptSafeJson(meta)},
       {"{{GEOMETRY}}", EncodeBase64(g.bytes.data(), g.bytes.size())},
       {"{{PHOTO}}", photo_element}});
  if (info) {
    info->bytes = static_cast<int64_t>(page.size());
    info->strands = g.strands;
    info->points = g.points;
    info->wide_strands = g.wide_strands;
    info->bust_faces = g.bust_faces;
    info->quantum = g.quantum;
    info->photo = !options.photo_path.empty();
  }
  return page;
}

ViewerPageInfo WriteViewerPage(const ViewerOptions& options, const HairModel& hair,
                               const TriangleMesh* bust_mesh, const std::string& path) {
  ViewerPageInfo info;
  const std::string page = MakeViewerPage(options, hair, bust_mesh, &info);
  AtomicWrite(path, [&](std::ostream& out) { out.write(page.data(), page.size()); });
  return info;
}

std::optional<Eigen::Vector3f> MedianMaskedColor(const Image& image,
                                                 const std::vector<uint8_t>& mask) {
  CheckArgument(image.channels >= 1 && image.channels <= 4, "MedianMaskedColor: the image has " +
                                                                std::to_string(image.channels) +
                                                                " channels, expected 1 to 4");
  CheckArgument(mask.size() == static_cast<size_t>(image.width) * image.height,
                "MedianMaskedColor: the mask has " + std::to_string(mask.size()) +
                    " pixels, the image " + std::to_string(image.width) + " × " +
                    std::to_string(image.height));
  std::vector<float> channel[3];
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      if (!mask[static_cast<size_t>(v) * image.width + u]) continue;
      for (int c = 0; c < 3; ++c) channel[c].push_back(image.at(u, v, image.channels >= 3 ? c : 0));
    }
  }
  if (channel[0].empty()) return std::nullopt;
  Eigen::Vector3f median;
  for (int c = 0; c < 3; ++c) {
    std::vector<float>& values = channel[c];
    const size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + mid, values.end());
    float m = values[mid];
    if (values.size() % 2 == 0)  // mean of the two middle values
      m = 0.5f * (m + *std::max_element(values.begin(), values.begin() + mid));
    median[c] = std::clamp(m, 0.0f, 1.0f);
  }
  return median;
}

}  // namespace hairgan
