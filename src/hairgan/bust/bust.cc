#include "hairgan/bust/bust.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <queue>
#include <unordered_map>

#include "hairgan/bust/marching_tets.h"
#include "hairgan/bust/mesh_distance.h"
#include "hairgan/bust/procedural_sdf.h"
#include "hairgan/bust/sdf_grid.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"
#include "hairgan/core/threads.h"

namespace hairgan {

using bust_internal::MarchingTetrahedra;
using bust_internal::MeshDistance;
using bust_internal::ProceduralSdf;
using bust_internal::SdfGrid;
using Eigen::Vector3d;

namespace {

constexpr double kGridSpacing = 0.002;  // m, fine cells of the cached distance field
constexpr int kBricking = 4;            // fine cells per coarse cell (coarse = 8 mm)
constexpr double kGridMargin = 0.03;    // m, empty space around the surface inside the grid
constexpr double kHitEpsilon = 2e-5;    // m, sphere tracing stops this close to the surface

}  // namespace

void BustOptions::Check() const {
  CheckArgument(head_top_y - chin_y > 0.15 && head_top_y - chin_y < 0.5,
                "BustOptions: head_top_y - chin_y must lie in (0.15, 0.5) m, got " +
                    std::to_string(head_top_y - chin_y));
  CheckArgument(head_half_width > 0.04 && head_half_width < 0.15,
                "BustOptions: head_half_width must lie in (0.04, 0.15) m, got " +
                    std::to_string(head_half_width));
  CheckArgument(nose_tip_z - head_back_z > 0.15 && nose_tip_z - head_back_z < 0.45,
                "BustOptions: nose_tip_z - head_back_z must lie in (0.15, 0.45) m, got " +
                    std::to_string(nose_tip_z - head_back_z));
  CheckArgument(shoulder_half_width > 0.12 && shoulder_half_width < 0.5,
                "BustOptions: shoulder_half_width must lie in (0.12, 0.5) m, got " +
                    std::to_string(shoulder_half_width));
  CheckArgument(cut_y < shoulder_y - 0.03 && shoulder_y < chin_y - 0.05,
                "BustOptions: need cut_y < shoulder_y - 0.03 < chin_y - 0.08 (got cut_y " +
                    std::to_string(cut_y) + ", shoulder_y " + std::to_string(shoulder_y) +
                    ", chin_y " + std::to_string(chin_y) + ")");
  CheckArgument(cranium_width_scale > 0.8 && cranium_width_scale <= 1.0,
                "BustOptions: cranium_width_scale must lie in (0.8, 1], got " +
                    std::to_string(cranium_width_scale));
  CheckArgument(std::abs(cranium_shift_x) <= 0.03,
                "BustOptions: cranium_shift_x must lie in [-0.03, 0.03] m, got " +
                    std::to_string(cranium_shift_x));
  CheckArgument(cranium_narrow_bottom_y < cranium_narrow_top_y,
                "BustOptions: need cranium_narrow_bottom_y < cranium_narrow_top_y (got " +
                    std::to_string(cranium_narrow_bottom_y) + ", " +
                    std::to_string(cranium_narrow_top_y) + ")");
  CheckArgument(mesh_resolution >= 0.001 && mesh_resolution <= 0.02,
                "BustOptions: mesh_resolution must lie in [0.001, 0.02] m, got " +
                    std::to_string(mesh_resolution));
}

// Everything a bust answers from, in its own (unposed) frame; immutable once built and shared by
// all posed copies.
struct Bust::Shape {
  SdfGrid grid;
  std::shared_ptr<const ProceduralSdf> procedural;  // scalp region, head centre, landmark source
  std::shared_ptr<const Shape> reference;           // mesh busts: the procedural bust
  TriangleMesh mesh;
  std::vector<Vector3d> landmarks;
  Vector3d head_center = Vector3d::Zero();
  // Scalp triangles of `mesh` with the cumulative area of their scalp part (for sampling).
  std::vector<int> scalp_faces;
  std::vector<double> scalp_cdf;
  double scalp_area = 0;

  double Distance(const Vector3d& p) const { return grid.Distance(p); }

  Vector3d Gradient(const Vector3d& p) const {
    const double e = 0.5 * kGridSpacing;
    return Vector3d(Distance(p + Vector3d(e, 0, 0)) - Distance(p - Vector3d(e, 0, 0)),
                    Distance(p + Vector3d(0, e, 0)) - Distance(p - Vector3d(0, e, 0)),
                    Distance(p + Vector3d(0, 0, e)) - Distance(p - Vector3d(0, 0, e))) /
           (2 * e);
  }

  Vector3d Normal(const Vector3d& p) const {
    const Vector3d g = Gradient(p);
    const double n = g.norm();
    return n > 1e-12 ? Vector3d(g / n) : Vector3d(0, 1, 0);
  }

  // Newton steps onto the zero level set.
  Vector3d Project(Vector3d p, int iterations = 4) const {
    for (int it = 0; it < iterations; ++it) {
      const double d = Distance(p);
      if (std::abs(d) < 1e-6) break;
      const Vector3d g = Gradient(p);
      const double g2 = g.squaredNorm();
      if (g2 < 1e-12) break;
      p -= d * g / g2;
    }
    return p;
  }

  std::optional<double> RayCast(const Vector3d& o, const Vector3d& dir, double t_max) const {
    // Clip to the grid box (the surface lies inside it).
    const Eigen::AlignedBox3d& box = grid.box();
    double t0 = 0, t1 = t_max;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(dir[a]) < 1e-15) {
        if (o[a] < box.min()[a] || o[a] > box.max()[a]) return std::nullopt;
        continue;
      }
      double ta = (box.min()[a] - o[a]) / dir[a], tb = (box.max()[a] - o[a]) / dir[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1) return std::nullopt;
    double t = t0;
    double d = Distance(o + t * dir);
    if (d < 0) return t0 == 0 ? std::optional<double>(0.0) : std::optional<double>(t0);
    double t_prev = t;
    for (int it = 0; it < 1000; ++it) {
      if (d < kHitEpsilon) return t;
      t_prev = t;
      t += std::max(0.9 * d, 0.5 * kHitEpsilon);
      if (t > t1) return std::nullopt;
      d = Distance(o + t * dir);
      if (d < 0) {  // stepped through: bisect back to the crossing
        double a = t_prev, b = t;
        for (int k = 0; k < 30; ++k) {
          const double m = 0.5 * (a + b);
          (Distance(o + m * dir) < 0 ? b : a) = m;
        }
        return a;
      }
    }
    return t;
  }

  bool InScalpRegion(const Vector3d& surface_point) const {
    if (!reference) return procedural->InScalpRegion(surface_point);
    // A loaded bust: the procedural region, judged at the nearest procedural surface point.
    return procedural->InScalpRegion(reference->Project(surface_point));
  }
};

namespace {

double TriangleArea(const TriangleMesh& m, int f) {
  const Eigen::Vector3i& t = m.faces[f];
  return 0.5 * (m.vertices[t[1]] - m.vertices[t[0]])
                   .cross(m.vertices[t[2]] - m.vertices[t[0]])
                   .cast<double>()
                   .norm();
}

// Marks the scalp part of the shape's mesh: each triangle counts with the share of its 4
// mid-point sub-triangles whose centroid lies in the scalp region.
void ComputeScalpFaces(Bust::Shape* s) {
  double total = 0;
  for (int f = 0; f < static_cast<int>(s->mesh.faces.size()); ++f) {
    const Eigen::Vector3i& t = s->mesh.faces[f];
    const Vector3d a = s->mesh.vertices[t[0]].cast<double>();
    const Vector3d b = s->mesh.vertices[t[1]].cast<double>();
    const Vector3d c = s->mesh.vertices[t[2]].cast<double>();
    const Vector3d centroid = (a + b + c) / 3;
    if ((centroid - s->head_center).norm() > 0.2) continue;
    const Vector3d sub[4] = {(4 * a + b + c) / 6, (a + 4 * b + c) / 6, (a + b + 4 * c) / 6,
                             centroid};
    int in = 0;
    for (const Vector3d& q : sub) in += s->InScalpRegion(q);
    if (in == 0) continue;
    total += TriangleArea(s->mesh, f) * in / 4.0;
    s->scalp_faces.push_back(f);
    s->scalp_cdf.push_back(total);
  }
  s->scalp_area = total;
}

// Landmarks of the procedural bust: the front-view template projected along −z onto the face
// (cranium + face, without ears and neck, so no landmark lands on an ear): the first hit of the ray
// through (x, y), or where the ray passes nearest the face when it misses it (jaw points just
// outside the outline), moved onto the whole bust's cached surface.
std::vector<Vector3d> ProceduralLandmarks(const Bust::Shape& s) {
  const ProceduralSdf& sdf = *s.procedural;
  const double z_front = sdf.Bounds().max().z() + 0.05;
  const double z_back = sdf.Bounds().min().z() - 0.05;
  std::vector<Vector3d> out(68);
  for (int i = 0; i < 68; ++i) {
    const Vector3d p = sdf.FromReference(Vector3d(ProceduralSdf::kLandmarkTemplate[i][0],
                                                  ProceduralSdf::kLandmarkTemplate[i][1], 0));
    // Sphere tracing of the analytic face distance from the front, at least 0.5 mm a step.
    double z = z_front, nearest_z = z_front, nearest_d = 1e9;
    while (z > z_back) {
      const double d = sdf.FaceDistance(Vector3d(p.x(), p.y(), z));
      if (d < nearest_d) nearest_d = d, nearest_z = z;
      if (d < 1e-6) break;
      z -= std::max(d, 5e-4);
    }
    if (z <= z_back) z = nearest_z;
    out[i] = s.Project(Vector3d(p.x(), p.y(), z), 8);
  }
  return out;
}

bool SameOptions(const BustOptions& a, const BustOptions& b) {
  return a.head_top_y == b.head_top_y && a.chin_y == b.chin_y &&
         a.head_half_width == b.head_half_width && a.nose_tip_z == b.nose_tip_z &&
         a.head_back_z == b.head_back_z && a.shoulder_half_width == b.shoulder_half_width &&
         a.shoulder_y == b.shoulder_y && a.cut_y == b.cut_y &&
         a.mesh_resolution == b.mesh_resolution && a.cranium_width_scale == b.cranium_width_scale &&
         a.cranium_shift_x == b.cranium_shift_x &&
         a.cranium_narrow_bottom_y == b.cranium_narrow_bottom_y &&
         a.cranium_narrow_top_y == b.cranium_narrow_top_y;
}

std::shared_ptr<const Bust::Shape> BuildProcedural(const BustOptions& options) {
  auto shape = std::make_shared<Bust::Shape>();
  shape->procedural = std::make_shared<ProceduralSdf>(options);
  const ProceduralSdf& sdf = *shape->procedural;
  Eigen::AlignedBox3d box = sdf.Bounds();
  box.min() -= Vector3d::Constant(kGridMargin);
  box.max() += Vector3d::Constant(kGridMargin);
  std::shared_ptr<const ProceduralSdf> source = shape->procedural;
  shape->grid = SdfGrid::Build([source](const Vector3d& p) { return source->Distance(p); }, box,
                               kGridSpacing, kBricking, 0.004);
  shape->head_center = sdf.HeadCenter();
  Eigen::AlignedBox3d mesh_box = sdf.Bounds();
  mesh_box.min() -= Vector3d::Constant(2 * options.mesh_resolution);
  mesh_box.max() += Vector3d::Constant(2 * options.mesh_resolution);
  const Bust::Shape& s = *shape;
  shape->mesh = MarchingTetrahedra([&](const Vector3d& p) { return s.Distance(p); }, mesh_box,
                                   options.mesh_resolution);
  // Move the vertices from the interpolated crossing onto the zero level set of the field.
  ParallelFor(0, static_cast<int64_t>(shape->mesh.vertices.size()), [&](int64_t i) {
    const Vector3d v = shape->mesh.vertices[i].cast<double>();
    Vector3d q = s.Project(v, 8);
    if ((q - v).norm() > 0.75 * options.mesh_resolution) q = v;
    shape->mesh.vertices[i] = q.cast<float>();
  });
  shape->landmarks = ProceduralLandmarks(*shape);
  ComputeScalpFaces(shape.get());
  return shape;
}

}  // namespace

Bust::Bust(std::shared_ptr<const Shape> shape, const Eigen::Isometry3d& pose)
    : shape_(std::move(shape)), pose_(pose) {
  inverse_rotation_ = pose.linear().transpose();
  inverse_translation_ = -(inverse_rotation_ * pose.translation());
  identity_ = pose.matrix().isIdentity(0.0);
}

Bust Bust::Procedural(const BustOptions& options) {
  options.Check();
  // One shape per option set, shared by every caller while any of them holds it.
  static std::mutex mutex;
  static std::vector<std::pair<BustOptions, std::weak_ptr<const Shape>>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  for (auto& [o, weak] : cache) {
    if (!SameOptions(o, options)) continue;
    if (auto shape = weak.lock()) return Bust(shape, Eigen::Isometry3d::Identity());
  }
  std::shared_ptr<const Shape> shape = BuildProcedural(options);
  cache.erase(
      std::remove_if(cache.begin(), cache.end(), [](const auto& e) { return e.second.expired(); }),
      cache.end());
  cache.emplace_back(options, shape);
  // Keep the default bust alive for the whole process: it is asked for again and again.
  static std::shared_ptr<const Shape> keep_default;
  if (SameOptions(options, BustOptions{})) keep_default = shape;
  return Bust(shape, Eigen::Isometry3d::Identity());
}

Bust Bust::FromObj(const std::string& path) {
  TriangleMesh mesh = ReadMeshObj(path);
  auto shape = std::make_shared<Shape>();
  const Bust reference = Procedural();
  shape->reference = reference.shape_;
  shape->procedural = reference.shape_->procedural;
  shape->head_center = reference.shape_->head_center;
  auto distance = std::make_shared<const MeshDistance>(mesh);
  Eigen::AlignedBox3d box = distance->bounds();
  box.min() -= Vector3d::Constant(kGridMargin);
  box.max() += Vector3d::Constant(kGridMargin);
  shape->grid =
      SdfGrid::Build([distance](const Vector3d& p) { return distance->SignedDistance(p); }, box,
                     kGridSpacing, kBricking, 0.004);
  shape->mesh = std::move(mesh);
  for (const Vector3d& l : reference.shape_->landmarks) {
    Vector3d closest;
    distance->SignedDistance(l, &closest);
    shape->landmarks.push_back(closest);
  }
  ComputeScalpFaces(shape.get());
  return Bust(shape, Eigen::Isometry3d::Identity());
}

Bust Bust::Posed(const Eigen::Isometry3d& pose) const { return Bust(shape_, pose * pose_); }

double Bust::SignedDistance(const Vector3d& p) const { return shape_->Distance(ToShape(p)); }

Vector3d Bust::Normal(const Vector3d& p) const {
  const Vector3d n = shape_->Normal(ToShape(p));
  return identity_ ? n : Vector3d(pose_.linear() * n);
}

std::optional<double> Bust::RayCast(const Vector3d& origin, const Vector3d& direction,
                                    double t_max) const {
  return shape_->RayCast(ToShape(origin), inverse_rotation_ * direction, t_max);
}

Vector3d Bust::PushOutside(const Vector3d& p, double margin) const {
  const Vector3d q = ToShape(p);
  const double d = shape_->Distance(q);
  if (d >= margin) return p;
  // Along the normal at q, find where the field reaches `margin`: bracket, then close in on the
  // crossing by regula falsi with the Illinois correction (the field is a close but not exact
  // distance deep inside, so a single step could miss the shell; it is nearly linear along the
  // normal, so this takes a few steps where bisection took about 17).
  const Vector3d n = shape_->Normal(q);
  double lo = 0, hi = margin - d;
  double f_lo = d - margin, f_hi = shape_->Distance(q + hi * n) - margin;
  for (int it = 0; it < 20 && f_hi < 0; ++it) {
    lo = hi, f_lo = f_hi, hi *= 1.5;
    f_hi = shape_->Distance(q + hi * n) - margin;
  }
  int side = 0;       // which end the last step kept: -1 lo, +1 hi
  double gap = f_hi;  // the field's true excess at hi (f_hi may be halved)
  for (int it = 0; it < 40 && hi - lo > 1e-7 && gap > 1e-9; ++it) {
    double t = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    const double f = shape_->Distance(q + t * n) - margin;
    if (f < 0) {
      lo = t, f_lo = f;
      if (side == -1) f_hi *= 0.5;  // Illinois: the far end stayed twice
      side = -1;
    } else {
      hi = t, f_hi = gap = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  const Vector3d out = q + hi * n;
  return identity_ ? out : Vector3d(pose_ * out);
}

TriangleMesh Bust::Mesh() const {
  TriangleMesh m = shape_->mesh;
  const Eigen::Isometry3f pose = pose_.cast<float>();
  for (Eigen::Vector3f& v : m.vertices) v = pose * v;
  return m;
}

std::vector<Vector3d> Bust::Landmarks() const {
  std::vector<Vector3d> out = shape_->landmarks;
  for (Vector3d& l : out) l = pose_ * l;
  return out;
}

Vector3d Bust::HeadCenter() const { return pose_ * shape_->head_center; }

bool Bust::OnScalp(const Vector3d& p, double tolerance) const {
  const Vector3d q = ToShape(p);
  if (std::abs(shape_->Distance(q)) > tolerance) return false;
  return shape_->InScalpRegion(q);
}

double Bust::ScalpArea() const { return shape_->scalp_area; }

std::vector<ScalpPoint> Bust::SampleScalp(int count, uint64_t seed) const {
  CheckArgument(count >= 0, "SampleScalp: count must be >= 0, got " + std::to_string(count));
  const Shape& s = *shape_;
  if (count == 0 || s.scalp_faces.empty()) return {};
  // Weighted sample elimination (Yuksel 2015): draw 5× candidates uniformly by area, then drop
  // the most crowded candidate until `count` remain.
  const int n = 5 * count;
  Rng rng(seed);
  std::vector<Vector3d> cand;
  cand.reserve(n);
  int attempts = 0;
  while (static_cast<int>(cand.size()) < n) {
    CheckArgument(++attempts < 50 * n + 1000, "SampleScalp: the scalp region is degenerate");
    const double u = rng.Uniform() * s.scalp_area;
    const int k = static_cast<int>(std::upper_bound(s.scalp_cdf.begin(), s.scalp_cdf.end(), u) -
                                   s.scalp_cdf.begin());
    const Eigen::Vector3i& t =
        s.mesh.faces[s.scalp_faces[std::min<size_t>(k, s.scalp_faces.size() - 1)]];
    double r1 = rng.Uniform(), r2 = rng.Uniform();
    if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
    const Vector3d a = s.mesh.vertices[t[0]].cast<double>();
    const Vector3d p = a + r1 * (s.mesh.vertices[t[1]].cast<double>() - a) +
                       r2 * (s.mesh.vertices[t[2]].cast<double>() - a);
    const Vector3d q = s.Project(p);
    if (std::abs(s.Distance(q)) > 1e-4 || !s.InScalpRegion(q)) continue;
    cand.push_back(q);
  }
  const double r_max = std::sqrt(s.scalp_area / (2 * std::sqrt(3.0) * count));
  const double r_min = r_max * (1 - std::pow(double(count) / n, 1.5)) * 0.65;
  const double reach = 2 * r_max;
  // Hash grid of cell `reach` for neighbour lists.
  auto cell_key = [&](const Vector3d& p) {
    const Eigen::Vector3i c = (p / reach).array().floor().cast<int>();
    return (static_cast<int64_t>(c.x() + 4096) << 40) | (static_cast<int64_t>(c.y() + 4096) << 20) |
           static_cast<int64_t>(c.z() + 4096);
  };
  std::unordered_map<int64_t, std::vector<int>> cells;
  for (int i = 0; i < n; ++i) cells[cell_key(cand[i])].push_back(i);
  std::vector<std::vector<std::pair<int, double>>> neighbours(n);
  std::vector<double> weight(n, 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3i c = (cand[i] / reach).array().floor().cast<int>();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Vector3d probe = (c + Eigen::Vector3i(dx, dy, dz)).cast<double>() * reach +
                                 Vector3d::Constant(0.5 * reach);
          auto it = cells.find(cell_key(probe));
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j == i) continue;
            const double d = (cand[i] - cand[j]).norm();
            if (d >= reach) continue;
            const double w = std::pow(1 - std::max(d, r_min) / reach, 8);
            neighbours[i].emplace_back(j, w);
            weight[i] += w;
          }
        }
  }
  std::vector<char> removed(n, 0);
  std::priority_queue<std::pair<double, int>> heap;
  for (int i = 0; i < n; ++i) heap.emplace(weight[i], -i);  // ties: lowest index first
  int remaining = n;
  while (remaining > count) {
    const auto [w, neg] = heap.top();
    heap.pop();
    const int i = -neg;
    if (removed[i] || w != weight[i]) continue;  // stale entry
    removed[i] = 1;
    --remaining;
    for (const auto& [j, wij] : neighbours[i]) {
      if (removed[j]) continue;
      weight[j] -= wij;
      heap.emplace(weight[j], -j);
    }
  }
  std::vector<ScalpPoint> out;
  out.reserve(count);
  for (int i = 0; i < n; ++i) {
    if (removed[i]) continue;
    ScalpPoint sp;
    const Vector3d rel = cand[i] - s.head_center;
    sp.azimuth = std::atan2(rel.x(), rel.z());
    sp.elevation = std::atan2(rel.y(), std::hypot(rel.x(), rel.z()));
    sp.position = pose_ * cand[i];
    sp.normal = pose_.linear() * s.Normal(cand[i]);
    out.push_back(sp);
  }
  return out;
}

std::vector<float> BustDepthMap(const Bust& bust, int size) {
  CheckArgument(size >= 1 && size <= 16384,
                "BustDepthMap: size must lie in [1, 16384], got " + std::to_string(size));
  const ImageCamera camera(size);
  const double z_min = ModelBox::Origin().z();
  const double depth = ModelBox::Size().z();
  const double z_max = z_min + depth;
  std::vector<float> out(static_cast<size_t>(size) * size, 0.0f);
  ParallelFor(0, size, [&](int64_t v) {
    for (int u = 0; u < size; ++u) {
      const Eigen::Vector2d xy = camera.PixelCenter(u, static_cast<int>(v));
      const std::optional<double> t =
          bust.RayCast(Vector3d(xy.x(), xy.y(), z_max), Vector3d(0, 0, -1), depth);
      if (!t) continue;
      out[v * size + u] = static_cast<float>(std::clamp((z_max - *t - z_min) / depth, 0.0, 1.0));
    }
  });
  return out;
}

}  // namespace hairgan
