#include "hairgan/io/cyhair.h"

#include <cctype>
#include <cstdio>
#include <cstring>
#include <limits>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/byte_io.h"
#include "hairgan/io/model_check.h"

namespace hairgan {

using io_internal::ByteReader;

namespace {

constexpr size_t kHeaderSize = 128;
constexpr uint32_t kMaxStoredSegments = 65535;  // uint16

std::string Hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%x", v);
  return buf;
}

// The first 4 bytes of a file, printable characters as such and others as \xNN.
std::string DescribeSignature(const std::vector<uint8_t>& bytes) {
  std::string s;
  for (size_t i = 0; i < 4 && i < bytes.size(); ++i) {
    if (std::isprint(bytes[i])) {
      s += static_cast<char>(bytes[i]);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", bytes[i]);
      s += buf;
    }
  }
  return s;
}

uint32_t U32At(const std::vector<uint8_t>& bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

void CheckFinitePoints(const ByteReader& in, size_t points_at, const std::vector<float>& points,
                       const std::vector<uint32_t>& point_counts) {
  const int64_t bad = io_internal::FirstNonFinite(points.data(), points.size());
  if (bad < 0) return;
  // Locate the strand holding the bad point for the message.
  const uint64_t point = static_cast<uint64_t>(bad) / 3;
  uint64_t first = 0;
  size_t strand = 0;
  while (strand < point_counts.size() && first + point_counts[strand] <= point)
    first += point_counts[strand++];
  in.Fail(points_at + static_cast<size_t>(bad) * 4,
          "strand " + std::to_string(strand) + " point " + std::to_string(point - first) +
              ": coordinate " + "xyz"[bad % 3] + " is " +
              io_internal::DescribeFloat(points[static_cast<size_t>(bad)]));
}

// Reads `count` floats of an optional array, with a message naming the array when the file ends.
void ReadFloatArray(ByteReader& in, const char* name, uint64_t point_count, int per_point,
                    std::vector<float>* out) {
  const uint64_t count = point_count * per_point;
  if (count * 4 > in.remaining()) {
    in.Fail(in.offset(),
            std::string("the ") + name + " array (" + std::to_string(point_count) + " points × " +
                std::to_string(per_point) + " floats = " + std::to_string(count * 4) +
                " bytes) starting here runs past the end " + "of the file (" +
                std::to_string(in.remaining()) +
                " bytes remain): " + "truncated file or corrupt point count at byte 8");
  }
  out->resize(static_cast<size_t>(count));
  in.ReadArray(out->data(), out->size(), name);
}

HairFileContents ParseHeadered(const std::vector<uint8_t>& bytes, const std::string& path,
                               HairFileVariant variant) {
  ByteReader in(bytes, path);
  if (bytes.size() < kHeaderSize) {
    in.Fail(bytes.size(), "the file ends after " + std::to_string(bytes.size()) +
                              " bytes, inside the 128-byte header (truncated)");
  }
  HairFileContents c;
  c.variant = variant;
  in.Seek(4);
  const uint32_t n = in.Read<uint32_t>("strand count");
  const uint32_t p = in.Read<uint32_t>("point count");
  c.flags = in.Read<uint32_t>("flags");
  c.default_segment_count = in.Read<uint32_t>("default segment count");
  c.default_thickness = in.Read<float>("default thickness");
  c.default_transparency = in.Read<float>("default transparency");
  in.ReadArray(c.default_color.data(), 3, "default colour");
  in.ReadArray(c.info.data(), c.info.size(), "info");
  if (!(c.flags & kHairHasPoints)) {
    in.Fail(12, "flags " + Hex(c.flags) + " lack the points bit (2): a file without a points " +
                    "array holds no strands");
  }
  if (c.flags & kHairHasSegments) {
    if (uint64_t{n} * 2 > in.remaining()) {
      in.Fail(4, "strand count " + std::to_string(n) + " needs a " +
                     std::to_string(uint64_t{n} * 2) +
                     "-byte segments array after the header but only " +
                     std::to_string(in.remaining()) +
                     " bytes follow (truncated file or corrupt count)");
    }
    std::vector<uint16_t> segments(n);
    in.ReadArray(segments.data(), segments.size(), "segments");
    c.point_counts.resize(n);
    uint64_t sum = 0;
    for (uint32_t s = 0; s < n; ++s) {
      c.point_counts[s] = uint32_t{segments[s]} + 1;
      sum += c.point_counts[s];
    }
    if (sum != p) {
      in.Fail(8, "point count " + std::to_string(p) +
                     " disagrees with the segments array at byte 128, " + "whose strands hold " +
                     std::to_string(sum) + " points");
    }
  } else {
    const uint64_t expected = uint64_t{n} * (uint64_t{c.default_segment_count} + 1);
    if (expected != p) {
      in.Fail(8, "point count " + std::to_string(p) + " differs from strand count " +
                     std::to_string(n) + " × (default segment count " +
                     std::to_string(c.default_segment_count) +
                     " + 1) = " + std::to_string(expected) + " (the file has no segments array)");
    }
    // p ≥ n points must fit the file before n counts are allocated.
    if (uint64_t{p} * 12 > in.remaining()) {
      in.Fail(in.offset(), "the points array (" + std::to_string(p) + " points, " +
                               std::to_string(uint64_t{p} * 12) +
                               " bytes) starting here runs past " + "the end of the file (" +
                               std::to_string(in.remaining()) +
                               " bytes remain): truncated file or corrupt counts");
    }
    c.point_counts.assign(n, c.default_segment_count + 1);
  }
  const size_t points_at = in.offset();
  ReadFloatArray(in, "points", p, 3, &c.points);
  CheckFinitePoints(in, points_at, c.points, c.point_counts);
  if (c.flags & kHairHasThickness) ReadFloatArray(in, "thickness", p, 1, &c.thickness);
  if (c.flags & kHairHasTransparency) ReadFloatArray(in, "transparency", p, 1, &c.transparency);
  if (c.flags & kHairHasColors) ReadFloatArray(in, "colour", p, 3, &c.colors);
  if (in.remaining() != 0) {
    in.Fail(in.offset(), std::to_string(in.remaining()) +
                             " unexpected bytes after the last array " + "(flags " + Hex(c.flags) +
                             "): corrupt counts or flags");
  }
  return c;
}

// True when the bytes have the header-less lab layout's exact size.
bool HasHeaderlessSize(const std::vector<uint8_t>& bytes) {
  if (bytes.size() < 8) return false;
  const uint64_t n = U32At(bytes, 0), p = U32At(bytes, 4);
  return 8 + 2 * n + 12 * p == bytes.size();
}

HairFileContents ParseHeaderless(const std::vector<uint8_t>& bytes, const std::string& path) {
  ByteReader in(bytes, path);
  HairFileContents c;
  c.variant = HairFileVariant::kLabHeaderless;
  c.flags = kHairHasSegments | kHairHasPoints;
  const uint32_t n = in.Read<uint32_t>("strand count");
  const uint32_t p = in.Read<uint32_t>("point count");
  std::vector<uint16_t> counts(n);
  in.ReadArray(counts.data(), counts.size(), "point counts");
  c.point_counts.assign(counts.begin(), counts.end());
  uint64_t sum = 0;
  for (uint16_t k : counts) sum += k;
  if (sum != p) {
    in.Fail(4, "header-less lab .hair layout: point count " + std::to_string(p) +
                   " disagrees with the per-strand counts at byte 8, which sum to " +
                   std::to_string(sum));
  }
  const size_t points_at = in.offset();
  ReadFloatArray(in, "points", p, 3, &c.points);
  CheckFinitePoints(in, points_at, c.points, c.point_counts);
  return c;
}

// Throws InvalidArgument with the message that `make_message()` builds, only when `condition` fails
// (the per-strand checks would otherwise build 10,000s of strings).
template <typename MakeMessage>
void Check(bool condition, MakeMessage make_message) {
  if (!condition) throw InvalidArgument("SerializeHairFile: " + std::string(make_message()));
}

}  // namespace

HairFileContents ParseHairFile(const std::vector<uint8_t>& bytes, const std::string& path) {
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "HAIR", 4) == 0) {
    return ParseHeadered(bytes, path, HairFileVariant::kCyHair);
  }
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "hair", 4) == 0) {
    return ParseHeadered(bytes, path, HairFileVariant::kLabLowerCase);
  }
  if (HasHeaderlessSize(bytes)) return ParseHeaderless(bytes, path);
  if (bytes.size() < 4) {
    throw FormatError(path, static_cast<int64_t>(bytes.size()),
                      "the file ends after " + std::to_string(bytes.size()) +
                          " bytes; a .hair file starts with the signature \"HAIR\"");
  }
  throw FormatError(path, 0,
                    "wrong signature \"" + DescribeSignature(bytes) +
                        "\": not a cyHair file (expected \"HAIR\", or the lab variants: " +
                        "\"hair\", or a header-less file of exactly 8 + 2n + 12P bytes)");
}

std::vector<uint8_t> SerializeHairFile(const HairFileContents& c) {
  Check(c.points.size() % 3 == 0, [&] {
    return "points array size " + std::to_string(c.points.size()) + " is not a multiple of 3";
  });
  const uint64_t p = c.points.size() / 3;
  const uint64_t n = c.point_counts.size();
  Check(n <= std::numeric_limits<uint32_t>::max() && p <= std::numeric_limits<uint32_t>::max(),
        [&] { return "more than 2^32 − 1 strands or points"; });
  uint64_t sum = 0;
  for (uint32_t k : c.point_counts) sum += k;
  Check(sum == p, [&] {
    return "point counts sum to " + std::to_string(sum) + " but there are " + std::to_string(p) +
           " points";
  });
  std::vector<uint8_t> out;
  if (c.variant == HairFileVariant::kLabHeaderless) {
    Check(c.thickness.empty() && c.transparency.empty() && c.colors.empty(),
          [&] { return "the header-less lab layout holds points only"; });
    out.reserve(8 + 2 * n + 12 * p);
    io_internal::Append(&out, static_cast<uint32_t>(n));
    io_internal::Append(&out, static_cast<uint32_t>(p));
    for (size_t s = 0; s < n; ++s) {
      Check(c.point_counts[s] <= kMaxStoredSegments,
            [&] { return "strand " + std::to_string(s) + " has more than 65535 points"; });
      io_internal::Append(&out, static_cast<uint16_t>(c.point_counts[s]));
    }
    io_internal::AppendArray(&out, c.points.data(), c.points.size());
    return out;
  }
  Check(c.flags & kHairHasPoints, [&] { return "flags lack the points bit"; });
  const bool segments = c.flags & kHairHasSegments;
  for (size_t s = 0; s < n; ++s) {
    Check(c.point_counts[s] >= 1, [&] { return "strand " + std::to_string(s) + " has no points"; });
    if (segments) {
      Check(c.point_counts[s] - 1 <= kMaxStoredSegments,
            [&] { return "strand " + std::to_string(s) + " has more than 65536 points"; });
    } else {
      Check(c.point_counts[s] == uint64_t{c.default_segment_count} + 1, [&] {
        return "strand " + std::to_string(s) + " has " + std::to_string(c.point_counts[s]) +
               " points but there is no segments array and the default is " +
               std::to_string(c.default_segment_count) + " segments";
      });
    }
  }
  const auto check_array = [&](uint32_t bit, const std::vector<float>& a, uint64_t per_point,
                               const char* name) {
    Check((c.flags & bit) ? a.size() == p * per_point : a.empty(), [&] {
      return std::string(name) + " array size " + std::to_string(a.size()) +
             " disagrees with flags " + Hex(c.flags) + " and " + std::to_string(p) + " points";
    });
  };
  check_array(kHairHasThickness, c.thickness, 1, "thickness");
  check_array(kHairHasTransparency, c.transparency, 1, "transparency");
  check_array(kHairHasColors, c.colors, 3, "colour");
  out.reserve(kHeaderSize + (segments ? 2 * n : 0) +
              4 * (c.points.size() + c.thickness.size() + c.transparency.size() + c.colors.size()));
  const char* signature = c.variant == HairFileVariant::kLabLowerCase ? "hair" : "HAIR";
  io_internal::AppendArray(&out, signature, 4);
  io_internal::Append(&out, static_cast<uint32_t>(n));
  io_internal::Append(&out, static_cast<uint32_t>(p));
  io_internal::Append(&out, c.flags);
  io_internal::Append(&out, c.default_segment_count);
  io_internal::Append(&out, c.default_thickness);
  io_internal::Append(&out, c.default_transparency);
  io_internal::AppendArray(&out, c.default_color.data(), 3);
  io_internal::AppendArray(&out, c.info.data(), c.info.size());
  if (segments) {
    for (uint32_t k : c.point_counts) io_internal::Append(&out, static_cast<uint16_t>(k - 1));
  }
  io_internal::AppendArray(&out, c.points.data(), c.points.size());
  io_internal::AppendArray(&out, c.thickness.data(), c.thickness.size());
  io_internal::AppendArray(&out, c.transparency.data(), c.transparency.size());
  io_internal::AppendArray(&out, c.colors.data(), c.colors.size());
  return out;
}

LowerCaseHairFrame LowerCaseHairFrameFromName(const std::string& name) {
  if (name == "neuralhdhair") return LowerCaseHairFrame::kNeuralHdHair;
  if (name == "model") return LowerCaseHairFrame::kModel;
  throw InvalidArgument("unknown frame \"" + name +
                        "\" for lower-case \"hair\" files; known: neuralhdhair, model");
}

Eigen::Vector3f NeuralHdHairFrameToModel(const Eigen::Vector3f& p) {
  // Inverse of p' = (p − o) / 0.00567194 · 0.01015625 + o' (see the header comment).
  constexpr double kScale = 0.00567194 / 0.01015625;
  const double ox = -0.370396, oy = 1.22352, oz = -0.261034;  // o, as printed in the lab's writer
  const double gx = -0.65, gy = -0.65, gz = -0.4875;          // o', their grid origin
  return {static_cast<float>((p.x() - gx) * kScale + ox),
          static_cast<float>((p.y() - gy) * kScale + oy),
          static_cast<float>((p.z() - gz) * kScale + oz)};
}

HairModel HairModelFromHairFile(const HairFileContents& c, const HairFileReadOptions& options) {
  const bool convert = c.variant == HairFileVariant::kLabLowerCase &&
                       options.lower_case_frame == LowerCaseHairFrame::kNeuralHdHair;
  HairModel model;
  model.strands.resize(c.point_counts.size());
  size_t next = 0;
  for (size_t s = 0; s < c.point_counts.size(); ++s) {
    Strand& strand = model.strands[s];
    strand.resize(c.point_counts[s]);
    for (Eigen::Vector3f& q : strand) {
      q = {c.points[3 * next], c.points[3 * next + 1], c.points[3 * next + 2]};
      if (convert) q = NeuralHdHairFrameToModel(q);
      ++next;
    }
  }
  return model;
}

HairFileContents MakeHairFileContents(const HairModel& model, const std::string& path) {
  io_internal::CheckModelForWriting(model, path, 1);
  const uint64_t n = model.strands.size();
  const uint64_t p = static_cast<uint64_t>(model.PointCount());
  if (n > std::numeric_limits<uint32_t>::max() || p > std::numeric_limits<uint32_t>::max()) {
    throw InvalidArgument(path + ": " + std::to_string(n) + " strands / " + std::to_string(p) +
                          " points exceed the uint32 counts of a .hair file");
  }
  HairFileContents c;
  c.variant = HairFileVariant::kCyHair;
  bool uniform = true;
  for (const Strand& s : model.strands) uniform = uniform && s.size() == model.strands[0].size();
  if (uniform) {
    c.flags = kHairHasPoints;
    c.default_segment_count = n == 0 ? 0 : static_cast<uint32_t>(model.strands[0].size() - 1);
  } else {
    c.flags = kHairHasSegments | kHairHasPoints;
    c.default_segment_count = 0;
    for (size_t s = 0; s < n; ++s) {
      if (model.strands[s].size() - 1 > kMaxStoredSegments) {
        throw InvalidArgument(path + ": strand " + std::to_string(s) + " has " +
                              std::to_string(model.strands[s].size()) +
                              " points; a .hair segments array holds at most 65536 per strand");
      }
    }
  }
  c.default_thickness = 1e-4f;
  c.default_transparency = 0.0f;
  c.default_color = {0.30f, 0.20f, 0.12f};
  const char info[] = "hairgan: model space, metres, y up, +z towards the camera";
  static_assert(sizeof(info) <= 88, "info text must fit the header");
  c.info.fill('\0');
  std::memcpy(c.info.data(), info, sizeof(info) - 1);
  c.point_counts.reserve(n);
  c.points.reserve(3 * p);
  for (const Strand& s : model.strands) {
    c.point_counts.push_back(static_cast<uint32_t>(s.size()));
    for (const Eigen::Vector3f& q : s) c.points.insert(c.points.end(), q.data(), q.data() + 3);
  }
  return c;
}

HairFileContents ReadHairFileContents(const std::string& path) {
  return ParseHairFile(ReadFileBytes(path), path);
}

void WriteHairFileContents(const std::string& path, const HairFileContents& contents) {
  const std::vector<uint8_t> bytes = SerializeHairFile(contents);
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

HairModel ReadHairFile(const std::string& path, const HairFileReadOptions& options) {
  return HairModelFromHairFile(ReadHairFileContents(path), options);
}

void WriteHairFile(const std::string& path, const HairModel& model) {
  WriteHairFileContents(path, MakeHairFileContents(model, path));
}

}  // namespace hairgan
