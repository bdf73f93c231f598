#include "hairgan/synth/orientation_field.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"
#include "hairgan/synth/lattice.h"
#include "hairgan/synth/rough_shape_data.h"

namespace hairgan {

using synth_internal::Lattice;

struct GrowthField::Data {
  Lattice lattice;
  std::vector<Eigen::Vector3f> field;  // per lattice node, unit or zero
  explicit Data(const Lattice& l) : lattice(l), field(l.size(), Eigen::Vector3f::Zero()) {}
};

namespace {

Eigen::Vector3d Sample(const GrowthField::Data& data, const Eigen::Vector3d& p,
                       const Eigen::Vector3d* reference) {
  const Eigen::Vector3d l = data.lattice.PointToLattice(p);
  if (l.x() < 0 || l.y() < 0 || l.z() < 0 || l.x() > data.lattice.nx() - 1 ||
      l.y() > data.lattice.ny() - 1 || l.z() > data.lattice.nz() - 1)
    return Eigen::Vector3d::Zero();
  int64_t idx[8];
  double w[8];
  data.lattice.Corners(l, idx, w);
  // Corners are sign-aligned to the heaviest known corner (so they never cancel among
  // themselves), then the sum is flipped to agree with the reference, if any.
  int best = -1;
  for (int c = 0; c < 8; ++c)
    if (data.field[idx[c]].squaredNorm() > 0 && (best < 0 || w[c] > w[best])) best = c;
  if (best < 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d ref = data.field[idx[best]].cast<double>();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d v = data.field[idx[c]].cast<double>();
    sum += (v.dot(ref) < 0 ? -w[c] : w[c]) * v;
  }
  if (reference && sum.dot(*reference) < 0) sum = -sum;
  const double n = sum.norm();
  // Less than ~30 % of the weight on known vectors (or cancelling ones): no data here.
  return n > 0.3 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
}

}  // namespace

void FieldOptions::Check() const {
  CheckArgument(smoothing_iterations >= 0 && smoothing_iterations <= 50,
                "field: smoothing_iterations must be in [0, 50], got " +
                    std::to_string(smoothing_iterations));
  CheckArgument(tangent_band >= 0, "field: tangent_band must be >= 0 m");
  CheckArgument(extension_band >= 0, "field: extension_band must be >= 0 m");
}

Eigen::Vector3d GrowthField::SampleField(const Eigen::Vector3d& p) const {
  return Sample(*data_, p, nullptr);
}
Eigen::Vector3d GrowthField::SampleField(const Eigen::Vector3d& p,
                                         const Eigen::Vector3d& reference) const {
  return Sample(*data_, p, &reference);
}
Eigen::Vector3f GrowthField::At(int d, int h, int w) const {
  const int p = data_->lattice.pad();
  return data_->field[data_->lattice.Index(w + p, h + p, d + p)];
}
void GrowthField::Set(int d, int h, int w, const Eigen::Vector3f& v) {
  const int p = data_->lattice.pad();
  data_->field[data_->lattice.Index(w + p, h + p, d + p)] = v;
}
const VoxelGrid& GrowthField::grid() const { return data_->lattice.grid(); }

GrowthField BuildGrowthField(const FieldOptions& options, const Volume& volume,
                             const RoughShape& shape) {
  options.Check();
  const RoughShape::Data& sd = shape.data();
  const Lattice& lat = sd.lattice;
  CheckArgument(volume.channels == 3 && volume.depth == lat.grid().depth() &&
                    volume.height == lat.grid().height() && volume.width == lat.grid().width(),
                "field: the volume does not match the rough shape's grid");
  auto data = std::make_shared<GrowthField::Data>(lat);
  std::vector<Eigen::Vector3f>& f = data->field;
  const int pad = lat.pad();
  const float band = static_cast<float>(options.extension_band);
  std::vector<uint8_t> active(lat.size(), 0), known(lat.size(), 0);
  for (int64_t i = 0; i < lat.size(); ++i) active[i] = sd.occupancy[i] || sd.sdf[i] < band;
  std::deque<int64_t> queue;
  for (int d = 0; d < volume.depth; ++d)
    for (int h = 0; h < volume.height; ++h)
      for (int w = 0; w < volume.width; ++w) {
        const int64_t i = lat.Index(w + pad, h + pad, d + pad);
        const Eigen::Vector3f v = volume.Vector(d, h, w);
        if (!sd.occupancy[i] || !(v.squaredNorm() > 0.25f)) continue;
        f[i] = v.normalized();
        known[i] = 1;
        queue.push_back(i);
      }

  auto for_neighbours = [&](int64_t idx, auto&& visit) {
    const int ci = int(idx % lat.nx()), cj = int((idx / lat.nx()) % lat.ny()),
              ck = int(idx / (int64_t{lat.nx()} * lat.ny()));
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!lat.InRange(ci + di, cj + dj, ck + dk)) continue;
          visit(lat.Index(ci + di, cj + dj, ck + dk), di * di + dj * dj + dk * dk);
        }
  };
  static const float kWeight[4] = {1.0f, 0.6065f, 0.3679f, 0.2231f};  // exp(−r²/2)

  // 2. Breadth-first extension into unknown active nodes.
  while (!queue.empty()) {
    const int64_t idx = queue.front();
    queue.pop_front();
    for_neighbours(idx, [&](int64_t n, int) {
      if (!active[n] || known[n]) return;
      Eigen::Vector3f ref = Eigen::Vector3f::Zero(), sum = Eigen::Vector3f::Zero();
      for_neighbours(n, [&](int64_t m, int r2) {
        if (!known[m]) return;
        if (ref.squaredNorm() == 0) ref = f[m];
        sum += (f[m].dot(ref) < 0 ? -kWeight[r2] : kWeight[r2]) * f[m];
      });
      f[n] = sum.squaredNorm() > 1e-12f ? sum.normalized() : ref;
      known[n] = 1;
      queue.push_back(n);
    });
  }

  // 3. Sign-aligned smoothing (Jacobi passes).
  std::vector<int64_t> nodes;
  for (int64_t i = 0; i < lat.size(); ++i)
    if (known[i]) nodes.push_back(i);
  std::vector<Eigen::Vector3f> next(f);
  for (int it = 0; it < options.smoothing_iterations; ++it) {
    ParallelFor(0, static_cast<int64_t>(nodes.size()), [&](int64_t q) {
      const int64_t idx = nodes[q];
      const Eigen::Vector3f centre = f[idx];
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for_neighbours(idx, [&](int64_t m, int r2) {
        if (!known[m]) return;
        sum += (f[m].dot(centre) < 0 ? -kWeight[r2] : kWeight[r2]) * f[m];
      });
      next[idx] = sum.squaredNorm() > 1e-12f ? sum.normalized() : centre;
    });
    f.swap(next);
  }

  // 4. Tangent to the rough surface near it.
  if (options.tangent_band > 0) {
    const double tb = options.tangent_band;
    ParallelFor(0, static_cast<int64_t>(nodes.size()), [&](int64_t q) {
      const int64_t idx = nodes[q];
      const double s = sd.sdf[idx];
      if (s < -tb) return;
      const double weight = s >= 0 ? 1.0 : 1.0 + s / tb;
      const Eigen::Vector3d l =
          Eigen::Vector3d(double(idx % lat.nx()), double((idx / lat.nx()) % lat.ny()),
                          double(idx / (int64_t{lat.nx()} * lat.ny())));
      Eigen::Vector3d g;
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[a] = 1;
        g[a] = sd.SampleSdf(l + e) - sd.SampleSdf(l - e);
      }
      g = lat.GradientToModel(g);
      if (g.norm() < 1e-9) return;
      const Eigen::Vector3d n = g.normalized();
      Eigen::Vector3d v = f[idx].cast<double>();
      v -= weight * v.dot(n) * n;
      if (v.norm() > 1e-3) f[idx] = v.normalized().cast<float>();
    });
  }
  return GrowthField(std::move(data));
}

}  // namespace hairgan
