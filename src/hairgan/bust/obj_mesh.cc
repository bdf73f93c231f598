// OBJ reading and writing of triangle meshes (declared in bust.h).
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"

namespace hairgan {

namespace {

std::string_view NextToken(std::string_view* line) {
  size_t b = 0;
  while (b < line->size() && ((*line)[b] == ' ' || (*line)[b] == '\t')) ++b;
  size_t e = b;
  while (e < line->size() && (*line)[e] != ' ' && (*line)[e] != '\t') ++e;
  const std::string_view token = line->substr(b, e - b);
  line->remove_prefix(e);
  return token;
}

bool ParseDouble(std::string_view token, double* out) {
  if (token.empty()) return false;
  const std::string s(token);
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*out);
}

}  // namespace

void WriteMeshObj(const std::string& path, const TriangleMesh& mesh) {
  // The text is made in memory with std::to_chars (the same characters as printf's "%.7g" and "%d",
  // several times faster) and written at once.
  std::string text = "# hairgan bust mesh: " + std::to_string(mesh.vertices.size()) +
                     " vertices, " + std::to_string(mesh.faces.size()) +
                     " triangles (model space, metres, y up, CCW seen from outside)\n";
  text.reserve(text.size() + 40 * mesh.vertices.size() + 24 * mesh.faces.size());
  char line[96];
  char* const end = line + sizeof(line);
  for (const Eigen::Vector3f& v : mesh.vertices) {
    char* p = line;
    *p++ = 'v';
    for (int k = 0; k < 3; ++k) {
      *p++ = ' ';
      p = std::to_chars(p, end, static_cast<double>(v[k]), std::chars_format::general, 7).ptr;
    }
    *p++ = '\n';
    text.append(line, p);
  }
  for (const Eigen::Vector3i& f : mesh.faces) {
    char* p = line;
    *p++ = 'f';
    for (int k = 0; k < 3; ++k) {
      *p++ = ' ';
      p = std::to_chars(p, end, f[k] + 1).ptr;
    }
    *p++ = '\n';
    text.append(line, p);
  }
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

TriangleMesh ReadMeshObj(const std::string& path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  TriangleMesh mesh;
  size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    const int64_t line_offset = static_cast<int64_t>(pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    auto fail = [&](const std::string& problem) {
      throw FormatError(path, line_offset, "line " + std::to_string(line_number) + ": " + problem);
    };
    const std::string_view keyword = NextToken(&line);
    if (keyword == "v") {
      double c[3];
      for (double& x : c) {
        if (!ParseDouble(NextToken(&line), &x)) fail("vertex needs 3 finite coordinates");
      }
      mesh.vertices.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]),
                                 static_cast<float>(c[2]));
    } else if (keyword == "f") {
      std::vector<int> idx;
      for (std::string_view token = NextToken(&line); !token.empty(); token = NextToken(&line)) {
        const std::string_view first = token.substr(0, token.find('/'));
        long value = 0;
        const auto [ptr, ec] = std::from_chars(first.data(), first.data() + first.size(), value);
        if (ec != std::errc() || ptr != first.data() + first.size() || value == 0)
          fail("bad vertex index '" + std::string(token) + "'");
        const long n = static_cast<long>(mesh.vertices.size());
        const long index = value > 0 ? value - 1 : n + value;
        if (index < 0 || index >= n)
          fail("vertex index " + std::to_string(value) + " out of range (" + std::to_string(n) +
               " vertices so far)");
        idx.push_back(static_cast<int>(index));
      }
      if (idx.size() < 3) fail("face needs at least 3 vertices, got " + std::to_string(idx.size()));
      for (size_t k = 1; k + 1 < idx.size(); ++k)
        mesh.faces.emplace_back(idx[0], idx[k], idx[k + 1]);
    }
  }
  if (mesh.faces.empty()) throw FormatError(path, -1, "no faces ('f' records) in the OBJ");
  return mesh;
}

}  // namespace hairgan
