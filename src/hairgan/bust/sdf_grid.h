// A cached signed-distance field: a coarse grid over a box, refined by fine bricks near the
// surface (internal to the bust layer).
//
// Layout: the box [lo, lo + n·H] is cut into nx × ny × nz coarse cells of edge H = B·h. Coarse
// samples sit at the cell corners, index (i + (nx+1)·(j + (ny+1)·k)) for corner (i, j, k) along
// (x, y, z). A cell whose corners lie within `band` of the surface carries a brick: (B+1)³ fine
// samples of spacing h, index (a + (B+1)·(b + (B+1)·c)). A query interpolates tri-linearly in the
// brick of its cell, or in the coarse grid where the cell has none. Outside the box the value is a
// lower bound of the distance (the box holds the whole surface with a margin), so sphere tracing
// stays safe. Bricks are filled lazily, on their first query (thread-safe), so building costs only
// the coarse samples and a query touches only the bricks it needs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace hairgan::bust_internal {

class SdfGrid {
 public:
  SdfGrid() = default;
  // Samples `distance` (metres, < 0 inside) over `box` (which must contain the surface with a
  // margin of at least a few fine cells) with fine spacing h and B fine cells per coarse cell.
  // Bricks are made where a coarse cell's smallest |corner value| is below half the cell
  // diagonal + `extra_band`, so every cell the surface crosses has one.
  // `distance` is kept (by value) for the lazy bricks: it must own what it refers to.
  static SdfGrid Build(std::function<double(const Eigen::Vector3d&)> distance,
                       const Eigen::AlignedBox3d& box, double h, int bricking, double extra_band);
  // Fills every brick now (in parallel).
  void FillAll() const;

  double Distance(const Eigen::Vector3d& p) const;
  const Eigen::AlignedBox3d& box() const { return box_; }
  double fine_spacing() const { return h_; }
  int64_t brick_count() const { return static_cast<int64_t>(brick_data_.size()) / brick_samples_; }
  int64_t sample_count() const { return static_cast<int64_t>(coarse_.size() + brick_data_.size()); }

 private:
  double Inside(const Eigen::Vector3d& p) const;  // p within box_
  void Fill(int32_t brick) const;                 // computes the samples of one brick
  struct Lazy {
    std::function<double(const Eigen::Vector3d&)> distance;
    std::vector<int64_t> cell_of_brick;
    std::unique_ptr<std::atomic<uint8_t>[]> ready;
    std::mutex locks[64];
  };
  std::unique_ptr<Lazy> lazy_;

  Eigen::AlignedBox3d box_;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
  double h_ = 0, coarse_h_ = 0, inv_coarse_h_ = 0;
  int b_ = 1, brick_samples_ = 1;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  double margin_ = 0;                      // lower bound of the distance on the box faces
  std::vector<float> coarse_;              // (nx+1)(ny+1)(nz+1)
  std::vector<int32_t> brick_;             // per coarse cell: brick number or -1
  mutable std::vector<float> brick_data_;  // filled lazily
};

}  // namespace hairgan::bust_internal
