// The rough shape's mesh file (rough_shape.h WriteMesh): Wavefront .obj or binary .ply.
#include <cstdint>
#include <cstdio>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/synth/rough_shape.h"

namespace hairgan {

void WriteMesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = FileExtension(path);
  CheckArgument(ext == ".obj" || ext == ".ply",
                path + ": mesh files must end in .obj or .ply, got '" + ext + "'");
  AtomicWrite(path, [&](std::ostream& out) {
    if (ext == ".obj") {
      out << "# hairgan rough shape: " << mesh.vertices.size() << " vertices, " << mesh.faces.size()
          << " triangles (model space, metres, y up)\n";
      char line[128];
      for (const auto& v : mesh.vertices) {
        std::snprintf(line, sizeof(line), "v %.6f %.6f %.6f\n", v.x(), v.y(), v.z());
        out << line;
      }
      for (const auto& f : mesh.faces)
        out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
    } else {
      out << "ply\nformat binary_little_endian 1.0\ncomment hairgan rough shape (model space, "
             "metres, y up)\n"
          << "element vertex " << mesh.vertices.size()
          << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
          << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
      for (const auto& v : mesh.vertices) out.write(reinterpret_cast<const char*>(v.data()), 12);
      for (const auto& f : mesh.faces) {
        const uint8_t three = 3;
        out.write(reinterpret_cast<const char*>(&three), 1);
        out.write(reinterpret_cast<const char*>(f.data()), 12);
      }
    }
  });
}

}  // namespace hairgan
