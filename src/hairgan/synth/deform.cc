#include "hairgan/synth/deform.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <atomic>
#include <cmath>
#include <mutex>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Front-surface z (m) of the rough shape per voxel column (h·W + w); −∞ where the column is empty.
std::vector<double> FrontZ(const RoughShape& shape) {
  const VoxelGrid& g = shape.grid();
  std::vector<double> z(int64_t{g.height()} * g.width(), -1e9);
  for (int h = 0; h < g.height(); ++h)
    for (int w = 0; w < g.width(); ++w)
      for (int d = 0; d < g.depth(); ++d)
        if (shape.Occupied(d, h, w)) {
          z[int64_t{h} * g.width() + w] = g.VoxelCenter(d, h, w).z() + 0.5 * g.step();
          break;
        }
  return z;
}

}  // namespace

void DeformOptions::Check() const {
  CheckArgument(data_weight >= 0 && smooth_weight >= 0 && stay_weight > 0,
                "deform: weights must be >= 0 (stay_weight > 0)");
  CheckArgument(visible_depth >= 0, "deform: visible_depth must be >= 0 m");
  CheckArgument(min_confidence >= 0 && min_confidence <= 1,
                "deform: min_confidence must be in [0, 1]");
  CheckArgument(max_displacement > 0, "deform: max_displacement must be > 0 m");
  CheckArgument(bust_margin >= 0, "deform: bust_margin must be >= 0 m");
}

DeformStats DeformStrandsToImage(const DeformOptions& options, const Maps& maps,
                                 const RoughShape& shape, const Bust* bust, HairModel* hair) {
  options.Check();
  CheckArgument(maps.channels >= 3 && maps.width == maps.height && maps.width > 0,
                "deform: maps must be [>= 3, S, S]");
  const ImageCamera camera(maps.width);
  const VoxelGrid& grid = shape.grid();
  const std::vector<double> front = FrontZ(shape);
  // Map direction (unit, model x/y) and confidence at a point; confidence 0 when not visible.
  auto sample = [&](const Eigen::Vector3d& p, Eigen::Vector2d* dir) {
    const Eigen::Vector2d uv = camera.PointToPixel(p);
    const int u = int(std::floor(uv.x())), v = int(std::floor(uv.y()));
    if (u < 0 || v < 0 || u >= maps.width || v >= maps.height) return 0.0;
    int d, h, w;
    if (!grid.PointToIndex(Eigen::Vector3d(p.x(), p.y(), ModelBox::Center().z()), &d, &h, &w))
      return 0.0;
    if (p.z() < front[int64_t{h} * grid.width() + w] - options.visible_depth) return 0.0;
    const double c = maps.at(2, v, u);
    if (c < options.min_confidence) return 0.0;
    const Eigen::Vector2d m(2.0 * maps.at(0, v, u) - 1, 2.0 * maps.at(1, v, u) - 1);
    if (m.norm() < 0.5) return 0.0;
    *dir = m.normalized();
    return c;
  };
  std::atomic<int64_t> deformed{0};
  std::mutex mutex;
  double angle_before = 0, angle_after = 0;
  int64_t angle_count = 0;
  ParallelFor(0, static_cast<int64_t>(hair->strands.size()), [&](int64_t s) {
    Strand& strand = hair->strands[s];
    const int n = static_cast<int>(strand.size());
    if (n < 3) return;
    std::vector<Eigen::Vector2d> target(n - 1);
    std::vector<double> conf(n - 1, 0.0), len(n - 1, 0.0);
    int data_terms = 0;
    for (int i = 0; i + 1 < n; ++i) {
      const Eigen::Vector3d a = strand[i].cast<double>(), b = strand[i + 1].cast<double>();
      const Eigen::Vector2d seg(b.x() - a.x(), b.y() - a.y());
      len[i] = seg.norm();
      if (len[i] < 1e-9) continue;
      Eigen::Vector2d da, db;
      const double ca = sample(a, &da), cb = sample(b, &db);
      if (ca <= 0 || cb <= 0) continue;
      Eigen::Vector2d t = da.dot(db) < 0 ? Eigen::Vector2d(da - db) : Eigen::Vector2d(da + db);
      if (t.norm() < 1e-9) continue;
      t.normalize();
      if (t.dot(seg) < 0) t = -t;  // the map is followed up to sign, like the field
      target[i] = t;
      conf[i] = 0.5 * (ca + cb);
      ++data_terms;
    }
    if (data_terms == 0 || options.data_weight == 0) return;
    // Scale-free residuals: data and smoothness in units of the mean segment length, stay in
    // units of max_displacement.
    double mean_len = 0;
    for (double l : len) mean_len += l;
    mean_len = std::max(1e-6, mean_len / (n - 1));
    // Unknowns: X_1..X_{n-1} (index i − 1), one coordinate at a time.
    const int m = n - 1;
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<double> rhs_x, rhs_y;
    int row = 0;
    auto add_row = [&](std::initializer_list<std::pair<int, double>> terms, double bx, double by) {
      for (const auto& [point, coefficient] : terms)
        if (point >= 1) triplets.emplace_back(row, point - 1, coefficient);
      rhs_x.push_back(bx);
      rhs_y.push_back(by);
      ++row;
    };
    const Eigen::Vector2d root(strand[0].x(), strand[0].y());
    auto P = [&](int i) { return Eigen::Vector2d(strand[i].x(), strand[i].y()); };
    // Known X_0 terms move to the right-hand side.
    auto fixed = [&](int point, double coefficient) {
      return point == 0 ? Eigen::Vector2d(-coefficient * root) : Eigen::Vector2d::Zero();
    };
    for (int i = 0; i + 1 < n; ++i) {
      if (conf[i] <= 0) continue;
      const double w = std::sqrt(options.data_weight * conf[i]) / mean_len;
      const Eigen::Vector2d b = w * len[i] * target[i] + fixed(i, -w);
      add_row({{i + 1, w}, {i, -w}}, b.x(), b.y());
    }
    const double ws = std::sqrt(options.smooth_weight) / mean_len;
    for (int i = 1; i + 1 < n; ++i) {
      const Eigen::Vector2d lap = P(i - 1) - 2 * P(i) + P(i + 1);
      const Eigen::Vector2d b = ws * lap + fixed(i - 1, ws);
      add_row({{i - 1, ws}, {i, -2 * ws}, {i + 1, ws}}, b.x(), b.y());
    }
    const double wc = std::sqrt(options.stay_weight) / options.max_displacement;
    for (int i = 1; i < n; ++i) {
      const Eigen::Vector2d b = wc * P(i);
      add_row({{i, wc}}, b.x(), b.y());
    }
    Eigen::SparseMatrix<double> A(row, m);
    A.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::SparseMatrix<double> AtA = A.transpose() * A;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(AtA);
    if (solver.info() != Eigen::Success) return;
    const Eigen::VectorXd bx = Eigen::Map<Eigen::VectorXd>(rhs_x.data(), row);
    const Eigen::VectorXd by = Eigen::Map<Eigen::VectorXd>(rhs_y.data(), row);
    const Eigen::VectorXd x = solver.solve(A.transpose() * bx),
                          y = solver.solve(A.transpose() * by);
    Strand before = strand;
    for (int i = 1; i < n; ++i) {
      Eigen::Vector2d move = Eigen::Vector2d(x[i - 1], y[i - 1]) - P(i);
      if (move.norm() > options.max_displacement) move *= options.max_displacement / move.norm();
      Eigen::Vector3d q = strand[i].cast<double>() + Eigen::Vector3d(move.x(), move.y(), 0);
      if (bust && bust->SignedDistance(q) < options.bust_margin)
        q = bust->PushOutside(q, options.bust_margin);
      strand[i] = q.cast<float>();
    }
    ++deformed;
    double sb = 0, sa = 0;
    int count = 0;
    for (int i = 0; i + 1 < n; ++i) {
      if (conf[i] <= 0) continue;
      auto angle = [&](const Strand& st) {
        const Eigen::Vector2d seg((st[i + 1] - st[i]).x(), (st[i + 1] - st[i]).y());
        return std::acos(std::clamp(std::abs(seg.normalized().dot(target[i])), 0.0, 1.0)) * 180 /
               kPi;
      };
      sb += angle(before);
      sa += angle(strand);
      ++count;
    }
    std::lock_guard<std::mutex> lock(mutex);
    angle_before += sb;
    angle_after += sa;
    angle_count += count;
  });
  DeformStats stats;
  stats.strands_deformed = deformed;
  if (angle_count > 0) {
    stats.mean_angle_before = angle_before / angle_count;
    stats.mean_angle_after = angle_after / angle_count;
  }
  return stats;
}

}  // namespace hairgan
