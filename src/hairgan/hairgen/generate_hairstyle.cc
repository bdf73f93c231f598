#include "hairgan/hairgen/generate_hairstyle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"
#include "hairgan/core/threads.h"

namespace hairgan {

namespace {

using Vec3 = Eigen::Vector3d;

double Clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }
double SmoothStep(double a, double b, double x) {
  const double t = Clamp01((x - a) / (b - a));
  return t * t * (3 - 2 * t);
}
Vec3 Tangential(const Vec3& v, const Vec3& n) { return v - v.dot(n) * n; }
Vec3 SafeNormalized(const Vec3& v, const Vec3& fallback) {
  const double norm = v.norm();
  return norm > 1e-12 ? Vec3(v / norm) : fallback;
}

// The head frame and the regions derived from the bust's landmarks and scalp.
struct HeadFrame {
  Vec3 centre;           // head centre (model space)
  Eigen::Matrix3d axes;  // columns: the bust's x, y, z axes in model space (posed)
  // Face zone, in head-local coordinates (relative to centre, along axes):
  double brow_y = 0;  // top of the eyebrows
  double chin_y = 0;  // chin
  double face_half_width = 0;
  double face_front_z = 0;    // points with z above this are in front of the face plane
  double chin_world_y = 0;    // chin height in model space
  double shell_bottom_y = 0;  // local y below which the shell constraint does not apply (ears)
  Vec3 whorl;                 // crown whorl, local
  // Ear proxies (model space centres; semi-axes along the head's x, y, z): ellipsoids around the
  // ears, blended into the body the hair grows over (HairBodyDistance), so that strands pass
  // smoothly over the thin ears and cover them instead of snagging on their rims.
  Vec3 ear_centre[2];
  Vec3 ear_axes{0.03, 0.06, 0.04};
  // Approximate signed distance from ear proxy e (negative inside).
  double EarDistance(int e, const Vec3& p) const {
    const Vec3 q = (axes.transpose() * (p - ear_centre[e])).cwiseQuotient(ear_axes);
    return (q.norm() - 1) * ear_axes.minCoeff();
  }
  // Lowest scalp elevation per azimuth bin (the hairline), kAzimuthBins bins over [−π, π).
  static constexpr int kAzimuthBins = 36;
  double hairline[kAzimuthBins];

  Vec3 Local(const Vec3& p) const { return axes.transpose() * (p - centre); }
  Vec3 World(const Vec3& l) const { return centre + axes * l; }
  double Hairline(double azimuth) const {
    int bin = static_cast<int>(std::floor((azimuth + M_PI) / (2 * M_PI) * kAzimuthBins));
    return hairline[std::min(kAzimuthBins - 1, std::max(0, bin))];
  }
  // Half-width of the face zone at local height y: an oval through the jaw's widest point, 4 cm
  // below the chin and 4 cm above the brows (cut off at the brows), so hair framing the face
  // follows its outline instead of hanging in straight curtains at the cheekbones' width.
  double FaceHalfWidth(double y) const {
    const double top = brow_y + 0.04, bottom = chin_y - 0.04;
    const double centre = 0.5 * (top + bottom), half_height = 0.5 * (top - bottom);
    const double t = (y - centre) / half_height;
    return t * t >= 1 ? 0.0 : face_half_width * std::sqrt(1 - t * t);
  }
  bool InFace(const Vec3& l) const {
    return l.z() > face_front_z && l.y() < brow_y && std::abs(l.x()) < FaceHalfWidth(l.y());
  }
};

HeadFrame MakeHeadFrame(const Bust& bust, const std::vector<ScalpPoint>& roots) {
  HeadFrame f;
  f.centre = bust.HeadCenter();
  f.axes = bust.pose().linear();
  const std::vector<Vec3> marks = bust.Landmarks();
  std::vector<Vec3> local(marks.size());
  for (size_t i = 0; i < marks.size(); ++i) local[i] = f.Local(marks[i]);
  f.brow_y = -1e9;
  for (int i = 17; i <= 26; ++i) f.brow_y = std::max(f.brow_y, local[i].y());
  f.chin_y = local[8].y();
  f.chin_world_y = marks[8].y();
  f.face_half_width = 0;
  for (int i = 0; i <= 16; ++i)
    f.face_half_width = std::max(f.face_half_width, std::abs(local[i].x()));
  f.face_front_z = std::max(local[0].z(), local[16].z());
  f.shell_bottom_y = std::min(local[0].y(), local[16].y());
  for (double& h : f.hairline) h = M_PI / 2;
  for (const ScalpPoint& r : roots) {
    int bin =
        static_cast<int>(std::floor((r.azimuth + M_PI) / (2 * M_PI) * HeadFrame::kAzimuthBins));
    bin = std::min(HeadFrame::kAzimuthBins - 1, std::max(0, bin));
    f.hairline[bin] = std::min(f.hairline[bin], r.elevation);
  }
  // Fill empty bins from neighbours (few roots).
  for (int pass = 0; pass < HeadFrame::kAzimuthBins; ++pass)
    for (int b = 0; b < HeadFrame::kAzimuthBins; ++b)
      if (f.hairline[b] >= M_PI / 2) {
        const double l = f.hairline[(b + HeadFrame::kAzimuthBins - 1) % HeadFrame::kAzimuthBins];
        const double r = f.hairline[(b + 1) % HeadFrame::kAzimuthBins];
        f.hairline[b] = std::min(l, r);
      }
  // Ears: found on the surface. Seen from the side, over a window around the upper jaw landmark
  // (7 cm below to 3 cm above it, 10 cm behind to 1 cm in front of it, 5 mm cells), the ear is
  // where the bust reaches more than 1 cm beyond the median reach of its row (the head there);
  // the proxy is centred at the excess-weighted centroid of those cells and reaches 5 mm beyond
  // the outermost of them. (Placed at a fixed offset from the jaw landmarks instead, it missed the
  // ear on a bust with other face proportions.) With no such cells (a bust without ears), 8 mm
  // below and 3.2 cm behind the landmark.
  for (int e = 0; e < 2; ++e) {
    const double side = e == 0 ? -1 : 1;
    const Vec3 jaw = local[e == 0 ? 0 : 16];
    const Vec3 dir = f.axes * Vec3(-side, 0, 0);
    constexpr int kRows = 21, kCols = 23;
    double reach[kRows][kCols];
    for (int i = 0; i < kRows; ++i) {
      for (int k = 0; k < kCols; ++k) {
        const Vec3 start(side * 0.35, jaw.y() - 0.07 + 0.005 * i, jaw.z() - 0.10 + 0.005 * k);
        const std::optional<double> t = bust.RayCast(f.World(start), dir, 0.35);
        reach[i][k] = t ? 0.35 - *t : -1;
      }
    }
    double weight = 0, outer = std::abs(jaw.x());
    Vec3 centre(0, 0, 0);
    for (int i = 0; i < kRows; ++i) {
      std::vector<double> row;
      for (int k = 0; k < kCols; ++k)
        if (reach[i][k] > 0) row.push_back(reach[i][k]);
      if (row.size() < kCols / 2) continue;
      std::nth_element(row.begin(), row.begin() + row.size() / 2, row.end());
      const double median = row[row.size() / 2];
      for (int k = 0; k < kCols; ++k) {
        const double excess = reach[i][k] - median;
        if (excess <= 0.01) continue;
        centre += excess * Vec3(0, jaw.y() - 0.07 + 0.005 * i, jaw.z() - 0.10 + 0.005 * k);
        weight += excess;
        outer = std::max(outer, reach[i][k]);
      }
    }
    centre = weight > 0 ? Vec3(centre / weight) : Vec3(0, jaw.y() - 0.008, jaw.z() - 0.032);
    f.ear_centre[e] =
        f.World(Vec3(side * (outer + 0.005 - f.ear_axes.x()), centre.y(), centre.z()));
  }
  // Whorl: the root nearest the top-back direction.
  const Vec3 want = Vec3(0, 0.8, -0.6).normalized();
  double best = -2;
  f.whorl = Vec3(0, 0.1, -0.05);
  for (const ScalpPoint& r : roots) {
    const Vec3 l = f.Local(r.position);
    const double c = l.normalized().dot(want);
    if (c > best) best = c, f.whorl = l;
  }
  return f;
}

// Blend radius (m) of the smooth union of the bust and the ear proxies (HairBodyDistance).
constexpr double kEarBlend = 0.03;
// Hair goes over the ears only while at least this much of its length (m) is left to grow.
constexpr double kEarCoverLength = 0.08;

// Signed distance (approximate, m) from the body the hair grows over: the bust, and around the ears
// the smooth union (blend radius kEarBlend) of the bust and the ear proxies. The blend fills the
// creases above, in front of and behind the ears with a gentle slope: hair that comes down the side
// of the head slides out over the ear and covers it. (Pushing it radially off a sphere in the ear
// parted it around the ear and left the ear bare in a hole of hair; pushing it sideways onto the
// proxy made a step in the outline, wings at ear height: both seen on bob renders.)
double HairBodyDistance(const Bust& bust, const HeadFrame& f, const Vec3& p) {
  double d = bust.SignedDistance(p);
  for (int e = 0; e < 2; ++e) {
    const double ear = f.EarDistance(e, p);
    const double h = std::max(kEarBlend - std::abs(d - ear), 0.0) / kEarBlend;
    d = std::min(d, ear) - 0.25 * h * h * kEarBlend;
  }
  return d;
}

bool NearEars(const HeadFrame& f, const Vec3& p, double margin) {
  return std::min(f.EarDistance(0, p), f.EarDistance(1, p)) < kEarBlend + margin;
}

// Moves p out of the bust (and, when `over_ears`, the hair body around the ears) to at least
// `margin`.
Vec3 Collide(const Bust& bust, const HeadFrame& f, Vec3 p, double margin, bool over_ears,
             bool* contact) {
  for (int pass = 0; pass < 2; ++pass) {
    if (over_ears && NearEars(f, p, margin)) {
      const double d = HairBodyDistance(bust, f, p);
      if (d < margin) {
        constexpr double kStep = 0.001;
        Vec3 gradient;
        for (int k = 0; k < 3; ++k) {
          Vec3 a = p, b = p;
          a[k] += kStep;
          b[k] -= kStep;
          gradient[k] = HairBodyDistance(bust, f, a) - HairBodyDistance(bust, f, b);
        }
        p += (margin - d) * SafeNormalized(gradient, f.axes.col(1));
        *contact = true;
      }
    }
    if (bust.SignedDistance(p) >= margin) break;
    p = bust.PushOutside(p, margin);
    *contact = true;
  }
  return p;
}

// Spacing (m) of the frizz noise's knots along a strand.
constexpr double kFrizzScale = 0.015;

// Per-strand plan decided at the root.
struct StrandPlan {
  Vec3 root, normal, direction;  // model space
  double length = 0;             // m, maximum centre-line length
  double margin = 0;             // m, distance kept from the bust once away from the root
  double shell = 0;              // m, over the upper head the strand stays within margin + shell
  double side = 1;               // ±1: which side of the face the strand stays on
  double shoulder_side = -1;     // +1: slides in front of the shoulders, −1 behind
  bool fringe = false;
  double fringe_gap = 0;  // m, a fringe strand stops this far above the brows
  // m, other hair falling over the middle of the forehead stops this far above the brows (varied
  // per strand, so the forehead edge is not one straight cut).
  double forehead_gap = 0;
  bool hug = false;        // stays within the shell at every height (short straight hair)
  bool no_shell = false;   // no shell at all (afro: coils stand out from the scalp)
  double thickness = 1e9;  // m, growth stops this far beyond the root (afro, AfroReach)
  double tuck_side = 0;    // ±1: tucked behind the ear on that side of the head; 0: not tucked
  bool tied = false;       // gathered to the tie point (params.tie), then hangs / coils from it
};

// Strand length per unit of centre-line length added by curls (helix) and waves (sine).
double CurlLengthFactor(const HairstyleParams& p) {
  const double c = 2 * M_PI * p.curl_radius / p.curl_pitch;
  const double w = 2 * M_PI * p.wave_amplitude / p.wave_period;
  return std::sqrt(1 + c * c + 0.5 * w * w);
}

StrandPlan PlanStrand(const HairstyleParams& p, const HeadFrame& f, const ScalpPoint& root,
                      Rng& rng) {
  StrandPlan plan;
  plan.root = root.position;
  plan.normal = root.normal;
  const Vec3 l = f.Local(root.position);
  const Vec3 ex = f.axes.col(0), ez = f.axes.col(2);
  const Vec3 n = root.normal;
  const Vec3 down(0, -1, 0);
  const double az = root.azimuth, el = root.elevation;
  const double hairline = f.Hairline(az);
  // Height on the head: 0 at the hairline, 1 at the top.
  const double h = Clamp01((el - hairline) / std::max(0.2, M_PI / 2 - hairline));
  const double front = std::max(0.0, std::cos(az));
  const bool front_zone = std::abs(az) < p.fringe_width && el < hairline + 0.5 && l.z() > 0;
  plan.fringe = p.front == Front::kFringe && front_zone;
  const bool afro = p.family == Family::kAfro;
  // Slicked-back hair is combed back everywhere in front of the whorl; without a part, a "natural"
  // front is combed back too (only a fringe falls forward).
  const bool slicked = p.family == Family::kSlickedBack;
  const bool swept =
      (p.front == Front::kSweptBack || (p.front == Front::kNatural && p.part == Part::kNone)) &&
      (slicked || std::abs(az) < 1.3 || h > 0.6) && l.z() > f.whorl.z();

  // Length map.
  const double wb = std::max(0.0, -std::cos(az)), ws = std::abs(std::sin(az)), wf = front;
  const double low =
      (wb * p.length_nape + ws * p.length_side + wf * p.length_front) / (wb + ws + wf + 1e-9);
  double factor = low + (1 - low) * SmoothStep(0, 1, h);
  factor *= std::max(0.5, 1 + p.length_jitter * rng.Normal());
  // Asymmetric cuts: longer on one side, by 1 ± asymmetry at the sides, blended over the top.
  factor *= 1 + p.asymmetry * std::max(-1.0, std::min(1.0, l.x() / 0.05));
  plan.length = p.length_top * factor / CurlLengthFactor(p);
  if (plan.fringe) {
    plan.length = p.fringe_length * rng.Uniform(0.85, 1.1);
    plan.fringe_gap = rng.Uniform(0.004, 0.014);
  }
  plan.forehead_gap = rng.Uniform(0.0, 0.03);
  if (p.sweep != 0) {
    // Swept hair crosses the forehead diagonally: it ends high next to the part and just above the
    // brow on the side it is swept to (one straight edge across the forehead looked cut).
    const double across = std::max(-1.0, std::min(1.0, (p.sweep > 0 ? 1 : -1) * l.x() / 0.06));
    plan.forehead_gap =
        std::max(0.0, plan.forehead_gap * 0.5 + 0.025 * std::abs(p.sweep) * (1 - across));
  }

  // Ties gather every strand but the fringe and, at the front hairline's sides (temples, in front
  // of the ears), a share `tendrils` of loose face-framing strands.
  const bool tendril_zone = std::abs(az) > 0.45 && std::abs(az) < 1.7 && el < hairline + 0.35;
  // In bands 0.25 rad (about 2.5 cm) apart, each `tendrils` of its width: the loose strands form
  // locks (drawn one by one they hung as scattered single hairs).
  const double band = (std::abs(az) - 0.45) / 0.25;
  const double tendril_draw = band - std::floor(band);
  const double tendril_length = rng.Uniform(0.12, 0.28);  // m
  if (p.tie != Tie::kNone && !plan.fringe) {
    if (tendril_zone && tendril_draw < p.tendrils) {
      plan.length = std::min(plan.length, tendril_length);
    } else {
      plan.tied = true;
    }
  }

  // Combing direction on the scalp.
  const Vec3 down_t = Tangential(down, n);
  Vec3 comb;
  double lift = p.lift * rng.Uniform(0.7, 1.3);
  const Vec3 whorl_away = SafeNormalized(Tangential(f.axes * (l - f.whorl), n), down_t);
  const double dx = l.x() - p.part_offset;
  const double part_sign = dx >= 0 ? 1 : -1;
  // Sweep: the top on the heavier side of the part (or all of it without one) is combed sideways.
  const double sweep_sign = p.sweep >= 0 ? 1 : -1;
  const bool swept_side = p.part == Part::kNone || part_sign == sweep_sign;
  const double sweep = swept_side ? std::abs(p.sweep) : 0;
  double part_distance = 1;  // m, distance of the root from the part line (in front of the whorl)
  if (afro) {
    // Coils stand out from the upper head; lower down they first fall along it (over the ears and
    // the nape), so the volume is rounded instead of a cap ending at the brows.
    comb = 0.5 * whorl_away + down_t;
    lift = std::min(1.5, p.lift * rng.Uniform(0.92, 1.08)) * (0.3 + 0.7 * SmoothStep(0.0, 0.6, h));
  } else if (plan.fringe) {
    comb = Tangential(ez, n).normalized() * 1.0 + 0.3 * down_t;
  } else if (swept) {
    comb = Tangential(-ez, n) + 0.4 * down_t;
    if (p.front == Front::kSweptBack && !slicked) lift += 0.25;
    comb += 1.5 * sweep * Tangential(sweep_sign * ex, n);
  } else if (front_zone) {
    // Natural front: away from the part (or the mid-line) and slightly back, off the face.
    const double sign = l.x() - (p.part == Part::kNone ? 0.0 : p.part_offset) >= 0 ? 1 : -1;
    comb = 2.0 * Tangential(sign * ex, n) + 0.7 * Tangential(-ez, n) + 0.3 * down_t;
    comb += 2.0 * sweep * Tangential(sweep_sign * ex, n);
    if (p.part != Part::kNone) part_distance = std::abs(dx);
  } else if (p.part == Part::kNone) {
    comb = whorl_away + 0.6 * down_t;
  } else {
    const Vec3 away = Tangential(part_sign * ex, n);
    // Along the part (in front of the whorl) hair goes sideways; behind it radiates from the whorl.
    const double behind = SmoothStep(0.0, 0.04, f.whorl.z() - l.z());
    const double top = SmoothStep(0.2, 0.8, h);
    comb = (1 - behind) * (down_t + 2.0 * top * away) + behind * (whorl_away + 0.6 * down_t);
    comb += (1 - behind) * 2.5 * top * sweep * Tangential(sweep_sign * ex, n);
    if (behind < 0.5) part_distance = std::abs(dx);
  }
  // A visible part: hair next to the part line leaves it flat and sideways (the scalp shows
  // between the two sides).
  if (part_distance < 0.02 && !plan.fringe && !afro) {
    const double near = 1 - SmoothStep(0.0, 0.02, part_distance);
    comb += 2.5 * near * Tangential(part_sign * ex, n);
    lift *= 1 - 0.8 * near;
  }
  if (!plan.fringe && (l.z() > 0 || (l.z() > f.whorl.z() && p.front != Front::kFringe))) {
    // Only the fringe is combed towards the face.
    const Vec3 ez_t = Tangential(ez, n);
    comb -= std::max(0.0, comb.dot(ez)) * ez_t + 0.3 * ez_t;
  }
  comb = SafeNormalized(comb, SafeNormalized(down_t, ez));
  plan.direction = SafeNormalized(std::cos(lift) * comb + std::sin(lift) * n, n);
  // Upper layers keep further off the head; next to a part less (it stays visible).
  plan.margin = 0.002 + p.volume * SmoothStep(0, 1, h) * rng.Uniform(0.5, 0.9) *
                            SmoothStep(0.0, 0.03, part_distance);
  plan.shell = 0.002 + 0.3 * p.volume + 0.006 * std::sin(std::min(lift, 1.2));
  if (afro) plan.margin = 0.002;  // (its volume is the coils' reach, below)
  plan.no_shell = afro;
  // An afro's coils end `volume` (±10 %) beyond their root (AfroReach): a rounded volume; lower
  // down they first fall along the head, over the ears and the nape.
  plan.thickness = afro ? p.volume * rng.Uniform(0.9, 1.1) : 1e9;
  // Short straight hair lies on the head all the way down (at the nape and above the ears too):
  // left free below the ears, short stiff strands stood out in wings.
  plan.hug =
      !plan.fringe && p.curl_radius == 0 && p.tie == Tie::kNone &&
      (plan.length < 0.15 || p.family == Family::kBuzzCut || p.family == Family::kSlickedBack ||
       p.family == Family::kVeryShortCrop || p.family == Family::kShortLayered);
  plan.side = l.x() >= 0 ? 1 : -1;
  plan.shoulder_side = std::abs(az) < rng.Uniform(1.2, 1.8) ? 1 : -1;
  const bool tuck_plus = p.tuck == Tuck::kPlusX || p.tuck == Tuck::kBoth;
  const bool tuck_minus = p.tuck == Tuck::kMinusX || p.tuck == Tuck::kBoth;
  if (!plan.fringe && !plan.tied && ((plan.side > 0 && tuck_plus) || (plan.side < 0 && tuck_minus)))
    plan.tuck_side = plan.side;
  return plan;
}

double CutHeight(const HairstyleParams& p, const Vec3& l) {
  if (p.cut_y == 0) return -1e9;
  double y = p.cut_y;
  y -= 0.08 * p.asymmetry * std::max(-1.0, std::min(1.0, l.x() / 0.08));  // longer on one side
  y -= p.cut_front_drop * SmoothStep(-0.04, 0.10, l.z());
  y -= p.cut_u_shape * SmoothStep(0.0, 0.12, -l.z()) * std::exp(-(l.x() * l.x()) / (0.1 * 0.1));
  return y;
}

// Resamples a polyline to `points` points equally spaced by arc length.
std::vector<Vec3> Resample(const std::vector<Vec3>& line, int points) {
  std::vector<double> arc(line.size(), 0.0);
  for (size_t i = 1; i < line.size(); ++i) arc[i] = arc[i - 1] + (line[i] - line[i - 1]).norm();
  std::vector<Vec3> out(points);
  const double total = arc.back();
  size_t k = 0;
  for (int j = 0; j < points; ++j) {
    const double t = total * j / (points - 1);
    while (k + 2 < line.size() && arc[k + 1] < t) ++k;
    if (line.size() == 1) {
      out[j] = line[0];
      continue;
    }
    const double seg = arc[k + 1] - arc[k];
    const double a = seg > 0 ? Clamp01((t - arc[k]) / seg) : 0;
    out[j] = line[k] + a * (line[k + 1] - line[k]);
  }
  return out;
}

// Direction that takes hair at `pos` (local `l`) behind the ear on `side` (±1) while it is above
// the ear's top and in front of its back, else zero: tucked hair runs back over the ear's root and
// falls behind it, so the ear shows. (Hair already below the ear's top stays in front of it.)
Vec3 TuckPull(const HeadFrame& f, const Vec3& pos, const Vec3& l, double side) {
  const int e = side < 0 ? 0 : 1;
  const Vec3 ear = f.Local(f.ear_centre[e]);
  const double ear_top = ear.y() + 0.045, ear_back = ear.z() - 0.035;
  if (l.x() * side <= 0 || l.y() < ear_top - 0.01 || l.y() > ear_top + 0.08 || l.z() < ear_back)
    return Vec3::Zero();
  // Aim just above the ear's top, behind it, close to the head.
  const Vec3 target(side * (std::abs(ear.x()) - 0.015), ear_top + 0.005, ear_back - 0.02);
  return SafeNormalized(f.World(target) - pos, Vec3::Zero());
}

// Distance from the head centre in a metric stretched below it (heights below the centre count
// 0.55×): an afro's coils end at a fixed reach beyond their root in it, so hair from the lower
// scalp falls to the jaw before it ends. (Ending at a fixed distance from the bust, coils at the
// temples ended at the brows: the face recedes below them.)
double AfroReach(const Vec3& l) {
  return std::sqrt(l.x() * l.x() + l.z() * l.z() + l.y() * l.y() * (l.y() < 0 ? 0.3 : 1.0));
}

// Grows the centre line (step-wise), then resamples it to `points` points by arc length.
std::vector<Vec3> GrowCentreLine(const HairstyleParams& p, const HeadFrame& f, const Bust& bust,
                                 const StrandPlan& plan, int points) {
  const double step = std::min(0.005, std::max(0.0015, plan.length / 80));
  const double bend = p.gravity / p.stiffness;  // 1/m
  const Vec3 gravity(0, -1, 0);
  const Vec3 ez = f.axes.col(2);
  std::vector<Vec3> line{plan.root};
  Vec3 pos = plan.root, dir = plan.direction;
  double s = 0;
  while (s + 1e-9 < plan.length) {
    const double h = std::min(step, plan.length - s);
    dir = SafeNormalized(dir + h * bend * (gravity - gravity.dot(dir) * dir), gravity);
    if (plan.tuck_side != 0) {
      const Vec3 pull = TuckPull(f, pos, f.Local(pos), plan.tuck_side);
      if (pull.squaredNorm() > 0) dir = SafeNormalized(dir + 3.0 * pull, dir);
    }
    Vec3 next = pos + h * dir;
    // The offset from the scalp builds up over a length of 2× itself (at least 3 cm), so hair
    // leaves the scalp at about 27° instead of standing up where the layers over the upper head are
    // thick (4× flattened the hair so much that a bob at the tiny preset lost a third of its
    // reconstructed silhouette, pipeline/reconstruct_test.cc).
    const double margin =
        0.002 + (plan.margin - 0.002) * SmoothStep(0, std::max(0.03, 2 * plan.margin), s + h);
    bool contact = false;
    const double sd = bust.SignedDistance(next);
    // Only hair long enough to pass an ear goes over it; shorter hair ends on or beside it (a
    // short cut's ears show), instead of rounding into a puff over it. Tucked hair goes behind it.
    const bool over_ears =
        (plan.length - s > kEarCoverLength || plan.no_shell) && plan.tuck_side == 0;
    next = Collide(bust, f, next, margin, over_ears, &contact);
    if (contact || plan.no_shell) {
      // pushed out, or free (afro)
    } else if (plan.hug || f.Local(next).y() > f.shell_bottom_y) {
      // Styled hair over the upper head stays in a shell: it lies on the layers below (short hair
      // everywhere). The shell is measured from the bust and the ear proxies together: from the
      // bust alone it pulled the hair into the creases in front of and behind the ears and left
      // them bare (2–12 strands per 4 mm cell over the ear against ~100 beside it, on a bob).
      const double shell_sd =
          over_ears && NearEars(f, next, 0) ? HairBodyDistance(bust, f, next) : sd;
      const double shell = margin + plan.shell;
      const Vec3 normal = bust.Normal(next);
      if (shell_sd > shell && (plan.hug || normal.dot(f.axes.col(1)) > -0.5))
        next -= (shell_sd - shell) * normal;
    }
    Vec3 l = f.Local(next);
    if (plan.hug && s > 0.01) {
      // Short hair ends where it reaches an ear (above it, in front of or behind it): wrapped
      // around the ear, it made a round puff there.
      const int e = l.x() < 0 ? 0 : 1;
      if (f.EarDistance(e, next) < 0 && l.y() < f.Local(f.ear_centre[e]).y() + 0.035) break;
    }
    if (plan.fringe) {
      if (l.y() < f.brow_y + plan.fringe_gap && l.z() > f.face_front_z - 0.03 && s > 0.01) break;
    }
    if (!plan.fringe && s > 0.01 && l.z() > f.face_front_z &&
        l.y() < f.brow_y + plan.forehead_gap && f.Local(pos).y() >= f.brow_y + plan.forehead_gap &&
        std::abs(l.x()) < 0.75 * f.FaceHalfWidth(f.brow_y)) {
      break;  // hair coming down over the middle of the forehead ends above the brows
    }
    if (f.InFace(l) && !(plan.fringe && l.y() > f.brow_y)) {
      // Hair at the sides of the face is pushed out sideways, onto the face's oval (on the side it
      // is on; the planned side only near the middle).
      const double side =
          std::abs(l.x()) > 0.3 * f.face_half_width ? (l.x() >= 0 ? 1.0 : -1.0) : plan.side;
      l.x() = side * (f.FaceHalfWidth(l.y()) + 0.003);
      next = f.World(l);
      contact = true;
    }
    dir = SafeNormalized(next - pos, dir);
    if (contact && next.y() < f.chin_world_y) {
      // Resting on the shoulders: slide to the front or the back instead of along them (tucked
      // hair to the back).
      const double slide = plan.tuck_side != 0 ? -1 : plan.shoulder_side;
      dir = SafeNormalized(dir + 0.6 * slide * ez, dir);
    }
    next = pos + h * dir;
    bool again = false;
    next = Collide(bust, f, next, margin, over_ears, &again);
    if (next.y() < ModelBox::Origin().y() + 0.005 || next.y() > ModelBox::Max().y() - 0.005) break;
    if (plan.thickness < 1 &&
        AfroReach(f.Local(next)) > AfroReach(f.Local(plan.root)) + plan.thickness)
      break;
    s += (next - pos).norm();
    pos = next;
    line.push_back(pos);
    if (s > 0.02 && pos.y() < CutHeight(p, f.Local(pos))) break;
  }
  return Resample(line, points);
}

// The tie of a ponytail or a bun (params.tie), model space.
struct TieGeometry {
  Vec3 surface;  // scalp point under the tie
  Vec3 axis;     // outward unit normal there: the bundle leaves the head along it
  Vec3 point;    // centre of the bundle at the tie
  Vec3 u, v;     // unit axes of the bundle's cross-section (⟂ axis)
  // Ponytail: centre line of the tail from `point`, kTailStep apart, with a transported frame.
  std::vector<Vec3> tail, tail_u, tail_v;
  Vec3 bun_centre;  // bun: centre of the (flattened) sphere the strands coil on
};
constexpr double kTailStep = 0.004;

// Radius (m) of the ponytail bundle at arc length s below the tie: widens from tie_radius to
// tail_radius over the first 6 cm.
double TailRadius(const HairstyleParams& p, double s) {
  return p.tie_radius + (p.tail_radius - p.tie_radius) * SmoothStep(0, 0.06, s);
}

TieGeometry MakeTie(const HairstyleParams& p, const HeadFrame& f, const Bust& bust) {
  TieGeometry t;
  // At the back of the head (azimuth π) at the tie's elevation, on the scalp.
  const Vec3 d = f.axes * Vec3(0, std::sin(p.tie_elevation), -std::cos(p.tie_elevation));
  const Vec3 start = f.centre + 0.35 * d;
  const std::optional<double> hit = bust.RayCast(start, -d, 0.35);
  t.surface = hit ? Vec3(start - *hit * d) : Vec3(f.centre + 0.09 * d);
  t.axis = SafeNormalized(bust.Normal(t.surface), d);
  t.point = t.surface + (p.tie_radius + 0.003) * t.axis;
  t.u = SafeNormalized(f.axes.col(0) - f.axes.col(0).dot(t.axis) * t.axis, t.axis.unitOrthogonal());
  t.v = t.axis.cross(t.u);
  t.bun_centre = t.surface + (p.bun_flatten * p.bun_radius + 0.004) * t.axis;
  if (p.tie != Tie::kPonytail) return t;
  // The tail leaves the tie between the axis and straight down, bends towards gravity over at
  // most 2.5 cm and rests on the bust (its centre line kept a bundle radius off it). (Leaving
  // along the axis and bending over stiffness / gravity, it stood 10 cm off the back of the head.)
  const double bend = p.gravity / std::min(p.stiffness, 0.025);
  const Vec3 gravity(0, -1, 0);
  const double max_length = 1.6 * p.length_top + 0.05;
  Vec3 pos = t.point, dir = SafeNormalized(t.axis + 0.8 * gravity, gravity), u = t.u;
  t.tail.push_back(pos);
  t.tail_u.push_back(u);
  for (double s = kTailStep; s < max_length; s += kTailStep) {
    dir = SafeNormalized(dir + kTailStep * bend * (gravity - gravity.dot(dir) * dir), gravity);
    bool contact = false;
    Vec3 next = Collide(bust, f, pos + kTailStep * dir, TailRadius(p, s) + 0.002, true, &contact);
    if (next.y() < ModelBox::Origin().y() + 0.005) break;
    dir = SafeNormalized(next - pos, dir);
    pos = pos + kTailStep * dir;
    u = SafeNormalized(u - u.dot(dir) * dir, dir.unitOrthogonal());
    t.tail.push_back(pos);
    t.tail_u.push_back(u);
  }
  t.tail_v.resize(t.tail.size());
  for (size_t k = 0; k < t.tail.size(); ++k) {
    const Vec3 tangent = k + 1 < t.tail.size() ? Vec3(t.tail[k + 1] - t.tail[k]) : t.axis;
    t.tail_v[k] = SafeNormalized(tangent.cross(t.tail_u[k]), t.v);
  }
  return t;
}

// A tied strand: runs over the scalp towards the tie, pulled taut (within 2 mm of its margin),
// enters the bundle on the side it comes from (so strands do not cross there), then follows the
// ponytail's tail at its own place in the bundle's cross-section, or coils around the bun from its
// base to its top. *tie_arc = the arc length at the tie.
std::vector<Vec3> GrowTiedLine(const HairstyleParams& p, const HeadFrame& f, const Bust& bust,
                               const StrandPlan& plan, const TieGeometry& tie, Rng& rng, int points,
                               double* tie_arc) {
  constexpr double kStep = 0.003;
  std::vector<Vec3> line{plan.root};
  Vec3 pos = plan.root, dir = plan.direction;
  double s = 0;
  const double arrive = p.tie_radius + 0.008;
  for (int k = 0; k < 500; ++k) {
    const Vec3 to = tie.point - pos;
    const double dist = to.norm();
    if (dist < arrive) break;
    const Vec3 normal = bust.Normal(pos);
    const double w = SmoothStep(arrive, arrive + 0.03, dist);
    const Vec3 straight = to / dist;
    const Vec3 want = SafeNormalized(
        w * SafeNormalized(Tangential(to, normal), straight) + (1 - w) * straight, straight);
    dir = SafeNormalized(dir + 1.5 * want, want);
    // Hair pulled back at ear height goes over the ear's root and behind it (over the ear proxy
    // it made a bump, against the ear a loop).
    const Vec3 l = f.Local(pos);
    const Vec3 pull = TuckPull(f, pos, l, l.x() >= 0 ? 1 : -1);
    if (pull.squaredNorm() > 0) dir = SafeNormalized(dir + 1.0 * pull, dir);
    // The offset from the scalp builds up over the first 3 cm, as for free hair.
    const double margin = 0.002 + (plan.margin - 0.002) * SmoothStep(0, 0.03, s);
    bool contact = false;
    Vec3 next = Collide(bust, f, pos + std::min(kStep, dist) * dir, margin, false, &contact);
    const double sd = bust.SignedDistance(next);
    if (!contact && dist > 0.03 && sd > margin + 0.002)
      next -= (sd - margin - 0.002) * bust.Normal(next);
    s += (next - pos).norm();
    pos = next;
    line.push_back(pos);
  }
  *tie_arc = s;
  const Vec3 e = pos - tie.point;
  const double phi = std::atan2(e.dot(tie.v), e.dot(tie.u));
  const double rest = std::max(0.03, plan.length - s);
  if (p.tie == Tie::kPonytail) {
    const double rho = std::sqrt(rng.Uniform(0.02, 1.0));
    for (size_t k = 0; k < tie.tail.size() && k * kTailStep <= rest; ++k) {
      const double r = rho * TailRadius(p, k * kTailStep);
      line.push_back(tie.tail[k] +
                     r * (std::cos(phi) * tie.tail_u[k] + std::sin(phi) * tie.tail_v[k]));
    }
  } else {
    // Bun: a spiral on a (flattened) sphere around the bun centre, from the base (next to the
    // head) to near the top, wound so that its length is about the strand's remaining length.
    const double r = p.bun_radius * (0.5 + 0.5 * std::sqrt(rng.Uniform()));
    const double lat0 = -0.8, lat1 = rng.Uniform(0.9, 1.35);
    const double turns = std::max(0.3, rest / (2 * M_PI * r * 0.8));
    const int m = std::max(8, static_cast<int>(rest / kStep));
    for (int k = 0; k <= m; ++k) {
      const double t = static_cast<double>(k) / m;
      const double theta = phi + 2 * M_PI * turns * t;
      const double lat = lat0 + (lat1 - lat0) * t;
      line.push_back(tie.bun_centre +
                     r * std::cos(lat) * (std::cos(theta) * tie.u + std::sin(theta) * tie.v) +
                     p.bun_flatten * r * std::sin(lat) * tie.axis);
    }
    *tie_arc = 1e9;  // no waves or curls on the coils
  }
  return Resample(line, points);
}

// Point of a polyline with equal spacing at arc length s (clamped to its ends).
Vec3 AtArcLength(const std::vector<Vec3>& line, double spacing, double s) {
  if (spacing <= 0) return line.front();
  const double u = std::max(0.0, s / spacing);
  const size_t i = std::min(line.size() - 2, static_cast<size_t>(u));
  const double a = std::min(1.0, u - i);
  return line[i] + a * (line[i + 1] - line[i]);
}

}  // namespace

HairModel GenerateHairstyle(const HairstyleParams& params, const Bust& bust) {
  params.Check();
  const HairstyleParams& p = params;
  const int n = p.strand_count, points = p.points_per_strand;
  const std::vector<ScalpPoint> roots = bust.SampleScalp(n, p.seed ^ 0x5ca1bULL);
  const HeadFrame frame = MakeHeadFrame(bust, roots);

  // 1–2. Plans and centre lines.
  std::vector<StrandPlan> plans(n);
  std::vector<std::vector<Vec3>> centre(n);
  std::optional<TieGeometry> tie;
  if (p.tie != Tie::kNone) tie = MakeTie(p, frame, bust);
  std::vector<double> effect_start(n, 0.0);  // arc length where waves and curls start (the tie)
  ParallelFor(0, n, [&](int64_t i) {
    Rng rng = Rng::ForTask(p.seed, static_cast<uint64_t>(i));
    plans[i] = PlanStrand(p, frame, roots[i], rng);
    centre[i] = plans[i].tied
                    ? GrowTiedLine(p, frame, bust, plans[i], *tie, rng, points, &effect_start[i])
                    : GrowCentreLine(p, frame, bust, plans[i], points);
  });
  std::vector<double> spacing(n);
  for (int i = 0; i < n; ++i) {
    double len = 0;
    for (int j = 1; j < points; ++j) len += (centre[i][j] - centre[i][j - 1]).norm();
    spacing[i] = len / (points - 1);
  }

  // 3. Clump guides: the first clump_count strands (roots are spread uniformly, in random order
  // for the procedural bust's sampler, so any subset is spread too); each strand joins the nearest.
  const int clumps = std::min(p.clump_count, n);
  std::vector<int> clump_of(n, -1);
  if (clumps > 0) {
    Rng pick(p.seed ^ 0xc1c1ULL);
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    for (int i = 0; i < clumps; ++i) std::swap(order[i], order[i + pick.UniformInt(n - i)]);
    std::vector<int> guides(order.begin(), order.begin() + clumps);
    ParallelFor(0, n, [&](int64_t i) {
      double best = std::numeric_limits<double>::max();
      for (int c = 0; c < clumps; ++c) {
        const double d = (roots[guides[c]].position - roots[i].position).squaredNorm();
        if (d < best) best = d, clump_of[i] = guides[c];
      }
      // (Tied strands form their bundle already.)
      if (best > 0.04 * 0.04 || plans[clump_of[i]].fringe != plans[i].fringe || plans[i].tied ||
          plans[clump_of[i]].tied)
        clump_of[i] = -1;
    });
  }

  // 4–5. Clumping, waves, curls, frizz, final collision.
  HairModel model;
  model.strands.resize(n);
  ParallelFor(0, n, [&](int64_t i) {
    Rng rng = Rng::ForTask(p.seed ^ 0xf122ULL, static_cast<uint64_t>(i));
    const int g = clump_of[i];
    Rng clump_rng = Rng::ForTask(p.seed ^ 0xc0ffeeULL, static_cast<uint64_t>(g < 0 ? n + i : g));
    const double clump_phase = clump_rng.Uniform(0, 2 * M_PI);
    const double clump_radius = clump_rng.Uniform(0.8, 1.2);
    std::vector<Vec3> line = centre[i];
    if (g >= 0 && g != i && p.clump_strength > 0) {
      for (int j = 1; j < points; ++j) {
        const double t = static_cast<double>(j) / (points - 1);
        const double w = p.clump_strength * SmoothStep(p.clump_start, 1.0, t);
        if (w <= 0) continue;
        const Vec3 target = AtArcLength(centre[g], spacing[g], j * spacing[i]);
        // Only a guide running close by attracts (strands do not jump to a far-away guide).
        const double gap = (target - line[j]).norm();
        line[j] += w * std::max(0.0, 1 - gap / 0.03) * (target - line[j]);
      }
    }
    std::vector<Vec3> out = line;
    if (p.wave_amplitude > 0 || p.curl_radius > 0) {
      // Parallel-transport frame along the clumped centre line.
      Vec3 outward = SafeNormalized(line[0] - frame.centre, plans[i].normal);
      Vec3 tangent = SafeNormalized(line[1] - line[0], plans[i].direction);
      Vec3 u =
          SafeNormalized(tangent.cross(outward), SafeNormalized(tangent.unitOrthogonal(), outward));
      const double phase = clump_phase + rng.Uniform(-0.3, 0.3);
      const double wave_phase = 0.5 * (clump_phase - M_PI) + rng.Uniform(-0.2, 0.2);
      const double radius = p.curl_radius * clump_radius * rng.Uniform(0.9, 1.1);
      const double amplitude = p.wave_amplitude * clump_radius;
      Vec3 previous_side = Vec3::Zero();
      for (int j = 1; j < points; ++j) {
        const Vec3 t_j = SafeNormalized(line[std::min(j + 1, points - 1)] - line[j - 1], tangent);
        u = SafeNormalized(u - u.dot(t_j) * t_j, t_j.unitOrthogonal());
        const Vec3 v = t_j.cross(u);
        const double s = j * spacing[i];
        const double ramp =
            SmoothStep(effect_start[i], effect_start[i] + std::max(1e-3, p.curl_start), s);
        Vec3 offset = Vec3::Zero();
        if (radius > 0) {
          const double a = phase + 2 * M_PI * s / p.curl_pitch;
          offset += ramp * radius * (std::cos(a) * u + std::sin(a) * v);
        }
        if (amplitude > 0) {
          // The wave's phase follows the height on the head, not the arc length: locks from roots
          // at different heights wave in step, in bands across the hair, as set waves do. (By arc
          // length with a random phase per clump, neighbouring locks crossed at ±40–60° in a
          // lattice: seen on long wavy renders.) The clump phase shifts it by up to ±¼ of a
          // period.
          // It moves the strand sideways within the hair sheet (t × the outward direction from the
          // head centre, the same for every strand passing a place, whatever path it came by; the
          // transported frame differed between neighbours and gave a herringbone) and a little
          // outwards.
          const double height = frame.Local(line[j]).y();
          const double a = wave_phase - 2 * M_PI * height / p.wave_period;
          const Vec3 out_j = SafeNormalized(line[j] - frame.centre, outward);
          // (t × outward flips sign where the strand turns radially outwards, sliding off a
          // shoulder: kept on the side of the previous point's, and blended with it, so the wave
          // does not jump there. With that and the smooth shrinking below, 23 of a long wavy
          // style's 3,000 strands have a step over 12.7 mm, against 158 before.)
          Vec3 raw = t_j.cross(out_j);
          if (raw.dot(previous_side) < 0) raw = -raw;
          const Vec3 side_j = SafeNormalized(raw + 0.3 * previous_side, u);
          previous_side = side_j;
          offset += ramp * amplitude * std::sin(a) * (0.9 * side_j + 0.3 * out_j);
        }
        out[j] = line[j] + offset;
      }
    }
    if (p.frizz > 0) {
      // Value noise over arc length: unit-variance Gaussian knots every kFrizzScale metres joined
      // by a C¹ cubic (smoothstep) blend, so a strand bends by about frizz / kFrizzScale (≈ 4° at
      // the tip for 1 mm) whatever its point spacing. (Point-to-point white kicks, as before,
      // kinked the 1.2 mm-spaced points of short hair by a median 43° per point near the tips:
      // woolly, crosshatched renders; hairgen_test FrizzBendsShortHairSmoothly.)
      const double length = spacing[i] * (points - 1);
      const int knots = static_cast<int>(std::ceil(length / kFrizzScale)) + 2;
      std::vector<Vec3> knot(knots);
      for (Vec3& k : knot) k = Vec3(rng.Normal(), rng.Normal(), rng.Normal());
      for (int j = 1; j < points; ++j) {
        const double x = j * spacing[i] / kFrizzScale;
        const int k = std::min(knots - 2, static_cast<int>(x));
        const double a = SmoothStep(0, 1, x - k);
        // (the blend of two unit Gaussians has variance (1−a)² + a², ≥ ½: rescale to 1)
        const Vec3 noise = ((1 - a) * knot[k] + a * knot[k + 1]) / std::hypot(1 - a, a);
        const double t = static_cast<double>(j) / (points - 1);
        out[j] += p.frizz * std::pow(t, 1.5) * noise;
      }
    }
    Strand& strand = model.strands[i];
    strand.resize(points);
    strand[0] = roots[i].position.cast<float>();
    // Clumping, waves, curls or frizz may move points into the bust or onto the face: their
    // offset from the grown centre line (outside, off the face) is shrunk until they are out
    // (bisection), by the smallest factor within 4 points so the strand stays smooth. (Pushed out
    // along the normal or dropped onto the centre line, points jumped 1.3–2 cm at the shoulders and
    // beside the face.)
    std::vector<double> keep(points, 1.0);
    auto allowed = [&](const Vec3& q) {
      if (bust.SignedDistance(q) < kHairBustMargin) return false;
      const Vec3 l = frame.Local(q);
      return !frame.InFace(l) || (plans[i].fringe && l.y() > frame.brow_y);
    };
    for (int j = 1; j < points; ++j) {
      const Vec3& grown = centre[i][j];
      if (allowed(out[j]) || !allowed(grown)) continue;
      double lo = 0, hi = 1;
      for (int k = 0; k < 6; ++k) {
        const double mid = 0.5 * (lo + hi);
        (allowed(grown + mid * (out[j] - grown)) ? lo : hi) = mid;
      }
      keep[j] = lo;
    }
    for (int j = 1; j < points; ++j) {
      double factor = 1;
      for (int k = std::max(1, j - 4); k <= std::min(points - 1, j + 4); ++k)
        factor = std::min(factor, keep[k]);
      const Vec3& grown = centre[i][j];
      Vec3 q = grown + factor * (out[j] - grown);
      for (int k = 0; k < 4 && bust.SignedDistance(q) < kHairBustMargin; ++k)
        q = bust.PushOutside(q, kHairBustMargin + 0.0005);
      Vec3 l = frame.Local(q);
      if (frame.InFace(l) && !(plans[i].fringe && l.y() > frame.brow_y)) {
        // Clumping, curls or frizz moved the point onto the face: fall back to the grown centre
        // line there (it keeps off the face), or push it sideways if even that is on the face.
        q = centre[i][j];
        l = frame.Local(q);
        if (frame.InFace(l) && !(plans[i].fringe && l.y() > frame.brow_y)) {
          l.x() = (l.x() >= 0 ? 1 : -1) * (frame.FaceHalfWidth(l.y()) + 0.003);
          q = frame.World(l);
        }
        for (int k = 0; k < 4 && bust.SignedDistance(q) < kHairBustMargin; ++k)
          q = bust.PushOutside(q, kHairBustMargin + 0.0005);
      }
      strand[j] = q.cast<float>();
    }
  });
  return model;
}

HairModel MirrorHairModel(const HairModel& model) {
  HairModel out = model;
  for (Strand& s : out.strands)
    for (Eigen::Vector3f& q : s) q.x() = -q.x();
  return out;
}

}  // namespace hairgan
