#include "hairgan/eval/reference_mask.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"

namespace hairgan {
namespace {

using nlohmann::json;

Polygon2d ParsePolygon(const std::string& path, const json& value, const std::string& field) {
  if (!value.is_array() || value.size() < 3)
    throw FormatError(path, -1,
                      field + ": expected a polygon, an array of at least 3 [x, y] points");
  Polygon2d polygon;
  for (size_t i = 0; i < value.size(); ++i) {
    const json& p = value[i];
    const bool ok = p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number() &&
                    std::isfinite(p[0].get<double>()) && std::isfinite(p[1].get<double>());
    if (!ok)
      throw FormatError(path, -1,
                        field + "[" + std::to_string(i) +
                            "]: expected [x, y] with two finite numbers, got " + p.dump());
    polygon.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return polygon;
}

std::vector<Polygon2d> ParsePolygons(const std::string& path, const json& root,
                                     const std::string& field, bool required) {
  if (!root.contains(field)) {
    if (required) throw FormatError(path, -1, "missing field '" + field + "'");
    return {};
  }
  const json& list = root[field];
  if (!list.is_array())
    throw FormatError(path, -1, field + ": expected an array of polygons, got " + list.dump());
  std::vector<Polygon2d> polygons;
  for (size_t k = 0; k < list.size(); ++k)
    polygons.push_back(ParsePolygon(path, list[k], field + "[" + std::to_string(k) + "]"));
  return polygons;
}

std::string OptionalString(const std::string& path, const json& root, const std::string& field,
                           bool required) {
  if (!root.contains(field)) {
    if (required) throw FormatError(path, -1, "missing field '" + field + "'");
    return "";
  }
  if (!root[field].is_string())
    throw FormatError(path, -1, field + ": expected a string, got " + root[field].dump());
  return root[field].get<std::string>();
}

int PositiveInt(const std::string& path, const json& root, const std::string& field) {
  if (!root.contains(field)) throw FormatError(path, -1, "missing field '" + field + "'");
  const json& v = root[field];
  if (!v.is_number_integer() || v.get<int64_t>() <= 0 || v.get<int64_t>() > (1 << 16))
    throw FormatError(path, -1,
                      field + ": expected a whole number of pixels in 1 .. 65536, got " + v.dump());
  return v.get<int>();
}

}  // namespace

std::vector<uint8_t> RasterizePolygon(const Polygon2d& polygon, int width, int height) {
  CheckArgument(
      width >= 0 && height >= 0,
      "RasterizePolygon: negative size " + std::to_string(width) + " x " + std::to_string(height));
  std::vector<uint8_t> mask(static_cast<size_t>(width) * height, 0);
  const size_t n = polygon.size();
  if (n < 3) return mask;
  std::vector<double> crossings;
  for (int v = 0; v < height; ++v) {
    const double y = v + 0.5;
    crossings.clear();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = polygon[i];
      const Eigen::Vector2d& b = polygon[(i + 1) % n];
      // Half-open in y, so a vertex on the scanline is counted once by its two edges.
      if ((a.y() <= y) == (b.y() <= y)) continue;
      crossings.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(crossings.begin(), crossings.end());
    for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Pixel centres u + 0.5 in [x0, x1): u from ceil(x0 - 0.5) to ceil(x1 - 0.5) - 1.
      const double u0 = std::max(0.0, std::ceil(crossings[k] - 0.5));
      const double u1 = std::min(static_cast<double>(width), std::ceil(crossings[k + 1] - 0.5));
      for (int u = static_cast<int>(u0); u < static_cast<int>(u1); ++u)
        mask[static_cast<size_t>(v) * width + u] = 1;
    }
  }
  return mask;
}

std::vector<uint8_t> RasterizeReferenceMask(const ReferenceMask& reference) {
  const size_t n = static_cast<size_t>(reference.width) * reference.height;
  std::vector<uint8_t> mask(n, 0);
  for (const Polygon2d& p : reference.hair) {
    const std::vector<uint8_t> inside = RasterizePolygon(p, reference.width, reference.height);
    for (size_t i = 0; i < n; ++i) mask[i] |= inside[i];
  }
  for (const Polygon2d& p : reference.not_hair) {
    const std::vector<uint8_t> inside = RasterizePolygon(p, reference.width, reference.height);
    for (size_t i = 0; i < n; ++i)
      if (inside[i]) mask[i] = 0;
  }
  return mask;
}

ReferenceMask ReadReferenceMask(const std::string& json_path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(json_path);
  json root;
  try {
    root = json::parse(bytes.begin(), bytes.end());
  } catch (const json::parse_error& e) {
    throw FormatError(json_path, static_cast<int64_t>(e.byte),
                      std::string("invalid JSON: ") + e.what());
  }
  if (!root.is_object()) throw FormatError(json_path, 0, "expected a JSON object");
  ReferenceMask r;
  r.photo = OptionalString(json_path, root, "photo", true);
  r.package = OptionalString(json_path, root, "package", false);
  r.path = OptionalString(json_path, root, "path", false);
  r.licence = OptionalString(json_path, root, "licence", false);
  r.description = OptionalString(json_path, root, "description", false);
  r.width = PositiveInt(json_path, root, "width");
  r.height = PositiveInt(json_path, root, "height");
  r.hair = ParsePolygons(json_path, root, "hair", true);
  r.not_hair = ParsePolygons(json_path, root, "not_hair", false);
  return r;
}

}  // namespace hairgan
