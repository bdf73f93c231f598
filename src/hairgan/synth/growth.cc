#include "hairgan/synth/growth.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hairgan/core/errors.h"
#include "hairgan/core/random.h"
#include "hairgan/core/threads.h"

namespace hairgan {
namespace {

constexpr double kPi = 3.14159265358979323846;

double StepOf(const GrowthOptions& o, const RoughShape& shape) {
  return o.step > 0 ? o.step : 0.5 * shape.grid().step();
}

// Voxel index (d·H + h)·W + w of a point, or −1 outside the grid.
int64_t VoxelOf(const VoxelGrid& grid, const Eigen::Vector3d& p) {
  int d, h, w;
  if (!grid.PointToIndex(p, &d, &h, &w)) return -1;
  return (int64_t{d} * grid.height() + h) * grid.width() + w;
}

// Marks voxels within `radius` voxels (a cube) of every point of `strand` in `covered`.
void MarkCoverage(const VoxelGrid& grid, const Strand& strand, int radius,
                  std::vector<uint8_t>* covered) {
  for (const auto& pf : strand) {
    int d, h, w;
    if (!grid.PointToIndex(pf.cast<double>(), &d, &h, &w)) continue;
    for (int dd = -radius; dd <= radius; ++dd)
      for (int dh = -radius; dh <= radius; ++dh)
        for (int dw = -radius; dw <= radius; ++dw) {
          const int a = d + dd, b = h + dh, c = w + dw;
          if (a < 0 || b < 0 || c < 0 || a >= grid.depth() || b >= grid.height() ||
              c >= grid.width())
            continue;
          (*covered)[(int64_t{a} * grid.height() + b) * grid.width() + c] = 1;
        }
  }
}

// Points of the scalp strands bucketed by voxel, for joining extra strands.
class StrandPointIndex {
 public:
  StrandPointIndex(const VoxelGrid& grid, const std::vector<Strand>& strands) : grid_(grid) {
    const int64_t n = grid.VoxelCount();
    offsets_.assign(n + 1, 0);
    for (const auto& s : strands)
      for (const auto& p : s) {
        const int64_t v = VoxelOf(grid, p.cast<double>());
        if (v >= 0) ++offsets_[v + 1];
      }
    std::partial_sum(offsets_.begin(), offsets_.end(), offsets_.begin());
    entries_.resize(offsets_[n]);
    std::vector<int64_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (int s = 0; s < static_cast<int>(strands.size()); ++s)
      for (int j = 0; j < static_cast<int>(strands[s].size()); ++j) {
        const int64_t v = VoxelOf(grid, strands[s][j].cast<double>());
        if (v >= 0) entries_[fill[v]++] = {s, j};
      }
  }
  // The closest point (strand, index) within `radius` of p whose tangent makes less than
  // acos(min_cos) with `direction`; false when none.
  bool Find(const std::vector<Strand>& strands, const Eigen::Vector3d& p,
            const Eigen::Vector3d& direction, double radius, double min_cos, int* strand,
            int* index) const {
    int d, h, w;
    if (!grid_.PointToIndex(p, &d, &h, &w)) return false;
    const int reach = static_cast<int>(std::ceil(radius / grid_.step()));
    double best = radius * radius;
    bool found = false;
    for (int a = d - reach; a <= d + reach; ++a)
      for (int b = h - reach; b <= h + reach; ++b)
        for (int c = w - reach; c <= w + reach; ++c) {
          if (a < 0 || b < 0 || c < 0 || a >= grid_.depth() || b >= grid_.height() ||
              c >= grid_.width())
            continue;
          const int64_t v = (int64_t{a} * grid_.height() + b) * grid_.width() + c;
          for (int64_t e = offsets_[v]; e < offsets_[v + 1]; ++e) {
            const auto [s, j] = entries_[e];
            const Strand& st = strands[s];
            if (st.size() < 2 || j + 1 >= static_cast<int>(st.size())) continue;
            const double dist2 = (st[j].cast<double>() - p).squaredNorm();
            if (dist2 >= best) continue;
            const Eigen::Vector3d t = (st[j + 1] - st[j]).cast<double>().normalized();
            if (t.dot(direction) < min_cos) continue;
            best = dist2;
            *strand = s;
            *index = j;
            found = true;
          }
        }
    return found;
  }

 private:
  const VoxelGrid& grid_;
  std::vector<int64_t> offsets_;
  std::vector<std::pair<int, int>> entries_;
};

}  // namespace

void GrowthOptions::Check() const {
  auto field = [](const char* name, double v) {
    return std::string("growth: ") + name + " = " + std::to_string(v);
  };
  CheckArgument(strand_count >= 1 && strand_count <= 1000000,
                field("strand_count", strand_count) + " must be in [1, 1e6]");
  CheckArgument(max_root_density >= 1 && max_root_density <= 100,
                field("max_root_density", max_root_density) + " must be in [1, 100]");
  CheckArgument(step >= 0, field("step", step) + " must be >= 0 m");
  CheckArgument(integrator == 2 || integrator == 4,
                field("integrator", integrator) + " must be 2 or 4");
  CheckArgument(max_length > 0 && max_length <= 3,
                field("max_length", max_length) + " must be in (0, 3] m");
  CheckArgument(min_length >= 0 && min_length < max_length,
                field("min_length", min_length) + " must be in [0, max_length) m");
  CheckArgument(max_bend_degrees > 0 && max_bend_degrees <= 180,
                field("max_bend_degrees", max_bend_degrees) + " must be in (0, 180]");
  CheckArgument(root_blend_length >= 0,
                field("root_blend_length", root_blend_length) + " must be >= 0 m");
  CheckArgument(root_emergence_degrees > 0 && root_emergence_degrees <= 90,
                field("root_emergence_degrees", root_emergence_degrees) + " must be in (0, 90]");
  CheckArgument(root_entry_length >= 0,
                field("root_entry_length", root_entry_length) + " must be >= 0 m");
  CheckArgument(bust_margin >= 0, field("bust_margin", bust_margin) + " must be >= 0 m");
  CheckArgument(fill_fraction >= 0 && fill_fraction <= 10,
                field("fill_fraction", fill_fraction) + " must be in [0, 10]");
  CheckArgument(fill_rounds >= 0 && fill_rounds <= 20,
                field("fill_rounds", fill_rounds) + " must be in [0, 20]");
  CheckArgument(coverage_radius >= 0,
                field("coverage_radius", coverage_radius) + " must be >= 0 m");
  CheckArgument(connect_radius >= 0, field("connect_radius", connect_radius) + " must be >= 0 m");
  CheckArgument(connect_degrees > 0 && connect_degrees <= 90,
                field("connect_degrees", connect_degrees) + " must be in (0, 90]");
  CheckArgument(points_per_strand == 0 || points_per_strand >= 2,
                field("points_per_strand", points_per_strand) + " must be 0 or >= 2");
}

Strand TraceStrand(const GrowthOptions& options, const GrowthField& field, const RoughShape& shape,
                   const Bust* bust, const Eigen::Vector3d& start, const Eigen::Vector3d& direction,
                   const Eigen::Vector3d* root_normal, StopReason* reason) {
  StopReason why = StopReason::kMaxLength;
  const double h = StepOf(options, shape);
  const double min_cos_bend = std::cos(options.max_bend_degrees * kPi / 180);
  const double entry_length =
      options.root_entry_length > 0 ? options.root_entry_length : 2.5 * shape.grid().step();
  Strand strand{start.cast<float>()};
  Eigen::Vector3d p = start, dir = direction.normalized();
  double length = 0;
  bool entered = shape.SignedDistance(p) < options.exit_tolerance;
  bool no_data = false;
  // Growth direction at q, arc length s, oriented along ref.
  auto direction_at = [&](const Eigen::Vector3d& q, const Eigen::Vector3d& ref, double s) {
    const bool at_root = root_normal && s < options.root_blend_length;
    Eigen::Vector3d f =
        at_root && options.root_sign_from_field ? field.SampleField(q) : field.SampleField(q, ref);
    if (f.squaredNorm() == 0) {
      no_data = true;
      return ref;
    }
    if (at_root && options.root_sign_from_field && f.dot(*root_normal) < -0.9) f = -f;
    if (at_root) {
      const double t = s / options.root_blend_length, b = t * t * (3 - 2 * t);  // smoothstep
      // The strand leaves the scalp at root_emergence_degrees to it, leaning the field's way
      // (along the normal where the field has no tangential part).
      const Eigen::Vector3d& n = *root_normal;
      const Eigen::Vector3d tangent = f - f.dot(n) * n;
      Eigen::Vector3d emerge = n;
      if (tangent.norm() > 0.2 && options.root_emergence_degrees < 90) {
        const double a = options.root_emergence_degrees * kPi / 180;
        emerge = (std::cos(a) * tangent.normalized() + std::sin(a) * n).normalized();
      }
      const Eigen::Vector3d mixed = (1 - b) * emerge + b * f;
      if (mixed.norm() > 1e-9) f = mixed.normalized();
    }
    return f;
  };
  const int max_steps = static_cast<int>(std::ceil(options.max_length / h)) + 8;
  for (int i = 0; i < max_steps && length < options.max_length - 1e-9; ++i) {
    const double hs = std::min(h, options.max_length - length);
    Eigen::Vector3d d;
    const Eigen::Vector3d k1 = direction_at(p, dir, length);
    if (options.integrator == 2) {
      d = direction_at(p + 0.5 * hs * k1, k1, length + 0.5 * hs);
    } else {
      const Eigen::Vector3d k2 = direction_at(p + 0.5 * hs * k1, k1, length + 0.5 * hs);
      const Eigen::Vector3d k3 = direction_at(p + 0.5 * hs * k2, k2, length + 0.5 * hs);
      const Eigen::Vector3d k4 = direction_at(p + hs * k3, k3, length + hs);
      d = (k1 + 2 * k2 + 2 * k3 + k4).normalized();
    }
    if (no_data) {
      why = StopReason::kNoField;
      break;
    }
    Eigen::Vector3d q = p + hs * d;
    if (bust && bust->SignedDistance(q) < options.bust_margin)
      q = bust->PushOutside(q, options.bust_margin);
    const Eigen::Vector3d seg = q - p;
    const double seg_len = seg.norm();
    if (seg_len < 0.25 * hs) {
      why = StopReason::kPinnedByBust;
      break;
    }
    const Eigen::Vector3d seg_dir = seg / seg_len;
    if (i > 0 && length > options.root_blend_length && seg_dir.dot(dir) < min_cos_bend) {
      why = StopReason::kSharpBend;
      break;
    }
    if (!ModelBox::Contains(q)) {
      why = StopReason::kLeftBox;
      break;
    }
    const double sd = shape.SignedDistance(q);
    if (sd < options.exit_tolerance) {
      entered = true;
    } else if (entered || length > entry_length) {
      why = entered ? StopReason::kLeftShape : StopReason::kNeverEntered;
      break;
    }
    strand.push_back(q.cast<float>());
    length += seg_len;
    p = q;
    dir = seg_dir;
  }
  if (reason) *reason = why;
  return strand;
}

Strand ResampleStrand(const Strand& strand, int points) {
  CheckArgument(points >= 2, "resample: points must be >= 2, got " + std::to_string(points));
  if (strand.size() < 2) return strand;
  std::vector<double> arc(strand.size(), 0.0);
  for (size_t i = 1; i < strand.size(); ++i)
    arc[i] = arc[i - 1] + (strand[i] - strand[i - 1]).cast<double>().norm();
  const double total = arc.back();
  Strand out(points);
  size_t seg = 0;
  for (int k = 0; k < points; ++k) {
    const double s = total * k / (points - 1);
    while (seg + 2 < strand.size() && arc[seg + 1] < s) ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double t = len > 0 ? std::clamp((s - arc[seg]) / len, 0.0, 1.0) : 0.0;
    out[k] =
        ((1 - t) * strand[seg].cast<double>() + t * strand[seg + 1].cast<double>()).cast<float>();
  }
  out.front() = strand.front();
  out.back() = strand.back();
  return out;
}

HairModel GrowStrands(const GrowthOptions& options, const GrowthField& field,
                      const RoughShape& shape, const Bust& bust, GrowthStats* stats) {
  options.Check();
  GrowthStats local;
  GrowthStats& st = stats ? *stats : local;
  st = GrowthStats{};
  const VoxelGrid& grid = shape.grid();
  const double voxel = grid.step();

  // 1. Roots where the rough shape covers the scalp.
  auto covered_root = [&](const ScalpPoint& r) {
    for (double t : {0.25, 0.5, 1.0, 1.5, 2.0})
      if (shape.SignedDistance(r.position + t * voxel * r.normal) < options.exit_tolerance)
        return true;
    return false;
  };
  const int probe_count = 4000;
  const std::vector<ScalpPoint> probe =
      bust.SampleScalp(probe_count, options.seed ^ 0x9e3779b97f4a7c15ull);
  const int64_t probe_covered = std::count_if(probe.begin(), probe.end(), covered_root);
  HairModel model;
  if (probe_covered == 0) return model;
  const double fraction =
      std::max(double(probe_covered) / probe_count, 1.0 / options.max_root_density);
  const int sample_count =
      static_cast<int>(std::min(4e6, std::ceil(options.strand_count / fraction)));
  std::vector<ScalpPoint> roots = bust.SampleScalp(sample_count, options.seed);
  st.roots_sampled = static_cast<int64_t>(roots.size());
  roots.erase(std::remove_if(roots.begin(), roots.end(),
                             [&](const ScalpPoint& r) { return !covered_root(r); }),
              roots.end());
  st.roots_covered = static_cast<int64_t>(roots.size());

  // 2. Scalp strands.
  std::vector<Strand> scalp(roots.size());
  std::vector<StopReason> reasons(roots.size());
  ParallelFor(0, static_cast<int64_t>(roots.size()), [&](int64_t i) {
    const ScalpPoint& r = roots[i];
    scalp[i] =
        TraceStrand(options, field, shape, &bust, r.position, r.normal, &r.normal, &reasons[i]);
  });
  for (size_t i = 0; i < scalp.size(); ++i) {
    ++st.stop_reasons[static_cast<int>(reasons[i])];
    st.dropped_short += scalp[i].size() < 2 || StrandLength(scalp[i]) < options.min_length;
  }
  scalp.erase(std::remove_if(scalp.begin(), scalp.end(),
                             [&](const Strand& s) {
                               return s.size() < 2 || StrandLength(s) < options.min_length;
                             }),
              scalp.end());
  st.scalp_strands = static_cast<int64_t>(scalp.size());

  // 3. Fill uncovered voxels.
  const int cover_r = std::max(
      0, static_cast<int>(
             std::lround((options.coverage_radius > 0 ? options.coverage_radius : voxel) / voxel)));
  std::vector<uint8_t> covered(grid.VoxelCount(), 0), tried(grid.VoxelCount(), 0);
  for (const auto& s : scalp) MarkCoverage(grid, s, cover_r, &covered);
  auto count_uncovered = [&]() {
    int64_t n = 0;
    for (int d = 0; d < grid.depth(); ++d)
      for (int h = 0; h < grid.height(); ++h)
        for (int w = 0; w < grid.width(); ++w)
          if (shape.Occupied(d, h, w) &&
              !covered[(int64_t{d} * grid.height() + h) * grid.width() + w])
            ++n;
    return n;
  };
  st.occupied_voxels = shape.OccupiedCount();
  st.uncovered_before_fill = count_uncovered();
  const int64_t fill_budget = static_cast<int64_t>(options.fill_fraction * options.strand_count);
  std::vector<Strand> extra;
  const StrandPointIndex index(grid, scalp);
  const double connect_r = options.connect_radius > 0 ? options.connect_radius : voxel;
  const double connect_cos = std::cos(options.connect_degrees * kPi / 180);
  const int claim = 2;  // voxels: seeds of one round are at least this far apart
  for (int round = 0; round < options.fill_rounds && st.fill_seeds < fill_budget; ++round) {
    std::vector<int64_t> candidates;
    for (int d = 0; d < grid.depth(); ++d)
      for (int h = 0; h < grid.height(); ++h)
        for (int w = 0; w < grid.width(); ++w) {
          const int64_t v = (int64_t{d} * grid.height() + h) * grid.width() + w;
          if (shape.Occupied(d, h, w) && !covered[v] && !tried[v] &&
              shape.SignedDistance(grid.VoxelCenter(d, h, w)) < 0 &&
              bust.SignedDistance(grid.VoxelCenter(d, h, w)) > options.bust_margin)
            candidates.push_back(v);
        }
    if (candidates.empty()) break;
    Rng rng = Rng::ForTask(options.seed, 1000 + round);
    for (size_t i = candidates.size(); i > 1; --i)
      std::swap(candidates[i - 1], candidates[rng.UniformInt(int(i))]);
    std::vector<uint8_t> claimed(grid.VoxelCount(), 0);
    std::vector<int64_t> seeds;
    for (int64_t v : candidates) {
      if (claimed[v] || st.fill_seeds + static_cast<int64_t>(seeds.size()) >= fill_budget) continue;
      seeds.push_back(v);
      tried[v] = 1;
      const int w = int(v % grid.width()), h = int((v / grid.width()) % grid.height()),
                d = int(v / (int64_t{grid.width()} * grid.height()));
      for (int a = std::max(0, d - claim); a <= std::min(grid.depth() - 1, d + claim); ++a)
        for (int b = std::max(0, h - claim); b <= std::min(grid.height() - 1, h + claim); ++b)
          for (int c = std::max(0, w - claim); c <= std::min(grid.width() - 1, w + claim); ++c)
            claimed[(int64_t{a} * grid.height() + b) * grid.width() + c] = 1;
    }
    st.fill_seeds += static_cast<int64_t>(seeds.size());
    std::vector<Strand> grown(seeds.size());
    std::vector<uint8_t> connected(seeds.size(), 0);
    ParallelFor(0, static_cast<int64_t>(seeds.size()), [&](int64_t i) {
      const int64_t v = seeds[i];
      const int w = int(v % grid.width()), h = int((v / grid.width()) % grid.height()),
                d = int(v / (int64_t{grid.width()} * grid.height()));
      const Eigen::Vector3d c = grid.VoxelCenter(d, h, w);
      const Eigen::Vector3d f = field.SampleField(c);
      if (f.squaredNorm() == 0) return;
      const Strand fwd = TraceStrand(options, field, shape, &bust, c, f);
      const Strand bwd = TraceStrand(options, field, shape, &bust, c, -f);
      // Join to a scalp strand along the backward part, nearest the seed first.
      for (size_t k = 0; k < bwd.size(); ++k) {
        const Eigen::Vector3d q = bwd[k].cast<double>();
        const Eigen::Vector3d growth =
            k == 0 ? f : Eigen::Vector3d((bwd[k - 1] - bwd[k]).cast<double>().normalized());
        int s, j;
        if (!index.Find(scalp, q, growth, connect_r, connect_cos, &s, &j)) continue;
        Strand joined(scalp[s].begin(), scalp[s].begin() + j + 1);
        for (size_t m = k; m-- > 0;) joined.push_back(bwd[m]);
        joined.insert(joined.end(), fwd.begin() + 1, fwd.end());
        grown[i] = std::move(joined);
        connected[i] = 1;
        return;
      }
      if (options.keep_free_strands) {
        Strand free(bwd.rbegin(), bwd.rend());
        free.insert(free.end(), fwd.begin() + 1, fwd.end());
        grown[i] = std::move(free);
      }
    });
    for (size_t i = 0; i < grown.size(); ++i) {
      if (grown[i].size() < 2 || StrandLength(grown[i]) < options.min_length) continue;
      MarkCoverage(grid, grown[i], cover_r, &covered);
      (connected[i] ? st.fill_connected : st.fill_free) += 1;
      extra.push_back(std::move(grown[i]));
    }
  }
  st.uncovered_after_fill = count_uncovered();

  model.strands = std::move(scalp);
  model.strands.insert(model.strands.end(), std::make_move_iterator(extra.begin()),
                       std::make_move_iterator(extra.end()));
  if (options.points_per_strand >= 2) {
    ParallelFor(0, static_cast<int64_t>(model.strands.size()), [&](int64_t i) {
      Strand& strand = model.strands[i];
      strand = ResampleStrand(strand, options.points_per_strand);
      // A resampled point lies on a chord of the traced polyline, which can cut a convex part of
      // the bust by a fraction of a step: push such points out again (the root stays).
      for (size_t k = 1; k < strand.size(); ++k) {
        const Eigen::Vector3d q = strand[k].cast<double>();
        if (bust.SignedDistance(q) < options.bust_margin)
          strand[k] = bust.PushOutside(q, options.bust_margin).cast<float>();
      }
    });
  }
  return model;
}

}  // namespace hairgan
