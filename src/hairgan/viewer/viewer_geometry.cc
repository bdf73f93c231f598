#include "hairgan/viewer/viewer_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {

namespace {

constexpr uint32_t kWideBit = 0x80000000u;
constexpr double kMaxQuantised = 32767.0;
const char* const kSectionNames[] = {"counts",   "roots",         "deltas8",
                                     "deltas16", "bust_vertices", "bust_faces"};

// Appends little-endian values (the machines hairgan builds on are little endian, as are the
// typed arrays of every browser that runs the page; checked in the constructor below).
class ByteWriter {
 public:
  ByteWriter() {
    const uint16_t one = 1;
    uint8_t first;
    std::memcpy(&first, &one, 1);
    CheckArgument(first == 1, "the viewer page geometry needs a little-endian machine");
  }
  template <typename T>
  void Put(T value) {
    const size_t at = bytes.size();
    bytes.resize(at + sizeof(T));
    std::memcpy(bytes.data() + at, &value, sizeof(T));
  }
  void Align4() {
    while (bytes.size() % 4) bytes.push_back(0);
  }
  std::vector<uint8_t> bytes;
};

Eigen::Vector3i Quantise(const Eigen::Vector3f& p, const Eigen::Vector3d& origin, double quantum) {
  Eigen::Vector3i q;
  for (int a = 0; a < 3; ++a)
    q[a] = static_cast<int>(std::lround((double(p[a]) - origin[a]) / quantum));
  return q;
}

// Hash of a small integer array (cube or sorted face keys of ClusterMeshVertices).
struct ArrayHash {
  template <typename T, size_t N>
  size_t operator()(const std::array<T, N>& a) const {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (const T v : a) h = (h ^ static_cast<uint64_t>(v)) * 0xFF51AFD7ED558CCDull;
    return static_cast<size_t>(h ^ (h >> 32));
  }
};

bool Finite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

}  // namespace

ViewerGeometry EncodeViewerGeometry(const HairModel& hair, const TriangleMesh* bust_mesh,
                                    double min_quantum) {
  CheckArgument(min_quantum >= 1e-6 && min_quantum <= 1e-2,
                "viewer quantum must be in [1e-6, 1e-2] m, got " + std::to_string(min_quantum));
  ViewerGeometry g;
  g.origin = ModelBox::Center();
  double reach = 0;  // max |p − origin|∞
  for (size_t s = 0; s < hair.strands.size(); ++s) {
    if (hair.strands[s].size() < 2) continue;
    for (const Eigen::Vector3f& p : hair.strands[s]) {
      if (!Finite(p))  // (messages are built only when a check fails)
        throw InvalidArgument("strand " + std::to_string(s) + " has a non-finite point");
      reach = std::max(reach, (p.cast<double>() - g.origin).cwiseAbs().maxCoeff());
    }
  }
  if (bust_mesh) {
    for (size_t v = 0; v < bust_mesh->vertices.size(); ++v) {
      if (!Finite(bust_mesh->vertices[v]))
        throw InvalidArgument("bust vertex " + std::to_string(v) + " is not finite");
      reach =
          std::max(reach, (bust_mesh->vertices[v].cast<double>() - g.origin).cwiseAbs().maxCoeff());
    }
  }
  // The 1e-9 margin keeps the rounded extreme inside ±32767.
  g.quantum = std::max(min_quantum, reach / kMaxQuantised * (1 + 1e-9));

  // Quantise once; a strand is wide when one of its steps exceeds an int8.
  std::vector<std::vector<Eigen::Vector3i>> quantised;
  std::vector<bool> wide;
  for (const Strand& strand : hair.strands) {
    if (strand.size() < 2) continue;
    std::vector<Eigen::Vector3i> q(strand.size());
    bool is_wide = false;
    for (size_t k = 0; k < strand.size(); ++k) {
      q[k] = Quantise(strand[k], g.origin, g.quantum);
      if (k > 0) is_wide |= (q[k] - q[k - 1]).cwiseAbs().maxCoeff() > 127;
    }
    quantised.push_back(std::move(q));
    wide.push_back(is_wide);
  }
  g.strands = static_cast<int64_t>(quantised.size());

  ByteWriter w;
  auto section = [&](size_t begin) {
    g.sections.push_back({kSectionNames[g.sections.size()], {begin, w.bytes.size() - begin}});
    w.Align4();
    return w.bytes.size();
  };
  size_t begin = 0;
  for (size_t s = 0; s < quantised.size(); ++s) {
    const uint32_t n = static_cast<uint32_t>(quantised[s].size());
    CheckArgument(n < kWideBit, "strand with too many points for the viewer page");
    w.Put<uint32_t>(n | (wide[s] ? kWideBit : 0u));
    g.points += n;
    g.wide_strands += wide[s];
  }
  begin = section(begin);
  for (const auto& q : quantised)
    for (int a = 0; a < 3; ++a) w.Put<int16_t>(static_cast<int16_t>(q[0][a]));
  begin = section(begin);
  for (bool want_wide : {false, true}) {
    for (size_t s = 0; s < quantised.size(); ++s) {
      if (wide[s] != want_wide) continue;
      const auto& q = quantised[s];
      for (size_t k = 1; k < q.size(); ++k) {
        for (int a = 0; a < 3; ++a) {
          const int step = q[k][a] - q[k - 1][a];
          if (want_wide)  // |step| ≤ 65534 is kept modulo 2^16: q_k fits an int16 again
            w.Put<int16_t>(static_cast<int16_t>(static_cast<uint16_t>(step & 0xffff)));
          else
            w.Put<int8_t>(static_cast<int8_t>(step));
        }
      }
    }
    begin = section(begin);
  }
  if (bust_mesh) {
    g.bust_vertices = static_cast<int64_t>(bust_mesh->vertices.size());
    g.bust_faces = static_cast<int64_t>(bust_mesh->faces.size());
    g.index_bytes = g.bust_vertices <= 65535 ? 2 : 4;
    for (const Eigen::Vector3f& v : bust_mesh->vertices) {
      const Eigen::Vector3i q = Quantise(v, g.origin, g.quantum);
      for (int a = 0; a < 3; ++a) w.Put<int16_t>(static_cast<int16_t>(q[a]));
    }
  }
  begin = section(begin);
  if (bust_mesh) {
    for (size_t f = 0; f < bust_mesh->faces.size(); ++f) {
      for (int a = 0; a < 3; ++a) {
        const int index = bust_mesh->faces[f][a];
        if (index < 0 || index >= g.bust_vertices)
          throw InvalidArgument("bust face " + std::to_string(f) + " has vertex index " +
                                std::to_string(index) + " out of range");
        if (g.index_bytes == 2)
          w.Put<uint16_t>(static_cast<uint16_t>(index));
        else
          w.Put<uint32_t>(static_cast<uint32_t>(index));
      }
    }
  }
  section(begin);
  g.bytes = std::move(w.bytes);
  return g;
}

namespace {

// Typed reads of one section, with bounds checks.
class SectionReader {
 public:
  SectionReader(const ViewerGeometry& g, const std::string& name) : g_(g) {
    for (const auto& [n, range] : g.sections) {
      if (n == name) {
        offset_ = range.first;
        end_ = range.first + range.second;
        found_ = true;
      }
    }
    if (!found_ || end_ > g.bytes.size())
      throw FormatError("viewer geometry", -1, "section '" + name + "' missing or out of range");
  }
  template <typename T>
  T Get() {
    if (offset_ + sizeof(T) > end_)
      throw FormatError("viewer geometry", static_cast<int64_t>(offset_), "section ends early");
    T value;
    std::memcpy(&value, g_.bytes.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  bool AtEnd() const { return offset_ == end_; }

 private:
  const ViewerGeometry& g_;
  size_t offset_ = 0, end_ = 0;
  bool found_ = false;
};

Eigen::Vector3f Dequantise(const Eigen::Vector3i& q, const ViewerGeometry& g) {
  return (g.origin + g.quantum * q.cast<double>()).cast<float>();
}

}  // namespace

HairModel DecodeViewerStrands(const ViewerGeometry& g) {
  SectionReader counts(g, "counts"), roots(g, "roots"), d8(g, "deltas8"), d16(g, "deltas16");
  HairModel hair;
  for (int64_t s = 0; s < g.strands; ++s) {
    const uint32_t c = counts.Get<uint32_t>();
    const bool wide = (c & kWideBit) != 0;
    const uint32_t n = c & ~kWideBit;
    Eigen::Vector3i q;
    for (int a = 0; a < 3; ++a) q[a] = roots.Get<int16_t>();
    Strand strand(n);
    strand[0] = Dequantise(q, g);
    for (uint32_t k = 1; k < n; ++k) {
      for (int a = 0; a < 3; ++a) {
        if (wide)  // a step of up to ±65534 was stored modulo 2^16
          q[a] = static_cast<int16_t>(static_cast<uint16_t>(q[a] + d16.Get<int16_t>()));
        else
          q[a] += d8.Get<int8_t>();
      }
      strand[k] = Dequantise(q, g);
    }
    hair.strands.push_back(std::move(strand));
  }
  if (!counts.AtEnd() || !roots.AtEnd() || !d8.AtEnd() || !d16.AtEnd())
    throw FormatError("viewer geometry", -1, "strand sections longer than their counts");
  return hair;
}

TriangleMesh DecodeViewerBust(const ViewerGeometry& g) {
  SectionReader vertices(g, "bust_vertices"), faces(g, "bust_faces");
  TriangleMesh mesh;
  for (int64_t v = 0; v < g.bust_vertices; ++v) {
    Eigen::Vector3i q;
    for (int a = 0; a < 3; ++a) q[a] = vertices.Get<int16_t>();
    mesh.vertices.push_back(Dequantise(q, g));
  }
  for (int64_t f = 0; f < g.bust_faces; ++f) {
    Eigen::Vector3i face;
    for (int a = 0; a < 3; ++a)
      face[a] = g.index_bytes == 2 ? int(faces.Get<uint16_t>()) : int(faces.Get<uint32_t>());
    mesh.faces.push_back(face);
  }
  if (!vertices.AtEnd() || !faces.AtEnd())
    throw FormatError("viewer geometry", -1, "bust sections longer than their counts");
  return mesh;
}

TriangleMesh ClusterMeshVertices(const TriangleMesh& mesh, double cell) {
  CheckArgument(cell > 0 && std::isfinite(cell), "mesh cluster cell must be > 0 m");
  std::unordered_map<std::array<int64_t, 3>, int, ArrayHash> cluster_of_cube;
  cluster_of_cube.reserve(mesh.vertices.size());
  std::vector<int> cluster(mesh.vertices.size());
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> members;
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Eigen::Vector3f& p = mesh.vertices[v];
    if (!Finite(p)) throw InvalidArgument("mesh vertex " + std::to_string(v) + " is not finite");
    std::array<int64_t, 3> cube;
    for (int a = 0; a < 3; ++a) cube[a] = static_cast<int64_t>(std::floor(p[a] / cell));
    const auto [it, added] = cluster_of_cube.emplace(cube, static_cast<int>(sum.size()));
    if (added) {
      sum.emplace_back(0, 0, 0);
      members.push_back(0);
    }
    cluster[v] = it->second;
    sum[it->second] += p.cast<double>();
    ++members[it->second];
  }
  TriangleMesh out;
  // Clusters renumbered in the order faces first use them, so only used vertices remain.
  std::vector<int> index(sum.size(), -1);
  std::unordered_set<std::array<int, 3>, ArrayHash> seen;
  seen.reserve(mesh.faces.size());
  for (const Eigen::Vector3i& f : mesh.faces) {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a) {
      if (f[a] < 0 || static_cast<size_t>(f[a]) >= mesh.vertices.size())
        throw InvalidArgument("mesh face index " + std::to_string(f[a]) + " out of range");
      c[a] = cluster[f[a]];
    }
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    std::array<int, 3> key = c;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    Eigen::Vector3i face;
    for (int a = 0; a < 3; ++a) {
      if (index[c[a]] < 0) {
        index[c[a]] = static_cast<int>(out.vertices.size());
        out.vertices.push_back((sum[c[a]] / members[c[a]]).cast<float>());
      }
      face[a] = index[c[a]];
    }
    out.faces.push_back(face);
  }
  return out;
}

std::string EncodeBase64(const uint8_t* data, size_t size) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const uint32_t v = uint32_t(data[i]) << 16 | uint32_t(data[i + 1]) << 8 | data[i + 2];
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < size) {
    const bool two = i + 1 < size;
    const uint32_t v = uint32_t(data[i]) << 16 | (two ? uint32_t(data[i + 1]) << 8 : 0u);
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace hairgan
