#include "hairgan/io/strand_export.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/byte_io.h"
#include "hairgan/io/model_check.h"

namespace hairgan {

namespace {

// Appends the shortest decimal form of v that reads back to the same float.
void AppendFloat(std::string* out, float v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  out->append(buf, result.ptr);
}

void AppendInt(std::string* out, int64_t v) {
  char buf[24];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  out->append(buf, result.ptr);
}

// Appends "x y z\n" (shortest round-trip decimals), the vertex line of the ASCII .ply and, after
// a "v " prefix, of the .obj writer.
void AppendPointLine(std::string* out, const Eigen::Vector3f& p) {
  AppendFloat(out, p.x());
  *out += ' ';
  AppendFloat(out, p.y());
  *out += ' ';
  AppendFloat(out, p.z());
  *out += '\n';
}

void WriteString(const std::string& path, const std::string& text) {
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

// Strands with ≥ 2 points and their total point count.
int64_t DrawnPointCount(const HairModel& model, int64_t* strands) {
  int64_t points = 0, count = 0;
  for (const Strand& s : model.strands) {
    if (s.size() < 2) continue;
    ++count;
    points += static_cast<int64_t>(s.size());
  }
  *strands = count;
  return points;
}

}  // namespace

void UsdaWriteOptions::Check() const {
  CheckArgument(root_width_m > 0 && root_width_m <= 0.01,
                "usda root width " + std::to_string(root_width_m) + " m is outside (0, 0.01]");
  CheckArgument(tip_width_m > 0 && tip_width_m <= 0.01,
                "usda tip width " + std::to_string(tip_width_m) + " m is outside (0, 0.01]");
  for (float c : color)
    CheckArgument(c >= 0 && c <= 1, "usda display colour component outside [0, 1]");
}

void WriteUsda(const std::string& path, const HairModel& model, const UsdaWriteOptions& options) {
  options.Check();
  io_internal::CheckModelForWriting(model, path, 0);
  int64_t curves = 0;
  const int64_t points = DrawnPointCount(model, &curves);
  const bool per_vertex = options.root_width_m != options.tip_width_m;
  std::string t;
  t.reserve(static_cast<size_t>(points) * (per_vertex ? 48 : 36) + static_cast<size_t>(curves) * 5 +
            1024);
  t += "#usda 1.0\n(\n    defaultPrim = \"hair\"\n";
  t += "    doc = \"hairgan strand hair model: ";
  AppendInt(&t, curves);
  t += " strands, ";
  AppendInt(&t, points);
  t += " points; model space (metres, y up, +z towards the camera), root first\"\n";
  t += "    metersPerUnit = 1\n    upAxis = \"Y\"\n)\n\n";
  t += "def Xform \"hair\"\n{\n    def BasisCurves \"strands\"\n    {\n";
  t += "        uniform token type = \"linear\"\n        uniform token wrap = \"nonperiodic\"\n";
  t += "        int[] curveVertexCounts = [";
  bool first = true;
  for (const Strand& s : model.strands) {
    if (s.size() < 2) continue;
    if (!first) t += ", ";
    first = false;
    AppendInt(&t, static_cast<int64_t>(s.size()));
  }
  t += "]\n        point3f[] points = [";
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  first = true;
  for (const Strand& s : model.strands) {
    if (s.size() < 2) continue;
    for (const Eigen::Vector3f& p : s) {
      t += first ? "(" : ", (";
      first = false;
      AppendFloat(&t, p.x());
      t += ", ";
      AppendFloat(&t, p.y());
      t += ", ";
      AppendFloat(&t, p.z());
      t += ')';
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  t += "]\n        float[] widths = [";
  if (per_vertex) {
    first = true;
    for (const Strand& s : model.strands) {
      if (s.size() < 2) continue;
      for (size_t i = 0; i < s.size(); ++i) {
        const double u = static_cast<double>(i) / static_cast<double>(s.size() - 1);
        if (!first) t += ", ";
        first = false;
        AppendFloat(&t, static_cast<float>(options.root_width_m +
                                           u * (options.tip_width_m - options.root_width_m)));
      }
    }
    t += "] (\n            interpolation = \"vertex\"\n        )\n";
  } else {
    AppendFloat(&t, static_cast<float>(options.root_width_m));
    t += "] (\n            interpolation = \"constant\"\n        )\n";
  }
  if (points > 0) {
    const float r = static_cast<float>(0.5 * std::max(options.root_width_m, options.tip_width_m));
    lo.array() -= r;
    hi.array() += r;
    t += "        float3[] extent = [(";
    for (int k = 0; k < 3; ++k) {
      if (k) t += ", ";
      AppendFloat(&t, lo[k]);
    }
    t += "), (";
    for (int k = 0; k < 3; ++k) {
      if (k) t += ", ";
      AppendFloat(&t, hi[k]);
    }
    t += ")]\n";
  }
  t += "        color3f[] primvars:displayColor = [(";
  for (int k = 0; k < 3; ++k) {
    if (k) t += ", ";
    AppendFloat(&t, options.color[k]);
  }
  t += ")] (\n            interpolation = \"constant\"\n        )\n    }\n}\n";
  WriteString(path, t);
}

void WritePly(const std::string& path, const HairModel& model, const PlyWriteOptions& options) {
  io_internal::CheckModelForWriting(model, path, 0);
  int64_t curves = 0;
  const int64_t points = DrawnPointCount(model, &curves);
  const int64_t edges = points - curves;
  if (points > std::numeric_limits<int32_t>::max()) {
    throw InvalidArgument(path + ": " + std::to_string(points) +
                          " points exceed the int32 vertex indices of PLY edges");
  }
  std::string t;
  t += "ply\n";
  t += options.binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  t += "comment hairgan strand hair model: model space, metres, y up, +z towards the camera\n";
  t += "comment each strand is a polyline from root to tip; edges join consecutive points\n";
  t += "element vertex ";
  AppendInt(&t, points);
  t += "\nproperty float x\nproperty float y\nproperty float z\nelement edge ";
  AppendInt(&t, edges);
  t += "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  if (options.binary) {
    const size_t header = t.size();
    t.resize(header + static_cast<size_t>(points) * 12 + static_cast<size_t>(edges) * 8);
    char* at = t.data() + header;
    for (const Strand& s : model.strands) {
      if (s.size() < 2) continue;
      for (const Eigen::Vector3f& p : s) {
        std::memcpy(at, p.data(), 12);
        at += 12;
      }
    }
    int32_t base = 0;
    for (const Strand& s : model.strands) {
      if (s.size() < 2) continue;
      for (size_t i = 0; i + 1 < s.size(); ++i) {
        const int32_t e[2] = {base + static_cast<int32_t>(i), base + static_cast<int32_t>(i) + 1};
        std::memcpy(at, e, 8);
        at += 8;
      }
      base += static_cast<int32_t>(s.size());
    }
  } else {
    t.reserve(t.size() + static_cast<size_t>(points) * 33 + static_cast<size_t>(edges) * 15);
    for (const Strand& s : model.strands) {
      if (s.size() < 2) continue;
      for (const Eigen::Vector3f& p : s) AppendPointLine(&t, p);
    }
    int64_t base = 0;
    for (const Strand& s : model.strands) {
      if (s.size() < 2) continue;
      for (size_t i = 0; i + 1 < s.size(); ++i) {
        AppendInt(&t, base + static_cast<int64_t>(i));
        t += ' ';
        AppendInt(&t, base + static_cast<int64_t>(i) + 1);
        t += '\n';
      }
      base += static_cast<int64_t>(s.size());
    }
  }
  WriteString(path, t);
}

void WriteObj(const std::string& path, const HairModel& model, const ObjWriteOptions& options) {
  io_internal::CheckModelForWriting(model, path, 0);
  int64_t curves = 0;
  const int64_t points = DrawnPointCount(model, &curves);
  std::string t;
  t.reserve(static_cast<size_t>(points) * (options.polylines ? 42 : 58) + 256);
  t += "# hairgan strand hair model: ";
  AppendInt(&t, curves);
  t += " strands, ";
  AppendInt(&t, points);
  t += " points\n# model space: metres, y up, +z towards the camera; ";
  t += options.polylines ? "one 'l' polyline per strand" : "one 'l a b' line per segment";
  t += ", root first\no hair\n";
  for (const Strand& s : model.strands) {
    if (s.size() < 2) continue;
    for (const Eigen::Vector3f& p : s) {
      t += "v ";
      AppendPointLine(&t, p);
    }
  }
  int64_t index = 1;
  for (const Strand& s : model.strands) {
    if (s.size() < 2) continue;
    if (!options.polylines) {
      for (size_t i = 0; i + 1 < s.size(); ++i, ++index) {
        t += "l ";
        AppendInt(&t, index);
        t += ' ';
        AppendInt(&t, index + 1);
        t += '\n';
      }
      ++index;
      continue;
    }
    t += 'l';
    for (size_t i = 0; i < s.size(); ++i) {
      t += ' ';
      AppendInt(&t, index++);
    }
    t += '\n';
  }
  WriteString(path, t);
}

}  // namespace hairgan
