#include "hairgan/render/bust_raster.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"

namespace hairgan::render_internal {

BustLayer RasteriseBust(const RenderOptions& o, const TriangleMesh* mesh) {
  const int s = o.size;
  const size_t n_pixels = static_cast<size_t>(s) * s;
  BustLayer layer;
  const ImageCamera camera(s);
  if (mesh != nullptr && !mesh->faces.empty()) {
    layer.z.assign(n_pixels, kNoDepth);
    layer.normals.assign(n_pixels * 3, 0.0f);
    std::vector<float>& normals = layer.normals;
    const size_t nv = mesh->vertices.size();
    std::vector<Eigen::Vector3f> projected(nv);
    std::vector<Eigen::Vector3f> vertex_normals(nv, Eigen::Vector3f::Zero());
    for (size_t i = 0; i < nv; ++i) {
      const Eigen::Vector3d p = mesh->vertices[i].cast<double>();
      const Eigen::Vector2d uv = camera.PointToPixel(p);
      projected[i] = {static_cast<float>(uv.x()), static_cast<float>(uv.y()),
                      static_cast<float>(p.z())};
    }
    for (const Eigen::Vector3i& f : mesh->faces) {
      for (int k = 0; k < 3; ++k) {
        if (f[k] < 0 || static_cast<size_t>(f[k]) >= nv)  // (the message only when it fails)
          throw InvalidArgument("bust mesh face refers to vertex " + std::to_string(f[k]) + " of " +
                                std::to_string(nv));
      }
      const Eigen::Vector3f a = mesh->vertices[f[0]], b = mesh->vertices[f[1]],
                            c = mesh->vertices[f[2]];
      const Eigen::Vector3f area_normal = (b - a).cross(c - a);  // length = 2 · area
      for (int k = 0; k < 3; ++k) vertex_normals[f[k]] += area_normal;
    }
    for (Eigen::Vector3f& n : vertex_normals) {
      if (n.squaredNorm() > 0) n.normalize();
    }
    // Row bands rasterised in parallel, each over the triangles whose pixel rows reach it, in mesh
    // order (so ties resolve as in one pass over the whole mesh).
    constexpr int kBand = 16;
    const int bands = (s + kBand - 1) / kBand;
    std::vector<std::pair<int, int>> face_bands(mesh->faces.size(), {0, -1});  // first, last
    std::vector<int64_t> band_start(bands + 1, 0);
    for (size_t i = 0; i < mesh->faces.size(); ++i) {
      const Eigen::Vector3i& f = mesh->faces[i];
      const float vmin = std::min({projected[f[0]].y(), projected[f[1]].y(), projected[f[2]].y()});
      const float vmax = std::max({projected[f[0]].y(), projected[f[1]].y(), projected[f[2]].y()});
      // Pixel row v is covered when its centre v + 0.5 lies in [vmin, vmax].
      const int y0 = std::max(0, static_cast<int>(std::ceil(vmin - 0.5f)));
      const int y1 = std::min(s - 1, static_cast<int>(std::floor(vmax - 0.5f)));
      if (!(y0 <= y1)) continue;
      face_bands[i] = {y0 / kBand, y1 / kBand};
      for (int b = y0 / kBand; b <= y1 / kBand; ++b) ++band_start[b + 1];
    }
    for (int b = 0; b < bands; ++b) band_start[b + 1] += band_start[b];
    std::vector<uint32_t> band_faces(static_cast<size_t>(band_start[bands]));
    {
      std::vector<int64_t> next(band_start.begin(), band_start.end() - 1);
      for (size_t i = 0; i < mesh->faces.size(); ++i)
        for (int b = face_bands[i].first; b <= face_bands[i].second; ++b)
          band_faces[next[b]++] = static_cast<uint32_t>(i);
    }
    ParallelFor(0, bands, [&](int64_t band) {
      const int row0 = static_cast<int>(band) * kBand;
      const int row1 = std::min(s, row0 + kBand);  // exclusive
      for (int64_t k = band_start[band]; k < band_start[band + 1]; ++k) {
        const Eigen::Vector3i& f = mesh->faces[band_faces[k]];
        const Eigen::Vector3f& a = projected[f[0]];
        const Eigen::Vector3f& b = projected[f[1]];
        const Eigen::Vector3f& c = projected[f[2]];
        const float vmin = std::min({a.y(), b.y(), c.y()});
        const float vmax = std::max({a.y(), b.y(), c.y()});
        // Pixel row v is covered when its centre v + 0.5 lies in [vmin, vmax].
        const int y0 = std::max(row0, static_cast<int>(std::ceil(vmin - 0.5f)));
        const int y1 = std::min(row1 - 1, static_cast<int>(std::floor(vmax - 0.5f)));
        if (y0 > y1) continue;
        const float umin = std::min({a.x(), b.x(), c.x()});
        const float umax = std::max({a.x(), b.x(), c.x()});
        const int x0 = std::max(0, static_cast<int>(std::ceil(umin - 0.5f)));
        const int x1 = std::min(s - 1, static_cast<int>(std::floor(umax - 0.5f)));
        if (x0 > x1) continue;
        const float area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        if (std::abs(area) < 1e-12f) continue;
        const float inv_area = 1.0f / area;
        for (int y = y0; y <= y1; ++y) {
          const float py = y + 0.5f;
          for (int x = x0; x <= x1; ++x) {
            const float px = x + 0.5f;
            // Barycentric weights (sign-normalised so both windings work).
            const float w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) * inv_area;
            const float w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) * inv_area;
            const float w2 = 1.0f - w0 - w1;
            if (w0 < 0 || w1 < 0 || w2 < 0) continue;
            const float z = w0 * a.z() + w1 * b.z() + w2 * c.z();
            const size_t i = static_cast<size_t>(y) * s + x;
            if (z <= layer.z[i]) continue;
            layer.z[i] = z;
            const Eigen::Vector3f n =
                w0 * vertex_normals[f[0]] + w1 * vertex_normals[f[1]] + w2 * vertex_normals[f[2]];
            normals[i * 3 + 0] = n.x();
            normals[i * 3 + 1] = n.y();
            normals[i * 3 + 2] = n.z();
          }
        }
      }
    });
  }
  return layer;
}

}  // namespace hairgan::render_internal
