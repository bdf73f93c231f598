#include "hairgan/bust/sdf_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan::bust_internal {

namespace {

inline double Lerp(double a, double b, double t) { return a + (b - a) * t; }

// Tri-linear interpolation of the 8 samples of a cell at local coordinates (fx, fy, fz) ∈ [0,1]³;
// `at(dx, dy, dz)` returns the corner sample.
template <typename At>
inline double Trilinear(const At& at, double fx, double fy, double fz) {
  const double c00 = Lerp(at(0, 0, 0), at(1, 0, 0), fx);
  const double c10 = Lerp(at(0, 1, 0), at(1, 1, 0), fx);
  const double c01 = Lerp(at(0, 0, 1), at(1, 0, 1), fx);
  const double c11 = Lerp(at(0, 1, 1), at(1, 1, 1), fx);
  return Lerp(Lerp(c00, c10, fy), Lerp(c01, c11, fy), fz);
}

}  // namespace

SdfGrid SdfGrid::Build(std::function<double(const Eigen::Vector3d&)> distance,
                       const Eigen::AlignedBox3d& box, double h, int bricking, double extra_band) {
  CheckArgument(h > 0 && bricking >= 1, "SdfGrid: bad spacing");
  SdfGrid g;
  g.h_ = h;
  g.b_ = bricking;
  g.coarse_h_ = h * bricking;
  g.inv_coarse_h_ = 1.0 / g.coarse_h_;
  g.brick_samples_ = (bricking + 1) * (bricking + 1) * (bricking + 1);
  const Eigen::Vector3d size = box.sizes();
  g.nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / g.coarse_h_)));
  g.ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / g.coarse_h_)));
  g.nz_ = std::max(1, static_cast<int>(std::ceil(size.z() / g.coarse_h_)));
  g.lo_ = box.min();
  g.box_ = Eigen::AlignedBox3d(g.lo_, g.lo_ + g.coarse_h_ * Eigen::Vector3d(g.nx_, g.ny_, g.nz_));
  const int sx = g.nx_ + 1, sy = g.ny_ + 1, sz = g.nz_ + 1;
  g.coarse_.resize(static_cast<size_t>(sx) * sy * sz);
  // One z slice per task; each sample is written once (the distance must be thread-safe).
  ParallelFor(0, sz, [&](int64_t k) {
    for (int j = 0; j < sy; ++j) {
      for (int i = 0; i < sx; ++i) {
        const Eigen::Vector3d p = g.lo_ + g.coarse_h_ * Eigen::Vector3d(i, j, k);
        g.coarse_[i + static_cast<size_t>(sx) * (j + static_cast<size_t>(sy) * k)] =
            static_cast<float>(distance(p));
      }
    }
  });
  // Lower bound on the box faces: the smallest face sample minus half a coarse diagonal.
  double face_min = std::numeric_limits<double>::infinity();
  for (int k = 0; k < sz; ++k)
    for (int j = 0; j < sy; ++j)
      for (int i = 0; i < sx; ++i) {
        if (i != 0 && j != 0 && k != 0 && i != sx - 1 && j != sy - 1 && k != sz - 1) continue;
        face_min = std::min<double>(face_min, g.coarse_[i + size_t(sx) * (j + size_t(sy) * k)]);
      }
  g.margin_ = std::max(0.0, face_min - 0.5 * std::sqrt(3.0) * g.coarse_h_);

  // Every point of a cell is within half a diagonal of one of its corners.
  const double threshold = 0.5 * std::sqrt(3.0) * g.coarse_h_ + extra_band;
  g.brick_.assign(static_cast<size_t>(g.nx_) * g.ny_ * g.nz_, -1);
  int32_t bricks = 0;
  for (int k = 0; k < g.nz_; ++k)
    for (int j = 0; j < g.ny_; ++j)
      for (int i = 0; i < g.nx_; ++i) {
        double m = std::numeric_limits<double>::infinity();
        for (int c = 0; c < 8; ++c) {
          const int a = i + (c & 1), b = j + ((c >> 1) & 1), d = k + (c >> 2);
          m = std::min(m, std::abs(double(g.coarse_[a + size_t(sx) * (b + size_t(sy) * d)])));
        }
        if (m < threshold) g.brick_[i + size_t(g.nx_) * (j + size_t(g.ny_) * k)] = bricks++;
      }
  g.brick_data_.resize(static_cast<size_t>(bricks) * g.brick_samples_);
  g.lazy_ = std::make_unique<Lazy>();
  g.lazy_->cell_of_brick.resize(bricks);
  for (size_t c = 0; c < g.brick_.size(); ++c)
    if (g.brick_[c] >= 0) g.lazy_->cell_of_brick[g.brick_[c]] = static_cast<int64_t>(c);
  g.lazy_->ready = std::make_unique<std::atomic<uint8_t>[]>(bricks);
  for (int32_t b = 0; b < bricks; ++b) g.lazy_->ready[b].store(0, std::memory_order_relaxed);
  g.lazy_->distance = std::move(distance);
  return g;
}

void SdfGrid::Fill(int32_t b) const {
  std::lock_guard<std::mutex> lock(lazy_->locks[b % 64]);
  if (lazy_->ready[b].load(std::memory_order_acquire)) return;
  const int64_t c = lazy_->cell_of_brick[b];
  const int i = static_cast<int>(c % nx_);
  const int j = static_cast<int>((c / nx_) % ny_);
  const int k = static_cast<int>(c / (int64_t(nx_) * ny_));
  const Eigen::Vector3d corner = lo_ + coarse_h_ * Eigen::Vector3d(i, j, k);
  float* out = &brick_data_[static_cast<size_t>(b) * brick_samples_];
  const int bs = b_ + 1;
  for (int cz = 0; cz < bs; ++cz)
    for (int cy = 0; cy < bs; ++cy)
      for (int cx = 0; cx < bs; ++cx)
        out[cx + bs * (cy + bs * cz)] =
            static_cast<float>(lazy_->distance(corner + h_ * Eigen::Vector3d(cx, cy, cz)));
  lazy_->ready[b].store(1, std::memory_order_release);
}

void SdfGrid::FillAll() const {
  ParallelFor(0, brick_count(), [&](int64_t b) {
    if (!lazy_->ready[b].load(std::memory_order_acquire)) Fill(static_cast<int32_t>(b));
  });
}

double SdfGrid::Inside(const Eigen::Vector3d& p) const {
  const double ux = (p.x() - lo_.x()) * inv_coarse_h_;
  const double uy = (p.y() - lo_.y()) * inv_coarse_h_;
  const double uz = (p.z() - lo_.z()) * inv_coarse_h_;
  const int i = std::min(std::max(static_cast<int>(ux), 0), nx_ - 1);
  const int j = std::min(std::max(static_cast<int>(uy), 0), ny_ - 1);
  const int k = std::min(std::max(static_cast<int>(uz), 0), nz_ - 1);
  const int32_t b = brick_[i + static_cast<size_t>(nx_) * (j + static_cast<size_t>(ny_) * k)];
  if (b < 0) {
    const size_t sx = nx_ + 1, sxy = sx * (ny_ + 1);
    const float* base = &coarse_[i + sx * j + sxy * k];
    return Trilinear([&](int dx, int dy, int dz) { return double(base[dx + sx * dy + sxy * dz]); },
                     ux - i, uy - j, uz - k);
  }
  if (!lazy_->ready[b].load(std::memory_order_acquire)) Fill(b);
  const double lx = (ux - i) * b_, ly = (uy - j) * b_, lz = (uz - k) * b_;
  const int a = std::min(static_cast<int>(lx), b_ - 1);
  const int bb = std::min(static_cast<int>(ly), b_ - 1);
  const int c = std::min(static_cast<int>(lz), b_ - 1);
  const size_t bs = b_ + 1, bs2 = bs * bs;
  const float* base = &brick_data_[static_cast<size_t>(b) * brick_samples_ + a + bs * bb + bs2 * c];
  return Trilinear([&](int dx, int dy, int dz) { return double(base[dx + bs * dy + bs2 * dz]); },
                   lx - a, ly - bb, lz - c);
}

double SdfGrid::Distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d& lo = box_.min();
  const Eigen::Vector3d& hi = box_.max();
  if (p.x() >= lo.x() && p.y() >= lo.y() && p.z() >= lo.z() && p.x() <= hi.x() && p.y() <= hi.y() &&
      p.z() <= hi.z()) {
    return Inside(p);
  }
  const Eigen::Vector3d q = p.cwiseMax(lo).cwiseMin(hi);
  const double outside = (p - q).norm();
  // Both are lower bounds of the true distance (1-Lipschitz field; surface inside the box).
  return std::max(outside + margin_, Inside(q) - outside);
}

}  // namespace hairgan::bust_internal
