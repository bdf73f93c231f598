#include "hairgan/bust/procedural_sdf.h"

#include <algorithm>
#include <cmath>

namespace hairgan::bust_internal {

namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// Reference head (the BustOptions defaults).
constexpr double kRefTop = 1.887, kRefChin = 1.575, kRefHalfWidth = 0.08, kRefNose = 0.137,
                 kRefBack = -0.12;

double Ellipsoid(const Vector3d& p, const Vector3d& c, const Vector3d& r) {
  const Vector3d d = p - c;
  const double k0 = d.cwiseQuotient(r).norm();
  const double k1 = d.cwiseQuotient(r.cwiseProduct(r)).norm();
  if (k1 < 1e-12) return -r.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

double Sphere(const Vector3d& p, const Vector3d& c, double r) { return (p - c).norm() - r; }

// Segment a–b swept by a radius varying linearly from ra to rb.
double Cone(const Vector3d& p, const Vector3d& a, const Vector3d& b, double ra, double rb) {
  const Vector3d ba = b - a;
  const double t = std::clamp((p - a).dot(ba) / ba.squaredNorm(), 0.0, 1.0);
  return (p - a - t * ba).norm() - (ra + (rb - ra) * t);
}

double RoundedBox(const Vector3d& p, const Vector3d& c, const Vector3d& half, double r) {
  const Vector3d q = (p - c).cwiseAbs() - (half - Vector3d::Constant(r));
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - r;
}

// Polynomial smooth minimum / maximum with blend width k.
double Smin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
double Smax(double a, double b, double k) { return -Smin(-a, -b, k); }

// Ear of the +x side in the reference frame (the bust is mirror-symmetric): a thin ellipsoid whose
// plane is turned 40° out of the head's side.
double EarReference(const Vector3d& q_abs) {
  static const double kAngle = 40.0 * kPi / 180.0;
  const Vector3d c(0.0955, 1.715, -0.026);
  const Vector3d u(std::sin(kAngle), 0, -std::cos(kAngle));  // backwards and outwards
  const Vector3d n(std::cos(kAngle), 0, std::sin(kAngle));   // ear thickness direction
  const Vector3d d = q_abs - c;
  return Ellipsoid(Vector3d(d.dot(u), d.y(), d.dot(n)), Vector3d::Zero(),
                   Vector3d(0.027, 0.040, 0.0075));
}

// Hairline elevation (degrees above the head-centre plane) as a function of |azimuth| (degrees,
// 0 = face, 90 = side, 180 = back): forehead, temple recess, sideburn, above the ear, nape.
double HairlineElevationDeg(double abs_azimuth_deg) {
  static const double kAz[] = {0, 35, 55, 68, 80, 90, 105, 118, 140, 180};
  static const double kEl[] = {24, 22, 14, 4, 12, 15, 15, 6, -12, -22};
  const int n = sizeof(kAz) / sizeof(kAz[0]);
  if (abs_azimuth_deg >= kAz[n - 1]) return kEl[n - 1];
  for (int i = 1; i < n; ++i) {
    if (abs_azimuth_deg <= kAz[i]) {
      double t = (abs_azimuth_deg - kAz[i - 1]) / (kAz[i] - kAz[i - 1]);
      t = t * t * (3 - 2 * t);  // smooth between the key azimuths
      return kEl[i - 1] + (kEl[i] - kEl[i - 1]) * t;
    }
  }
  return kEl[n - 1];
}

const Vector3d kRefHeadCenter(0, 1.74, -0.005);

}  // namespace

// dlib 68-point order; x < 0 is the subject's right (image left). Jaw entries (0–16) hold the angle
// (degrees, in the front view, counter-clockwise from +x) of the ray from JawCentre() on which the
// point lies; the others are (x, y) positions in metres on the reference head.
const double ProceduralSdf::kLandmarkTemplate[68][2] = {
    // jaw 0–16: from the subject's right temple down to the chin (8) and up to the left.
    {162.0, 0},
    {175.5, 0},
    {189.0, 0},
    {202.5, 0},
    {216.0, 0},
    {229.5, 0},
    {243.0, 0},
    {256.5, 0},
    {270.0, 0},
    {283.5, 0},
    {297.0, 0},
    {310.5, 0},
    {324.0, 0},
    {337.5, 0},
    {351.0, 0},
    {364.5, 0},
    {378.0, 0},
    // right brow 17–21 (outer → inner), left brow 22–26 (inner → outer)
    {-0.056, 1.7505},
    {-0.047, 1.757},
    {-0.036, 1.760},
    {-0.025, 1.7595},
    {-0.013, 1.7565},
    {0.013, 1.7565},
    {0.025, 1.7595},
    {0.036, 1.760},
    {0.047, 1.757},
    {0.056, 1.7505},
    // nose bridge 27–30 (top → tip), nostril base 31–35 (right → left)
    {0.0, 1.737},
    {0.0, 1.718},
    {0.0, 1.699},
    {0.0, 1.680},
    {-0.016, 1.6665},
    {-0.008, 1.6635},
    {0.0, 1.662},
    {0.008, 1.6635},
    {0.016, 1.6665},
    // right eye 36–41: outer corner, upper lid ×2, inner corner, lower lid ×2
    {-0.046, 1.7375},
    {-0.037, 1.7425},
    {-0.025, 1.7425},
    {-0.017, 1.7365},
    {-0.025, 1.7325},
    {-0.037, 1.7325},
    // left eye 42–47: inner corner, upper lid ×2, outer corner, lower lid ×2
    {0.017, 1.7365},
    {0.025, 1.7425},
    {0.037, 1.7425},
    {0.046, 1.7375},
    {0.037, 1.7325},
    {0.025, 1.7325},
    // outer lip 48–59: right corner, upper lip to the left corner (54), lower lip back
    {-0.024, 1.625},
    {-0.015, 1.6315},
    {-0.006, 1.6345},
    {0.0, 1.633},
    {0.006, 1.6345},
    {0.015, 1.6315},
    {0.024, 1.625},
    {0.015, 1.6175},
    {0.007, 1.6125},
    {0.0, 1.612},
    {-0.007, 1.6125},
    {-0.015, 1.6175},
    // inner lip 60–67: right corner, upper inner ×3, left corner, lower inner ×3
    {-0.019, 1.625},
    {-0.007, 1.6275},
    {0.0, 1.627},
    {0.007, 1.6275},
    {0.019, 1.625},
    {0.007, 1.6235},
    {0.0, 1.623},
    {-0.007, 1.6235},
};

ProceduralSdf::ProceduralSdf(const BustOptions& options) : o_(options) {
  o_.Check();
  scale_ = Vector3d(o_.head_half_width / kRefHalfWidth,
                    (o_.head_top_y - o_.chin_y) / (kRefTop - kRefChin),
                    (o_.nose_tip_z - o_.head_back_z) / (kRefNose - kRefBack));
  anchor_ref_ = Vector3d(0, kRefChin, kRefBack);
  anchor_ = Vector3d(0, o_.chin_y, o_.head_back_z);
  min_scale_ = scale_.minCoeff();
  head_bound_centre_ = FromReference(Vector3d(0, 1.73, 0));
  head_bound_radius_ = 0.175 * scale_.maxCoeff();
  body_top_ = o_.chin_y + 0.085 + 0.06;  // above the neck cone's top cap
}

Vector3d ProceduralSdf::FromReference(const Vector3d& q) const {
  return anchor_ + scale_.cwiseProduct(q - anchor_ref_);
}
Vector3d ProceduralSdf::ToReference(const Vector3d& p) const {
  return anchor_ref_ + (p - anchor_).cwiseQuotient(scale_);
}

double ProceduralSdf::HeadReference(const Vector3d& q, bool ears, bool* near_ear) const {
  const Vector3d qa(std::abs(q.x()), q.y(), q.z());
  // Cranium and lower face.
  double d = Ellipsoid(q, Vector3d(0, 1.755, -0.008), Vector3d(0.080, 0.132, 0.112));
  d = Smin(d, Ellipsoid(q, Vector3d(0, 1.655, 0.02), Vector3d(0.064, 0.080, 0.082)), 0.03);
  // Face details only matter near the front of the face: skip them far away (exact, since each
  // blend leaves the shape unchanged beyond its width).
  const double face_bound = Sphere(q, Vector3d(0, 1.67, 0.075), 0.125);
  if (face_bound < std::max(d, 0.0) + 0.03) {
    // Jaw line (both sides; it crosses the mid-plane) and chin.
    d = Smin(d, Cone(q, Vector3d(0.056, 1.64, -0.01), Vector3d(0.016, 1.592, 0.066), 0.017, 0.017),
             0.02);
    d = Smin(d,
             Cone(q, Vector3d(-0.056, 1.64, -0.01), Vector3d(-0.016, 1.592, 0.066), 0.017, 0.017),
             0.02);
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.598, 0.074), Vector3d(0.024, 0.023, 0.024)), 0.015);
    // Cheekbones and brow ridges.
    d = Smin(d, Ellipsoid(qa, Vector3d(0.048, 1.705, 0.058), Vector3d(0.026, 0.018, 0.030)), 0.02);
    d = Smin(d,
             Cone(qa, Vector3d(0.010, 1.754, 0.101), Vector3d(0.050, 1.758, 0.078), 0.007, 0.007),
             0.012);
    // Eye sockets, eyeballs.
    d = Smax(d, -Ellipsoid(qa, Vector3d(0.031, 1.737, 0.103), Vector3d(0.019, 0.011, 0.014)),
             0.008);
    d = Smin(d, Sphere(qa, Vector3d(0.031, 1.737, 0.082), 0.0125), 0.003);
    // Nose: bridge to tip, base, wings.
    d = Smin(d, Cone(q, Vector3d(0, 1.730, 0.098), Vector3d(0, 1.677, 0.124), 0.006, 0.013), 0.01);
    d = Smin(d, Cone(q, Vector3d(0, 1.672, 0.118), Vector3d(0, 1.664, 0.100), 0.007, 0.007), 0.006);
    // Nose root: joins the nose to the face along its whole length (no gap behind it).
    d = Smin(d, Cone(q, Vector3d(0, 1.728, 0.092), Vector3d(0, 1.674, 0.102), 0.008, 0.015), 0.008);
    d = Smin(d, Sphere(qa, Vector3d(0.0145, 1.670, 0.108), 0.0095), 0.006);
    // Lips and the mouth slit.
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.633, 0.094), Vector3d(0.024, 0.0075, 0.011)), 0.006);
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.617, 0.091), Vector3d(0.021, 0.008, 0.011)), 0.006);
    d = Smax(d, -Ellipsoid(q, Vector3d(0, 1.625, 0.104), Vector3d(0.022, 0.0018, 0.008)), 0.002);
  }
  if (ears) {
    const double e = EarReference(qa);
    if (near_ear) *near_ear = e < d;
    d = Smin(d, e, 0.008);
  }
  return d;
}

double ProceduralSdf::Body(const Vector3d& p) const {
  const double r_out = 0.048;
  const double sx = o_.shoulder_half_width - r_out;
  const double top = o_.shoulder_y;
  double d =
      RoundedBox(p, Vector3d(0, top - 0.075, -0.018), Vector3d(sx - 0.032, 0.075, 0.085), 0.045);
  for (double side : {-1.0, 1.0}) {
    d = Smin(d,
             Cone(p, Vector3d(side * 0.035, top + 0.03, -0.03), Vector3d(side * sx, top, -0.025),
                  0.05, r_out),
             0.04);
  }
  const double neck_top = o_.chin_y + 0.085;
  d = Smin(
      d, Cone(p, Vector3d(0, o_.cut_y - 0.01, -0.012), Vector3d(0, neck_top, -0.028), 0.064, 0.054),
      0.03);
  return d;
}

double ProceduralSdf::Distance(const Vector3d& p) const {
  // A part is skipped where a bound shows it cannot change the blend (blend width 0.025): the
  // body lies below body_top_, the head inside a sphere.
  const double cut = o_.cut_y - p.y();
  const double body_bound = p.y() - body_top_;
  if (body_bound > 0.03) {
    const double head = HeadReference(ToReference(p), true, nullptr) * min_scale_;
    if (body_bound > head + 0.03) return head;
    return Smin(head, Body(p), 0.025);
  }
  const double body = Body(p);
  const double head_bound = (p - head_bound_centre_).norm() - head_bound_radius_;
  if (head_bound > std::max(body, cut) + 0.03) return std::max(body, cut);
  return std::max(Smin(HeadReference(ToReference(p), true, nullptr) * min_scale_, body, 0.025),
                  cut);
}

double ProceduralSdf::FaceDistance(const Vector3d& p) const {
  return HeadReference(ToReference(p), false, nullptr) * min_scale_;
}

double ProceduralSdf::EarDistance(const Vector3d& p) const {
  const Vector3d q = ToReference(p);
  return EarReference(Vector3d(std::abs(q.x()), q.y(), q.z())) * min_scale_;
}

Vector3d ProceduralSdf::HeadCenter() const { return FromReference(kRefHeadCenter); }

void ProceduralSdf::AzimuthElevation(const Vector3d& p, double* azimuth, double* elevation) const {
  const Vector3d d = p - HeadCenter();
  *azimuth = std::atan2(d.x(), d.z());
  *elevation = std::atan2(d.y(), std::hypot(d.x(), d.z()));
}

bool ProceduralSdf::InScalpRegion(const Vector3d& p) const {
  const Vector3d d = ToReference(p) - kRefHeadCenter;
  const double az = std::abs(std::atan2(d.x(), d.z())) * 180.0 / kPi;
  const double el = std::atan2(d.y(), std::hypot(d.x(), d.z())) * 180.0 / kPi;
  if (el < HairlineElevationDeg(az)) return false;
  return EarReference(Vector3d(std::abs(d.x() + kRefHeadCenter.x()), d.y() + kRefHeadCenter.y(),
                               d.z() + kRefHeadCenter.z())) > 0.006;
}

Eigen::Vector2d ProceduralSdf::JawCentre() const {
  const Vector3d c = FromReference(Vector3d(0, 1.70, 0));
  return {c.x(), c.y()};
}

Eigen::AlignedBox3d ProceduralSdf::Bounds() const {
  const double ear_x = 0.116 * scale_.x();
  const double x = std::max(o_.shoulder_half_width, ear_x);
  return Eigen::AlignedBox3d(Vector3d(-x, o_.cut_y, std::min(o_.head_back_z, -0.11)),
                             Vector3d(x, o_.head_top_y, o_.nose_tip_z));
}

}  // namespace hairgan::bust_internal
