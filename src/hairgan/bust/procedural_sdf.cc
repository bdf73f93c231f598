#include "hairgan/bust/procedural_sdf.h"

#include <algorithm>
#include <cmath>

#include "hairgan/bust/cranium_map.h"

namespace hairgan::bust_internal {

namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// Reference head (the BustOptions defaults): the USC-HairSalon head's top, chin, cranium
// half-width, nose tip and back.
constexpr double kRefTop = 1.887, kRefChin = 1.610, kRefHalfWidth = 0.1009, kRefNose = 0.137,
                 kRefBack = -0.12;
// The cranium ellipsoid of the reference head (HeadReference).
const Vector3d kCraniumCentre(0, 1.7711, -0.0152), kCraniumRadii(0.1013, 0.1167, 0.1051);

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

// Ear of the +x side in the reference frame (the bust is mirror-symmetric), as the USC head's: from
// the lobe (y ≈ 1.68) to above the eyes (y ≈ 1.77), its rim about 1.5 cm out of the head
// (|x| ≈ 0.115). A thin ellipsoid whose plane is turned 35° out of the head's side and leans out
// 8° at the top, so it follows the head and stands off it everywhere but at its root (a plate
// touching the head at its top and its lobe too would leave a tunnel behind it), plus the root
// that joins its front to the head.
double EarReference(const Vector3d& q_abs) {
  static const double kTurn = 35.0 * kPi / 180.0, kLean = 8.0 * kPi / 180.0;
  static const Vector3d u(std::sin(kTurn), 0, -std::cos(kTurn));  // backwards and outwards
  static const Vector3d v(std::sin(kLean), std::cos(kLean), 0);   // up, leaning out
  static const Vector3d n = u.cross(v).normalized();              // ear thickness direction
  static const Vector3d w = n.cross(u);                           // up, orthogonal to u
  const Vector3d c(0.1015, 1.724, -0.015);
  const Vector3d d = q_abs - c;
  const double plate = Ellipsoid(Vector3d(d.dot(u), d.dot(w), d.dot(n)), Vector3d::Zero(),
                                 Vector3d(0.023, 0.047, 0.008));
  const double root =
      Ellipsoid(q_abs, Vector3d(0.093, 1.721, -0.010), Vector3d(0.011, 0.028, 0.016));
  return Smin(plate, root, 0.008);
}

// Hairline elevation (degrees above the head-centre plane) as a function of |azimuth| (degrees,
// 0 = face, 90 = side, 180 = back): forehead (42° ≈ 6 cm above the brows), temple corners, down the
// temple to the sideburn in front of the ear (−6° ≈ mid-ear height), over the ear (22°, above its
// top), behind it and down to the nape (−36°, about the earlobes' height).
double HairlineElevationDeg(double abs_azimuth_deg) {
  static const double kAz[] = {0, 25, 40, 52, 62, 70, 76, 84, 92, 104, 114, 124, 140, 160, 180};
  static const double kEl[] = {42, 41, 37, 26, 10, -4, -6, 6, 22, 24, 18, 0, -22, -33, -36};
  const int n = sizeof(kAz) / sizeof(kAz[0]);
  if (abs_azimuth_deg >= kAz[n - 1]) return kEl[n - 1];
  // Cubic Hermite through the keys (tangents from the neighbouring keys, flat at the face and the
  // back), so the line has no steps between the key azimuths.
  auto slope = [&](int i) {
    if (i == 0 || i == n - 1) return 0.0;
    return (kEl[i + 1] - kEl[i - 1]) / (kAz[i + 1] - kAz[i - 1]);
  };
  int i = 1;
  while (abs_azimuth_deg > kAz[i]) ++i;
  const double h = kAz[i] - kAz[i - 1];
  const double t = (abs_azimuth_deg - kAz[i - 1]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * kEl[i - 1] + (t3 - 2 * t2 + t) * h * slope(i - 1) +
         (-2 * t3 + 3 * t2) * kEl[i] + (t3 - t2) * h * slope(i);
}

const Vector3d kRefHeadCenter(0, 1.74, -0.005);

}  // namespace

// dlib 68-point order; x < 0 is the subject's right (image left). Front-view (x, y) positions in
// metres on the reference head: the landmarks of the USC-HairSalon head (HairStep's landmark vertex
// ids on its head mesh) made mirror-symmetric (each point averaged with its mirrored partner; the
// USC face sits 4 mm off its mid-plane).
const double ProceduralSdf::kLandmarkTemplate[68][2] = {
    // jaw 0–16: from the subject's right temple down to the chin (8) and up to the left.
    {-0.0845, 1.7463},
    {-0.0871, 1.7222},
    {-0.0848, 1.7027},
    {-0.0815, 1.6784},
    {-0.0735, 1.6582},
    {-0.0634, 1.6463},
    {-0.0479, 1.6324},
    {-0.0269, 1.6224},
    {0.0000, 1.6177},
    {0.0269, 1.6224},
    {0.0479, 1.6324},
    {0.0634, 1.6463},
    {0.0735, 1.6582},
    {0.0815, 1.6784},
    {0.0848, 1.7027},
    {0.0871, 1.7222},
    {0.0845, 1.7463},
    // right brow 17–21 (outer → inner), left brow 22–26 (inner → outer)
    {-0.0728, 1.7665},
    {-0.0685, 1.7708},
    {-0.0585, 1.7752},
    {-0.0439, 1.7780},
    {-0.0262, 1.7709},
    {0.0262, 1.7709},
    {0.0439, 1.7780},
    {0.0585, 1.7752},
    {0.0685, 1.7708},
    {0.0728, 1.7665},
    // nose bridge 27–30 (top → tip), nostril base 31–35 (right → left)
    {0.0000, 1.7460},
    {0.0000, 1.7270},
    {0.0000, 1.7145},
    {0.0000, 1.7040},
    {-0.0208, 1.6939},
    {-0.0136, 1.6954},
    {0.0000, 1.6957},
    {0.0136, 1.6954},
    {0.0208, 1.6939},
    // right eye 36–41: outer corner, upper lid ×2, inner corner, lower lid ×2
    {-0.0592, 1.7429},
    {-0.0531, 1.7492},
    {-0.0372, 1.7516},
    {-0.0256, 1.7450},
    {-0.0378, 1.7389},
    {-0.0515, 1.7383},
    // left eye 42–47: inner corner, upper lid ×2, outer corner, lower lid ×2
    {0.0256, 1.7450},
    {0.0372, 1.7516},
    {0.0531, 1.7492},
    {0.0592, 1.7429},
    {0.0515, 1.7383},
    {0.0378, 1.7389},
    // outer lip 48–59: right corner, upper lip to the left corner (54), lower lip back
    {-0.0367, 1.6719},
    {-0.0219, 1.6735},
    {-0.0082, 1.6745},
    {0.0000, 1.6737},
    {0.0082, 1.6745},
    {0.0219, 1.6735},
    {0.0367, 1.6719},
    {0.0212, 1.6629},
    {0.0126, 1.6597},
    {0.0000, 1.6569},
    {-0.0126, 1.6597},
    {-0.0212, 1.6629},
    // inner lip 60–67: right corner, upper inner ×3, left corner, lower inner ×3
    {-0.0308, 1.6701},
    {-0.0113, 1.6702},
    {0.0000, 1.6692},
    {0.0113, 1.6702},
    {0.0308, 1.6701},
    {0.0107, 1.6645},
    {0.0000, 1.6632},
    {-0.0107, 1.6645},
};

ProceduralSdf::ProceduralSdf(const BustOptions& options) : o_(options) {
  o_.Check();
  scale_ = Vector3d(o_.head_half_width / kRefHalfWidth,
                    (o_.head_top_y - o_.chin_y) / (kRefTop - kRefChin),
                    (o_.nose_tip_z - o_.head_back_z) / (kRefNose - kRefBack));
  anchor_ref_ = Vector3d(0, kRefChin, kRefBack);
  anchor_ = Vector3d(0, o_.chin_y, o_.head_back_z);
  min_scale_ = scale_.minCoeff();
  head_bound_centre_ = FromReference(Vector3d(0, 1.74, -0.005));
  head_bound_radius_ = 0.19 * scale_.maxCoeff();
  body_top_ = o_.chin_y + 0.0715 + 0.07;  // above the neck cone's top cap
}

double ProceduralSdf::DistanceScale(const Vector3d& q, double d_ref) const {
  if (CraniumMapIsIdentity(o_)) return min_scale_;
  // The reference point of p is q = ((x − c(y)) / k(y), y, z) (cranium_map.h), whose Jacobian in
  // (x, y) is J = [[1/k, −(q.x·k' + c')/k], [0, 1]]. Far from the surface the reference
  // distance is divided by J's spectral norm, a bound on how much J stretches any direction (a
  // lower bound on the distance, safe for sphere tracing). Near it, it is divided by |Jᵀ·n|, the
  // stretch along the surface normal n, which makes it the distance to first order; n is taken
  // from the cranium ellipsoid (the narrowed part), blended to the bound over 2 cm.
  double slope = 0, shift_slope = 0;
  const double k = CraniumScaleAt(o_, q.y(), &slope);
  CraniumShiftAt(o_, q.y(), &shift_slope);
  const double a = 1 / k, b = (q.x() * slope + shift_slope) / k;
  const double tr = a * a + b * b + 1;
  const double bound = std::sqrt(0.5 * (tr + std::sqrt(std::max(tr * tr - 4 * a * a, 0.0))));
  const Vector3d n = (q - kCraniumCentre).cwiseQuotient(kCraniumRadii.cwiseProduct(kCraniumRadii));
  const double nn = n.norm();
  double along = bound;
  if (nn > 1e-12) {
    const Vector3d u = n / nn;  // Jᵀ·u
    along = Vector3d(a * u.x(), -b * u.x() + u.y(), u.z()).norm();
  }
  const double w = std::clamp(std::abs(d_ref) / 0.02, 0.0, 1.0);
  return min_scale_ / ((1 - w) * along + w * bound);
}

Vector3d ProceduralSdf::FromReference(const Vector3d& q) const {
  const Vector3d w = CraniumFitMap(o_, q);
  return anchor_ + scale_.cwiseProduct(w - anchor_ref_);
}
Vector3d ProceduralSdf::ToReference(const Vector3d& p) const {
  Vector3d q = anchor_ref_ + (p - anchor_).cwiseQuotient(scale_);
  return CraniumFitUnmap(o_, q);
}

// The primitives were fitted (least squares of the distance, Levenberg–Marquardt) to 238 vertices
// of the USC-HairSalon head mesh (cranium, forehead, temples, cheeks, jaw, chin, under the chin,
// neck, back of the head) and to its 68 landmarks: the surface passes within 1.6 mm rms of those
// vertices. Paired features are modelled on the +x side (qa) and mirrored.
double ProceduralSdf::HeadReference(const Vector3d& q, bool ears, bool* near_ear) const {
  const Vector3d qa(std::abs(q.x()), q.y(), q.z());
  // Cranium and the forehead in front of it.
  double d = Ellipsoid(q, kCraniumCentre, kCraniumRadii);
  d = Smin(d, Ellipsoid(q, Vector3d(0, 1.7901, 0.0232), Vector3d(0.0841, 0.0821, 0.0896)), 0.02);
  // The face only matters near the front of the head: skip it far away (exact, since each blend
  // leaves the shape unchanged beyond its width and every face primitive lies inside the sphere).
  const double face_bound = Sphere(q, Vector3d(0, 1.70, 0.05), 0.12);
  if (face_bound < std::max(d, 0.0) + 0.03) {
    // Cheeks (cheekbones and the flat side of the face), jaw line to the chin, chin, and the
    // rounded front of the jaws under the lips.
    d = Smin(d, Ellipsoid(qa, Vector3d(0.0399, 1.7060, 0.0449), Vector3d(0.0438, 0.0539, 0.0561)),
             0.025);
    d = Smin(d,
             Cone(qa, Vector3d(0.0559, 1.6614, 0.0366), Vector3d(0.0258, 1.6390, 0.0642), 0.0233,
                  0.0233),
             0.02);
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.6241, 0.0870), Vector3d(0.0294, 0.0128, 0.0223)), 0.015);
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.664, 0.064), Vector3d(0.048, 0.048, 0.040)), 0.02);
    // Brow ridges and eyeballs (shallow sockets: the eyes sit 1 cm behind the brows).
    d = Smin(d,
             Cone(qa, Vector3d(0.0250, 1.7838, 0.1067), Vector3d(0.0583, 1.7652, 0.0821), 0.0109,
                  0.0109),
             0.02);
    d = Smin(d, Sphere(qa, Vector3d(0.0429, 1.7459, 0.0914), 0.0075), 0.016);
    // Nose: bridge to tip, its root (joins it to the face along its length: no gap behind it), the
    // rounded tip (reaching back into the face) and the nostril wings (closed: the surface stays a
    // sphere topologically).
    d = Smin(d, Cone(q, Vector3d(0, 1.7541, 0.0982), Vector3d(0, 1.7018, 0.1220), 0.0139, 0.0133),
             0.015);
    d = Smin(d, Cone(q, Vector3d(0, 1.745, 0.095), Vector3d(0, 1.700, 0.100), 0.009, 0.014), 0.008);
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.697, 0.118), Vector3d(0.0135, 0.011, 0.0185)), 0.006);
    d = Smin(d, Ellipsoid(qa, Vector3d(0.0125, 1.6945, 0.1065), Vector3d(0.0095, 0.0085, 0.0125)),
             0.012);
    // Upper and lower lip, and the pits of the mouth corners.
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.6725, 0.1005), Vector3d(0.030, 0.0055, 0.012)), 0.005);
    d = Smin(d, Ellipsoid(q, Vector3d(0, 1.659, 0.0955), Vector3d(0.025, 0.0085, 0.0115)), 0.005);
    d = Smax(d, -Ellipsoid(qa, Vector3d(0.036, 1.6705, 0.095), Vector3d(0.007, 0.0035, 0.007)),
             0.004);
  }
  if (ears) {
    const double e = EarReference(qa);
    if (near_ear) *near_ear = e < d;
    d = Smin(d, e, 0.010);
  }
  return d;
}

double ProceduralSdf::Body(const Vector3d& p) const {
  const double top = o_.shoulder_y;
  // Chest: a rounded box under the shoulders, down to the cut.
  double d = RoundedBox(p, Vector3d(0, top - 0.075, -0.02),
                        Vector3d(o_.shoulder_half_width - 0.08, 0.075, 0.115), 0.045);
  // Shoulders: one flat ellipsoid across, from the neck (y ≈ shoulder_y + 0.09) down to
  // |x| = shoulder_half_width at y = shoulder_y; a smooth dome in the side view, as deep as the
  // chest (no ball at the shoulder end).
  const double ry = 0.11, dy = 0.01;
  const double rx = o_.shoulder_half_width / std::sqrt(1 - (dy / ry) * (dy / ry));
  d = Smin(d, Ellipsoid(p, Vector3d(0, top - dy, -0.03), Vector3d(rx, ry, 0.14)), 0.03);
  // Neck (fitted to the USC head's neck between the jaw and y = 1.55), widening a little below.
  const double neck_top = o_.chin_y + 0.0714;
  d = Smin(d,
           Cone(p, Vector3d(0, o_.cut_y - 0.01, -0.0602), Vector3d(0, neck_top, -0.0121), 0.0714,
                0.0690),
           0.03);
  return d;
}

double ProceduralSdf::Distance(const Vector3d& p) const {
  // A part is skipped where a bound shows it cannot change the blend (blend width 0.025): the
  // body lies below body_top_, the head inside a sphere.
  const double cut = o_.cut_y - p.y();
  const double body_bound = p.y() - body_top_;
  if (body_bound > 0.03) {
    const Vector3d q = ToReference(p);
    const double head_ref = HeadReference(q, true, nullptr);
    const double head = head_ref * DistanceScale(q, head_ref);
    if (body_bound > head + 0.03) return head;
    return Smin(head, Body(p), 0.025);
  }
  const double body = Body(p);
  const double head_bound = (p - head_bound_centre_).norm() - head_bound_radius_;
  if (head_bound > std::max(body, cut) + 0.03) return std::max(body, cut);
  const Vector3d q = ToReference(p);
  const double head_ref = HeadReference(q, true, nullptr);
  return std::max(Smin(head_ref * DistanceScale(q, head_ref), body, 0.025), cut);
}

double ProceduralSdf::FaceDistance(const Vector3d& p) const {
  const Vector3d q = ToReference(p);
  const double d = HeadReference(q, false, nullptr);
  return d * DistanceScale(q, d);
}

double ProceduralSdf::EarDistance(const Vector3d& p) const {
  const Vector3d q = ToReference(p);
  const double d = EarReference(Vector3d(std::abs(q.x()), q.y(), q.z()));
  return d * DistanceScale(q, d);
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
                               d.z() + kRefHeadCenter.z())) > 0.009;
}

Eigen::AlignedBox3d ProceduralSdf::Bounds() const {
  const double ear_x = 0.125 * scale_.x();
  // The shoulder ellipsoid reaches a little beyond shoulder_half_width below shoulder_y.
  const double x = std::max(1.05 * o_.shoulder_half_width, ear_x);
  return Eigen::AlignedBox3d(Vector3d(-x, o_.cut_y, std::min(o_.head_back_z, -0.18)),
                             Vector3d(x, o_.head_top_y, o_.nose_tip_z));
}

}  // namespace hairgan::bust_internal
