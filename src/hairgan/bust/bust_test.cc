#include "hairgan/bust/bust.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"

namespace hairgan {
namespace {

using Eigen::Vector3d;

const Bust& Default() {
  static const Bust bust = Bust::Procedural();
  return bust;
}

// First hit of a ray, or NaN.
Vector3d Hit(const Bust& b, const Vector3d& o, const Vector3d& d) {
  const auto t = b.RayCast(o, d, 2.0);
  return t ? Vector3d(o + *t * d) : Vector3d::Constant(NAN);
}

TEST(BustProportions, MatchDesign) {
  const Bust& b = Default();
  // Head top: highest hit of rays cast downwards near the mid-plane.
  double top = -1;
  for (double x = -0.02; x <= 0.02; x += 0.002)
    for (double z = -0.04; z <= 0.04; z += 0.002)
      top = std::max(top, Hit(b, {x, 2.2, z}, {0, -1, 0}).y());
  EXPECT_NEAR(top, 1.887, 0.003);
  // Back of the head: the furthest hit of rays cast forwards.
  double back = 1;
  for (double y = 1.65; y <= 1.85; y += 0.002)
    back = std::min(back, Hit(b, {0, y, -0.5}, {0, 0, 1}).z());
  EXPECT_NEAR(back, -0.12, 0.003);
  // Nose tip: the nearest point to the camera.
  double nose = -1;
  for (double x = -0.01; x <= 0.01; x += 0.001)
    for (double y = 1.64; y <= 1.72; y += 0.001)
      nose = std::max(nose, Hit(b, {x, y, 0.5}, {0, 0, -1}).z());
  EXPECT_NEAR(nose, 0.137, 0.002);
  // Chin: going down from the mouth, the lowest height at which a front ray at x = 0 still hits the
  // face (z > 0.06) before it first meets the neck behind.
  double chin = 2;
  for (double y = 1.66; y >= 1.5 && Hit(b, {0, y, 0.5}, {0, 0, -1}).z() > 0.06; y -= 0.0005)
    chin = y;
  EXPECT_GE(chin, 1.60);
  EXPECT_LE(chin, 1.62);
  // Head width without ears (above the ears) and with ears.
  double half_width = 0, ear_half_width = 0;
  for (double y = 1.60; y <= 1.88; y += 0.002)
    for (double z = -0.1; z <= 0.1; z += 0.002) {
      const double x = Hit(b, {0.5, y, z}, {-1, 0, 0}).x();
      if (!(x > 0)) continue;
      if (y > 1.78) half_width = std::max(half_width, x);
      ear_half_width = std::max(ear_half_width, x);
      const double mx = Hit(b, {-0.5, y, z}, {1, 0, 0}).x();
      EXPECT_NEAR(mx, -x, 1e-3) << "asymmetric at y=" << y << " z=" << z;
    }
  EXPECT_NEAR(2 * half_width, 0.20, 0.006);      // USC head: 0.197 above the ears
  EXPECT_NEAR(2 * ear_half_width, 0.23, 0.008);  // USC head: 0.230
  // Shoulders: |x| reached at y = 1.45.
  double shoulder = 0;
  for (double z = -0.1; z <= 0.08; z += 0.002)
    shoulder = std::max(shoulder, Hit(b, {0.6, 1.45, z}, {-1, 0, 0}).x());
  EXPECT_NEAR(shoulder, 0.28, 0.006);
  // Flat cut.
  EXPECT_LT(b.SignedDistance({0, 1.401, 0}), 0);
  EXPECT_LT(b.SignedDistance({0.15, 1.401, 0}), 0);
  EXPECT_GT(b.SignedDistance({0, 1.399, 0}), 0);
  EXPECT_NEAR(b.SignedDistance({0.1, 1.39, 0}), 0.01, 1e-3);
}

TEST(BustSdf, NormalsAndDistances) {
  const Bust& b = Default();
  EXPECT_LT(b.SignedDistance(b.HeadCenter()), -0.05);
  EXPECT_NEAR(b.SignedDistance({0, 1.897, 0}), 0.01, 1e-3);  // 1 cm above the head top
  EXPECT_GT(b.Normal({0, 1.887, -0.008}).y(), 0.99);
  EXPECT_LT(b.Normal({0, 1.75, -0.12}).z(), -0.97);
  EXPECT_GT(b.SignedDistance({0, 1.6, 0.5}), 0.3);     // far in front: conservative, positive
  EXPECT_GT(b.SignedDistance({0.9, 2.5, -0.7}), 0.5);  // outside the cached grid
  // Gradient norm ≈ 1 near the surface (a true distance, not just an implicit function).
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const auto s = b.SampleScalp(1, i)[0];
    const Vector3d p = s.position + 0.003 * s.normal;
    EXPECT_NEAR(b.SignedDistance(p), 0.003, 6e-4);
  }
}

TEST(BustSdf, RayCastAndPushOutside) {
  const Bust& b = Default();
  EXPECT_FALSE(b.RayCast({0.3, 1.9, 0.5}, {0, 0, -1}, 2.0));  // passes beside the bust
  EXPECT_FALSE(b.RayCast({0, 1.75, 0.5}, {0, 0, -1}, 0.2));   // stops short
  const auto t = b.RayCast({0, 1.75, 0.5}, {0, 0, -1}, 2.0);
  ASSERT_TRUE(t);
  EXPECT_LT(std::abs(b.SignedDistance({0, 1.75, 0.5 - *t})), 1e-4);
  // PushOutside: inside → on the margin shell; far outside → unchanged.
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const Vector3d p = b.HeadCenter() + 0.09 * rng.UnitVector();
    const Vector3d q = b.PushOutside(p, 0.002);
    if (b.SignedDistance(p) >= 0.002) {
      EXPECT_EQ(q, p);
    } else {
      EXPECT_NEAR(b.SignedDistance(q), 0.002, 1e-5) << p.transpose();
    }
  }
  const Vector3d far(0, 2.0, 0.3);
  EXPECT_EQ(b.PushOutside(far, 0.01), far);
}

// Every depth pixel is the first surface crossing along its camera ray.
void CheckDepthMap(const Bust& b, int size, int stride) {
  const std::vector<float> depth = BustDepthMap(b, size);
  ASSERT_EQ(depth.size(), size_t(size) * size);
  const ImageCamera camera(size);
  const double z_min = ModelBox::Origin().z(), d_box = ModelBox::Size().z();
  int hits = 0;
  for (int v = 0; v < size; v += stride)
    for (int u = 0; u < size; u += stride) {
      const float value = depth[v * size + u];
      const Eigen::Vector2d xy = camera.PixelCenter(u, v);
      const double z_hit = value > 0 ? z_min + value * d_box : z_min;
      if (value > 0) {
        ++hits;
        EXPECT_LT(std::abs(b.SignedDistance({xy.x(), xy.y(), z_hit})), 1e-3) << u << "," << v;
      }
      for (double z = z_min + d_box; z > z_hit + 1.5e-3; z -= 5e-4)
        ASSERT_GT(b.SignedDistance({xy.x(), xy.y(), z}), 0) << u << "," << v << " z=" << z;
    }
  EXPECT_GT(hits, 0);
}

TEST(BustDepthMap, MatchesImplicitSurface) {
  CheckDepthMap(Default(), 256, 3);
  // Brighter is nearer: the nose tip pixel is the brightest of the face.
  const int s = 128;
  const std::vector<float> depth = BustDepthMap(Default(), s);
  const float max_value = *std::max_element(depth.begin(), depth.end());
  const Eigen::Vector2d nose = ImageCamera(s).PointToPixel(Default().Landmarks()[30]);
  EXPECT_NEAR(max_value, (0.137 - ModelBox::Origin().z()) / ModelBox::Size().z(), 0.01);
  EXPECT_GT(depth[int(nose.y()) * s + int(nose.x())], max_value - 0.02);
  EXPECT_EQ(depth[0], 0.0f);
}

TEST(BustDepthMap, PosedBust) {
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(0.3, Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.1, Vector3d::UnitX()));
  Eigen::Isometry3d about_head = Eigen::Translation3d(Default().HeadCenter()) * pose *
                                 Eigen::Translation3d(-Default().HeadCenter());
  CheckDepthMap(Default().Posed(about_head), 128, 2);
}

TEST(BustLandmarks, OnSurfaceWithDlibLayout) {
  const std::vector<Vector3d> l = Default().Landmarks();
  ASSERT_EQ(l.size(), 68u);
  for (int i = 0; i < 68; ++i) EXPECT_LT(std::abs(Default().SignedDistance(l[i])), 1e-3) << i;
  auto mean_y = [&](int a, int b) {
    double s = 0;
    for (int i = a; i <= b; ++i) s += l[i].y();
    return s / (b - a + 1);
  };
  const double brows = mean_y(17, 26), eyes = mean_y(36, 47), mouth = mean_y(48, 67);
  EXPECT_GT(brows, eyes + 0.01);
  EXPECT_GT(eyes, l[30].y() + 0.03);  // nose tip
  EXPECT_GT(l[30].y(), l[33].y());    // tip above the nostril base
  EXPECT_GT(l[33].y(), mouth + 0.01);
  EXPECT_GT(mouth, l[8].y() + 0.02);       // chin
  EXPECT_GT(l[30].z(), l[39].z() + 0.02);  // the nose sticks out
  // Subject's right (image left) is −x: jaw 0, right brow 17, right eye 36, mouth corner 48.
  for (int i : {0, 4, 17, 36, 39, 48, 31}) EXPECT_LT(l[i].x(), -0.01) << i;
  // Outer eye corners as far apart as the USC head's (0.1184 m).
  EXPECT_NEAR(l[45].x() - l[36].x(), 0.1184, 0.005);
  // Jaw outline goes down monotonically from 0 to 8, and is wider than the eyes.
  for (int i = 1; i <= 8; ++i) EXPECT_LT(l[i].y(), l[i - 1].y()) << i;
  EXPECT_LT(l[0].x(), l[36].x() - 0.01);
  // Left/right symmetry.
  std::vector<std::pair<int, int>> mirror;
  for (int i = 0; i <= 16; ++i) mirror.push_back({i, 16 - i});
  for (int i = 0; i < 10; ++i) mirror.push_back({17 + i, 26 - i});
  for (int i = 27; i <= 30; ++i) mirror.push_back({i, i});
  for (int i = 0; i < 5; ++i) mirror.push_back({31 + i, 35 - i});
  const int eyes_pairs[][2] = {{36, 45}, {37, 44}, {38, 43}, {39, 42}, {40, 47}, {41, 46}};
  for (auto& e : eyes_pairs) mirror.push_back({e[0], e[1]});
  for (int i = 0; i <= 6; ++i) mirror.push_back({48 + i, 54 - i});
  for (int i = 0; i <= 4; ++i) mirror.push_back({55 + i, 59 - i});
  for (int i = 0; i <= 4; ++i) mirror.push_back({60 + i, 64 - i});
  for (int i = 0; i <= 2; ++i) mirror.push_back({65 + i, 67 - i});
  for (auto [a, b] : mirror) {
    EXPECT_NEAR(l[a].x(), -l[b].x(), 1e-3) << a << "/" << b;
    EXPECT_NEAR(l[a].y(), l[b].y(), 1e-3) << a << "/" << b;
    EXPECT_NEAR(l[a].z(), l[b].z(), 1e-3) << a << "/" << b;
  }
}

// The 68 landmarks of the USC-HairSalon head (dlib order; x y z, model space): HairStep's
// data/head_model.obj at the vertex ids of its data/landmark_id_uschair.obj
// (github.com/GAP-LAB-CUHK-SZ/HairStep). Interocular distance 0.0881 m.
const double kUscLandmarks[68][3] = {
    {-0.08733, 1.74707, 0.04193}, {-0.08969, 1.72297, 0.03132}, {-0.08747, 1.70345, 0.02804},
    {-0.08449, 1.67924, 0.03668}, {-0.07644, 1.65952, 0.04891}, {-0.06680, 1.64773, 0.05905},
    {-0.05254, 1.63196, 0.06850}, {-0.03255, 1.62329, 0.09533}, {-0.00609, 1.61769, 0.10623},
    {0.02127, 1.62143, 0.09809},  {0.04322, 1.63284, 0.07875},  {0.06001, 1.64479, 0.06565},
    {0.07061, 1.65693, 0.05573},  {0.07843, 1.67765, 0.04294},  {0.08203, 1.70188, 0.03414},
    {0.08441, 1.72133, 0.03738},  {0.08165, 1.74542, 0.04771},  {-0.07639, 1.76738, 0.07609},
    {-0.07250, 1.77151, 0.08498}, {-0.06284, 1.77563, 0.09791}, {-0.04838, 1.77831, 0.10736},
    {-0.03114, 1.77082, 0.11267}, {0.02127, 1.77091, 0.11438},  {0.03945, 1.77771, 0.10963},
    {0.05414, 1.77478, 0.10129},  {0.06448, 1.77004, 0.08941},  {0.06931, 1.76558, 0.08136},
    {-0.00556, 1.74603, 0.11605}, {-0.00496, 1.72704, 0.12590}, {-0.00566, 1.71451, 0.13146},
    {-0.00588, 1.70402, 0.13558}, {-0.02474, 1.69257, 0.11159}, {-0.01731, 1.69432, 0.12779},
    {-0.00586, 1.69570, 0.13657}, {0.00991, 1.69639, 0.12657},  {0.01686, 1.69524, 0.11387},
    {-0.06322, 1.74328, 0.08601}, {-0.05754, 1.74942, 0.09561}, {-0.04202, 1.75084, 0.10007},
    {-0.03083, 1.74468, 0.09765}, {-0.04267, 1.73906, 0.09846}, {-0.05446, 1.73833, 0.09572},
    {0.02031, 1.74530, 0.09939},  {0.03247, 1.75232, 0.10280},  {0.04857, 1.74908, 0.09827},
    {0.05511, 1.74244, 0.08950},  {0.04856, 1.73832, 0.09695},  {0.03294, 1.73880, 0.10028},
    {-0.03962, 1.67267, 0.08673}, {-0.02565, 1.67465, 0.10264}, {-0.01253, 1.67506, 0.11117},
    {-0.00458, 1.67365, 0.11143}, {0.00379, 1.67389, 0.11201},  {0.01818, 1.67240, 0.10472},
    {0.03370, 1.67120, 0.09206},  {0.01744, 1.66192, 0.09821},  {0.00840, 1.65905, 0.10491},
    {-0.00438, 1.65693, 0.10736}, {-0.01678, 1.66043, 0.10398}, {-0.02488, 1.66389, 0.09649},
    {-0.03430, 1.67201, 0.08799}, {-0.01555, 1.67095, 0.10917}, {-0.00459, 1.66924, 0.11198},
    {0.00707, 1.66950, 0.11020},  {0.02731, 1.66816, 0.08999},  {0.00675, 1.66389, 0.10383},
    {-0.00413, 1.66320, 0.10595}, {-0.01472, 1.66519, 0.10304},
};

double Rms(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]).squaredNorm();
  return std::sqrt(s / a.size());
}

TEST(BustLandmarks, MatchTheUscHead) {
  const std::vector<Vector3d> l = Default().Landmarks();
  std::vector<Vector3d> usc(68);
  double mean_x = 0;
  for (int i = 0; i < 68; ++i) {
    usc[i] = Vector3d(kUscLandmarks[i][0], kUscLandmarks[i][1], kUscLandmarks[i][2]);
    mean_x += usc[i].x() / 68;
  }
  // The USC face sits 4.1 mm to the subject's right of x = 0 and is slightly asymmetric; the bust
  // is mirror-symmetric about x = 0 (data mirroring relies on it), which alone leaves 4.7 mm rms.
  // So the 4 mm bound holds with the face moved back onto the mid-plane (a shift along x only);
  // the plain rms is bounded by the symmetric floor plus a little.
  EXPECT_NEAR(mean_x, -0.0041, 2e-4);
  std::vector<Vector3d> centred = usc;
  for (Vector3d& p : centred) p.x() -= mean_x;
  const double rms = Rms(l, centred);
  EXPECT_LT(rms, 0.004);           // measured 2.7 mm
  EXPECT_LT(Rms(l, usc), 0.0052);  // measured 4.9 mm (floor 4.7 mm)
  // Depth alone (the template gives x, y; the surface gives z): measured 2.5 mm.
  double z2 = 0;
  for (int i = 0; i < 68; ++i) z2 += std::pow(l[i].z() - usc[i].z(), 2) / 68;
  EXPECT_LT(std::sqrt(z2), 0.003);
  for (int i = 0; i < 68; ++i) EXPECT_LT((l[i] - centred[i]).norm(), 0.009) << i;
  // The face's proportions (the reference file's header): eyes 88 mm apart, eyes–mouth 0.87,
  // eyes–chin 1.44, jaw 1.92 interocular distances, nose tip 39 mm in front of the eyes.
  auto mean = [&](int a, int b) {
    Vector3d c = Vector3d::Zero();
    for (int i = a; i <= b; ++i) c += l[i];
    return Vector3d(c / (b - a + 1));
  };
  const Vector3d right_eye = mean(36, 41), left_eye = mean(42, 47);
  const double iod = (left_eye - right_eye).norm();
  const double eye_y = 0.5 * (right_eye.y() + left_eye.y());
  EXPECT_NEAR(iod, 0.0881, 0.002);
  EXPECT_NEAR((eye_y - mean(48, 67).y()) / iod, 0.87, 0.03);
  EXPECT_NEAR((eye_y - l[8].y()) / iod, 1.44, 0.03);
  EXPECT_NEAR((l[16] - l[0]).norm() / iod, 1.92, 0.05);
  EXPECT_NEAR(l[30].z() - 0.5 * (right_eye.z() + left_eye.z()), 0.039, 0.003);
}

// Vertices of the USC head mesh (as kUscLandmarks; raw, the face 4.1 mm off the mid-plane): the
// forehead, temples, sides and back of the cranium, cheeks, jaw, chin, under the chin and the neck.
// The procedural primitives were fitted to these and 200 more.
const double kUscSurface[][3] = {
    {-0.010717, 1.763781, 0.115030},  {-0.051916, 1.846347, 0.065955},
    {-0.015311, 1.837499, 0.095285},  {-0.081792, 1.772180, 0.061955},
    {-0.013228, 1.794215, 0.113280},  {0.084776, 1.780317, 0.043013},
    {-0.036023, 1.712083, -0.100373}, {-0.037295, 1.674372, -0.081822},
    {-0.047782, 1.620068, 0.048531},  {-0.009936, 1.745770, 0.115206},
    {-0.036188, 1.594958, 0.033329},  {-0.027100, 1.565232, 0.032854},
    {-0.074276, 1.600036, -0.020426}, {-0.060689, 1.729557, 0.088331},
    {-0.063261, 1.716184, 0.092347},  {-0.056232, 1.689505, 0.095554},
    {-0.037722, 1.709213, 0.103661},  {-0.087597, 1.765134, 0.040871},
    {-0.086676, 1.691069, 0.014929},  {-0.088864, 1.839016, -0.028622},
    {-0.089031, 1.814932, -0.060348}, {-0.088545, 1.733483, -0.058667},
    {0.072735, 1.734637, 0.071608},   {0.063556, 1.714604, 0.088408},
    {0.051214, 1.666278, 0.084822},   {0.072685, 1.656302, 0.024448},
    {0.061734, 1.632946, 0.017948},   {0.073168, 1.655623, 0.037398},
    {0.046085, 1.624822, 0.046941},   {-0.007102, 1.610065, 0.081549},
    {0.037529, 1.646486, 0.086911},   {-0.004455, 1.683577, 0.118305},
    {0.012807, 1.683578, 0.108218},   {-0.013967, 1.820161, -0.111264},
    {-0.087182, 1.834469, -0.046515}, {-0.056707, 1.704539, -0.084411},
    {-0.024757, 1.638858, -0.086548}, {-0.076573, 1.733837, 0.071767},
    {-0.051371, 1.636176, 0.073384},  {-0.024054, 1.630503, 0.102584},
};

TEST(BustShape, FollowsTheUscHead) {
  const Bust& b = Default();
  double s = 0;
  int n = 0;
  for (const auto& v : kUscSurface) {
    const Vector3d p(v[0] + 0.0041, v[1], v[2]);
    const double d = b.SignedDistance(p);
    EXPECT_LT(std::abs(d), 0.006) << p.transpose();
    s += d * d;
    ++n;
  }
  EXPECT_LT(std::sqrt(s / n), 0.0025);  // measured 1.6 mm
  // Ears: where the USC head's are (its ear vertices: rim, top, lobe), between the brows' and the
  // nose base's height, behind the jaw points 0/16, standing 1–2 cm out of the head.
  const double kUscEar[][3] = {{-0.113653, 1.714793, -0.022798}, {-0.114060, 1.727704, -0.028784},
                               {-0.106899, 1.747407, -0.023999}, {-0.090277, 1.678803, 0.000720},
                               {-0.099095, 1.680827, -0.007613}, {-0.110200, 1.699736, -0.020963},
                               {0.113247, 1.730874, -0.020261},  {0.104387, 1.755918, -0.007017},
                               {0.109653, 1.751616, -0.010159}};
  for (const auto& v : kUscEar) EXPECT_LT(std::abs(b.SignedDistance({v[0], v[1], v[2]})), 0.006);
  const std::vector<Vector3d> l = b.Landmarks();
  double ear_top = 0, ear_bottom = 9, ear_front = -9;
  for (double y = 1.60; y <= 1.85; y += 0.001)
    for (double z = -0.08; z <= 0.06; z += 0.001) {
      const Vector3d p(0.108, y, z);  // beside the cranium (half-width 0.101)
      if (b.SignedDistance(p) > 0) continue;
      ear_top = std::max(ear_top, y);
      ear_bottom = std::min(ear_bottom, y);
      ear_front = std::max(ear_front, z);
    }
  EXPECT_LT(ear_top, l[19].y() + 0.005);
  EXPECT_GT(ear_top, l[36].y());
  EXPECT_GT(ear_bottom, l[33].y() - 0.02);
  EXPECT_LT(ear_front, l[16].z() - 0.03);
  EXPECT_GT(b.SignedDistance({0.125, 1.72, -0.02}), 0);
}

TEST(BustScalp, RootsOnScalpAndUniform) {
  const Bust& b = Default();
  const double area = b.ScalpArea();
  EXPECT_GT(area, 0.04);
  EXPECT_LT(area, 0.12);
  const int n = 3000;
  const std::vector<ScalpPoint> roots = b.SampleScalp(n, 7);
  ASSERT_EQ(static_cast<int>(roots.size()), n);
  double y_min = 9, y_max = -9;
  const std::vector<Vector3d> l = b.Landmarks();
  const double brow_y = std::max(l[19].y(), l[24].y());
  double forehead_min = 9;
  for (const ScalpPoint& r : roots) {
    ASSERT_LT(std::abs(b.SignedDistance(r.position)), 1e-3);
    ASSERT_TRUE(b.OnScalp(r.position));
    EXPECT_NEAR(r.normal.norm(), 1, 1e-9);
    EXPECT_GT(r.normal.dot(r.position - b.HeadCenter()), 0);
    const Vector3d rel = r.position - b.HeadCenter();
    EXPECT_NEAR(r.azimuth, std::atan2(rel.x(), rel.z()), 1e-9);
    EXPECT_NEAR(r.elevation, std::atan2(rel.y(), std::hypot(rel.x(), rel.z())), 1e-9);
    if (std::abs(r.azimuth) < 0.3) {
      // A human forehead: the hairline 5–7 cm above the brows.
      EXPECT_GT(r.position.y(), brow_y + 0.05);
      forehead_min = std::min(forehead_min, r.position.y());
    }
    y_min = std::min(y_min, r.position.y());
    y_max = std::max(y_max, r.position.y());
  }
  EXPECT_LT(forehead_min, brow_y + 0.07);
  EXPECT_GT(y_max, 1.875);
  // The nape hairline at about the earlobes' height (USC ear lobe y ≈ 1.68).
  EXPECT_GT(y_min, 1.65);
  EXPECT_LT(y_min, 1.70);
  // Not on the face, nor on the ears.
  EXPECT_FALSE(b.OnScalp(l[30]));
  EXPECT_FALSE(b.OnScalp(l[27]));
  EXPECT_FALSE(b.OnScalp(Hit(b, {0.5, 1.725, -0.02}, {-1, 0, 0})));  // ear
  EXPECT_FALSE(b.OnScalp({0, 1.95, 0}));                             // off the surface
  EXPECT_TRUE(b.OnScalp(Hit(b, {0, 2.2, 0}, {0, -1, 0})));           // crown
  // Blue-noise spread: nearest-neighbour distances against the spacing sqrt(area / n).
  const double spacing = std::sqrt(area / n);
  std::vector<double> nn(n, 1e9);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double d = (roots[i].position - roots[j].position).norm();
      nn[i] = std::min(nn[i], d);
      nn[j] = std::min(nn[j], d);
    }
  const double mean = std::accumulate(nn.begin(), nn.end(), 0.0) / n;
  EXPECT_GT(*std::min_element(nn.begin(), nn.end()), 0.35 * spacing);  // uniform random: ≈ 0.01
  EXPECT_GT(mean, 0.75 * spacing);                                     // uniform random: 0.5
  EXPECT_LT(mean, 1.1 * spacing);
  // Uniform by area: the share of roots in front of the head centre equals the share of area.
  const TriangleMesh mesh = b.Mesh();
  double front_area = 0, scalp_area = 0;
  for (const auto& f : mesh.faces) {
    const Vector3d a = mesh.vertices[f[0]].cast<double>(), c1 = mesh.vertices[f[1]].cast<double>(),
                   c2 = mesh.vertices[f[2]].cast<double>();
    const Vector3d centroid = (a + c1 + c2) / 3;
    if (!b.OnScalp(centroid, 2e-3)) continue;
    const double t = 0.5 * (c1 - a).cross(c2 - a).norm();
    scalp_area += t;
    if (centroid.z() > b.HeadCenter().z()) front_area += t;
  }
  EXPECT_NEAR(scalp_area, area, 0.03 * area);
  int front = 0;
  for (const ScalpPoint& r : roots) front += r.position.z() > b.HeadCenter().z();
  EXPECT_NEAR(double(front) / n, front_area / scalp_area, 0.02);
  // Deterministic per seed.
  const auto again = b.SampleScalp(n, 7);
  const auto other = b.SampleScalp(n, 8);
  EXPECT_EQ(again[123].position, roots[123].position);
  EXPECT_NE(other[123].position, roots[123].position);
  EXPECT_TRUE(b.SampleScalp(0, 1).empty());
  EXPECT_THROW(b.SampleScalp(-1, 1), InvalidArgument);
}

TEST(BustPose, QueriesFollowThePose) {
  const Bust& b = Default();
  const Eigen::Isometry3d pose = Eigen::Translation3d(0.01, -0.02, 0.03) *
                                 Eigen::AngleAxisd(0.4, Vector3d(0.2, 1, 0.1).normalized());
  const Bust posed = b.Posed(pose);
  Rng rng(11);
  for (int i = 0; i < 300; ++i) {
    const Vector3d p = b.HeadCenter() + Vector3d(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.35, 0.2),
                                                 rng.Uniform(-0.2, 0.2));
    EXPECT_NEAR(posed.SignedDistance(pose * p), b.SignedDistance(p), 1e-9);
    if (std::abs(b.SignedDistance(p)) < 0.01) {
      EXPECT_LT((posed.Normal(pose * p) - pose.linear() * b.Normal(p)).norm(), 1e-9);
    }
    const Vector3d q = b.PushOutside(p, 0.003);
    EXPECT_LT((posed.PushOutside(pose * p, 0.003) - pose * q).norm(), 1e-9);
  }
  const Vector3d o(0.02, 1.7, 0.5), d(0, 0, -1);
  const auto t0 = b.RayCast(o, d, 1.0);
  const auto t1 = posed.RayCast(pose * o, pose.linear() * d, 1.0);
  ASSERT_TRUE(t0 && t1);
  EXPECT_NEAR(*t0, *t1, 1e-9);
  const auto l0 = b.Landmarks(), l1 = posed.Landmarks();
  for (int i = 0; i < 68; ++i) EXPECT_LT((pose * l0[i] - l1[i]).norm(), 1e-9);
  EXPECT_LT((posed.HeadCenter() - pose * b.HeadCenter()).norm(), 1e-12);
  const auto r0 = b.SampleScalp(100, 3), r1 = posed.SampleScalp(100, 3);
  for (int i = 0; i < 100; ++i) {
    EXPECT_LT((pose * r0[i].position - r1[i].position).norm(), 1e-9);
    EXPECT_LT((pose.linear() * r0[i].normal - r1[i].normal).norm(), 1e-9);
    EXPECT_EQ(r0[i].azimuth, r1[i].azimuth);
    EXPECT_TRUE(posed.OnScalp(r1[i].position));
  }
  const TriangleMesh m0 = b.Mesh(), m1 = posed.Mesh();
  ASSERT_EQ(m0.vertices.size(), m1.vertices.size());
  EXPECT_LT((pose.cast<float>() * m0.vertices[77] - m1.vertices[77]).norm(), 1e-5);
  // Composition: Posed(a).Posed(b) == Posed(b·a).
  const Eigen::Isometry3d second(Eigen::AngleAxisd(-0.2, Vector3d::UnitX()));
  const Vector3d p(0.03, 1.8, 0.05);
  EXPECT_NEAR(posed.Posed(second).SignedDistance(p), b.Posed(second * pose).SignedDistance(p),
              1e-12);
}

TEST(BustMesh, ClosedOrientedOnSurface) {
  const Bust& b = Default();
  const TriangleMesh m = b.Mesh();
  ASSERT_GT(m.faces.size(), 10000u);
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : m.faces)
    for (int s = 0; s < 3; ++s) ++directed[{f[s], f[(s + 1) % 3]}];
  int64_t bad = 0;
  for (const auto& [e, count] : directed) {
    // Each edge is used once in each direction: shared by exactly 2 faces, consistently oriented.
    if (count != 1 || directed.count({e.second, e.first}) != 1 ||
        directed.at({e.second, e.first}) != 1)
      ++bad;
  }
  EXPECT_EQ(bad, 0);
  const int64_t edges = directed.size() / 2;
  EXPECT_EQ(int64_t(m.vertices.size()) - edges + int64_t(m.faces.size()), 2);  // a sphere
  double max_d = 0;
  for (size_t i = 0; i < m.vertices.size(); i += 7)
    max_d = std::max(max_d, std::abs(b.SignedDistance(m.vertices[i].cast<double>())));
  EXPECT_LT(max_d, 1e-3);
  // Outward orientation: positive enclosed volume, and face normals agree with the field.
  double volume = 0;
  int agree = 0;
  for (const auto& f : m.faces) {
    const Vector3d a = m.vertices[f[0]].cast<double>(), c1 = m.vertices[f[1]].cast<double>(),
                   c2 = m.vertices[f[2]].cast<double>();
    volume += a.dot(c1.cross(c2)) / 6;
    const Vector3d n = (c1 - a).cross(c2 - a);
    agree += n.dot(b.Normal((a + c1 + c2) / 3)) > 0;
  }
  EXPECT_GT(volume, 0.01);  // m³: head ≈ 4.5 l, neck and shoulders more
  EXPECT_LT(volume, 0.05);
  EXPECT_GT(agree, 0.999 * m.faces.size());
}

// A file name of this process (ctest may run another build's copy of this test at the same time).
std::string TempPath(const std::string& name) {
  return (testing::TempDir().empty() ? std::string("/tmp/") : testing::TempDir()) +
         std::to_string(getpid()) + "_" + name;
}

TEST(BustObj, RoundTrip) {
  const Bust& b = Default();
  const std::string path = TempPath("hairgan_bust_roundtrip.obj");
  WriteMeshObj(path, b.Mesh());
  const Bust loaded = Bust::FromObj(path);
  EXPECT_EQ(loaded.Mesh().faces.size(), b.Mesh().faces.size());
  Rng rng(2);
  for (int i = 0; i < 500; ++i) {
    const Vector3d p = b.HeadCenter() + Vector3d(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.33, 0.14),
                                                 rng.Uniform(-0.14, 0.13));
    const double d = b.SignedDistance(p);
    // The procedural field is exact near its surface only and conservative (smaller) further out
    // (blends of analytic primitives); the loaded one is the exact distance to the mesh.
    const double e = loaded.SignedDistance(p);
    if (std::abs(d) < 0.003) {
      EXPECT_NEAR(e, d, 1e-3) << p.transpose();
    }
    if (std::abs(d) > 0.002) {
      EXPECT_EQ(e > 0, d > 0) << p.transpose() << " " << d;
    }
    if (d > 0) {
      EXPECT_GT(e, d - 1e-3) << p.transpose();
    }
  }
  // A point beside the neck whose sign the mesh distance once got wrong (uninitialised edge
  // pseudo-normals, so only after other tests had used the heap): both fields agree there.
  const Vector3d beside_neck(-0.155754, 1.527719, -0.046007);
  EXPECT_NEAR(loaded.SignedDistance(beside_neck), b.SignedDistance(beside_neck), 5e-4);
  const auto l0 = b.Landmarks(), l1 = loaded.Landmarks();
  for (int i = 0; i < 68; ++i) {
    EXPECT_LT((l0[i] - l1[i]).norm(), 2e-3) << i;
    EXPECT_LT(std::abs(loaded.SignedDistance(l1[i])), 1e-3) << i;
  }
  EXPECT_NEAR(loaded.ScalpArea(), b.ScalpArea(), 0.03 * b.ScalpArea());
  for (const ScalpPoint& r : loaded.SampleScalp(300, 1)) {
    EXPECT_TRUE(loaded.OnScalp(r.position));
    EXPECT_TRUE(b.OnScalp(r.position, 2e-3));
  }
  std::remove(path.c_str());
}

void ExpectFormatError(const std::string& text, const std::string& needle) {
  const std::string path = TempPath("hairgan_bust_bad.obj");
  {
    std::ofstream out(path);
    out << text;
  }
  try {
    Bust::FromObj(path);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(BustObj, MalformedRefused) {
  ExpectFormatError("v 0 0 0\nv 1 0 0\nv 0 1 zz\nf 1 2 3\n", "line 3");
  ExpectFormatError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: vertex index 4 out of range");
  ExpectFormatError("v 0 0 0\nv 1 0 0\nv 0 1 0\n# comment\nf 1 2\n", "line 5");
  ExpectFormatError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x/1\n", "line 4: bad vertex index");
  ExpectFormatError("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces");
  EXPECT_THROW(Bust::FromObj(TempPath("hairgan_no_such_file.obj")), IoError);
  // Polygons and negative indices are accepted.
  const std::string path = TempPath("hairgan_bust_quad.obj");
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4/1 -3/2 -2/3 -1/4\n";
  }
  const TriangleMesh quad = ReadMeshObj(path);
  EXPECT_EQ(quad.faces.size(), 2u);
  EXPECT_EQ(quad.faces[1], Eigen::Vector3i(0, 2, 3));
  std::remove(path.c_str());
}

TEST(BustOptions, Checked) {
  BustOptions o;
  EXPECT_NO_THROW(o.Check());
  o.cut_y = 1.6;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = BustOptions{};
  o.mesh_resolution = 0;
  EXPECT_THROW(Bust::Procedural(o), InvalidArgument);
  o = BustOptions{};
  o.cranium_width_scale = 0.8;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o.cranium_width_scale = 1.01;
  EXPECT_THROW(o.Check(), InvalidArgument);
  o = BustOptions{};
  o.cranium_shift_x = -0.03;
  EXPECT_NO_THROW(o.Check());
  o.cranium_shift_x = 0.031;
  EXPECT_THROW(o.Check(), InvalidArgument);
  EXPECT_THROW(BustDepthMap(Default(), 0), InvalidArgument);
}

TEST(BustProcedural, SharedAndConfigurable) {
  // The same options give the same shared shape (no rebuild); other options move the surface.
  const Bust a = Bust::Procedural();
  EXPECT_TRUE(a.SharesShapeWith(Default()));
  EXPECT_EQ(a.Mesh().faces.size(), Default().Mesh().faces.size());
  BustOptions o;
  o.head_top_y = 1.90;
  o.shoulder_half_width = 0.25;
  o.mesh_resolution = 0.008;
  const Bust b = Bust::Procedural(o);
  EXPECT_FALSE(b.SharesShapeWith(a));
  EXPECT_NEAR(b.SignedDistance({0, 1.90, -0.008}), 0, 1.5e-3);
  EXPECT_NEAR(Hit(b, {0.6, 1.45, -0.025}, {-1, 0, 0}).x(), 0.25, 0.006);
}

// The head's outermost x at height y on one side (side +1: the subject's left, −1: the right),
// over the depths z in [−0.1, 0.1] m; |x| is the half-width there.
double SideEdge(const Bust& bust, double y, double side) {
  double x = 0;
  for (double z = -0.1; z <= 0.1; z += 0.002)
    x = std::max(x, side * Hit(bust, {side * 0.5, y, z}, {-side, 0, 0}).x());
  return side * x;
}
double HalfWidth(const Bust& bust, double y, double side) { return side * SideEdge(bust, y, side); }

// Over 200 scalp roots, which must lie on the surface (within 0.5 mm): the largest error of the
// signed distance 3 mm out along the normal.
double WorstDistanceOutsideTheScalp(const Bust& b) {
  double worst = 0;
  for (const ScalpPoint& s : b.SampleScalp(200, 5)) {
    EXPECT_NEAR(b.SignedDistance(s.position), 0, 5e-4);
    worst = std::max(worst, std::abs(b.SignedDistance(s.position + 0.003 * s.normal) - 0.003));
  }
  return worst;
}

TEST(BustProcedural, NarrowerCraniumKeepsTheFace) {
  // cranium_width_scale narrows the cranium above the ears and nothing below them.
  BustOptions o;
  o.cranium_width_scale = 0.88;
  o.mesh_resolution = 0.008;
  const Bust b = Bust::Procedural(o);
  const Bust& a = Default();
  for (double y : {1.81, 1.83, 1.85}) {
    EXPECT_NEAR(HalfWidth(b, y, 1) / HalfWidth(a, y, 1), 0.88, 0.01) << "y = " << y;
    EXPECT_NEAR(HalfWidth(b, y, 1), HalfWidth(b, y, -1), 1e-3) << "y = " << y;  // symmetric
  }
  for (double y : {1.62, 1.68, 1.72, 1.75})  // jaw, cheeks, ears, eyes
    EXPECT_NEAR(HalfWidth(b, y, 1), HalfWidth(a, y, 1), 2e-3) << "y = " << y;
  // The landmarks used for alignment (jaw, nose, eyes, mouth) keep their place; the brows (weight
  // 0 in the alignment) move in by at most 3 mm.
  const std::vector<Vector3d> la = a.Landmarks(), lb = b.Landmarks();
  for (int i = 0; i < 68; ++i)
    EXPECT_LT((la[i] - lb[i]).norm(), i >= 17 && i <= 26 ? 3e-3 : 1e-3) << "landmark " << i;
  // Distances near the narrowed surface are distances (the top faces up, across the narrowing;
  // the temples face out, along it), and roots lie on the surface.
  EXPECT_NEAR(b.SignedDistance({0, 1.890, -0.008}), a.SignedDistance({0, 1.890, -0.008}), 1e-4);
  const double temple = HalfWidth(b, 1.83, 1);
  EXPECT_NEAR(b.SignedDistance({temple + 0.003, 1.83, -0.01}), 0.003, 3e-4);
  const double worst = WorstDistanceOutsideTheScalp(b);
  std::printf("narrowed cranium: distance 3 mm out off by at most %.2f mm\n", 1000 * worst);
  EXPECT_LT(worst, 4e-4);
  EXPECT_LT(b.ScalpArea(), a.ScalpArea());
  EXPECT_GT(b.ScalpArea(), 0.9 * a.ScalpArea());
}

TEST(BustProcedural, ShiftedCraniumKeepsTheFace) {
  // cranium_shift_x moves the cranium above the ears sideways, narrowed or not, and nothing below
  // the ears.
  BustOptions o;
  o.cranium_shift_x = 0.02;
  o.cranium_width_scale = 0.9;
  o.mesh_resolution = 0.008;
  const Bust b = Bust::Procedural(o);
  BustOptions narrow_only = o;
  narrow_only.cranium_shift_x = 0;
  const Bust n = Bust::Procedural(narrow_only);
  const Bust& a = Default();
  for (double y : {1.81, 1.83, 1.85})
    for (double side : {-1.0, 1.0})  // both edges move by the shift
      EXPECT_NEAR(SideEdge(b, y, side), SideEdge(n, y, side) + 0.02, 1.5e-3)
          << "y = " << y << ", side " << side;
  for (double y : {1.62, 1.68, 1.72, 1.75})  // jaw, cheeks, ears, eyes
    for (double side : {-1.0, 1.0})
      EXPECT_NEAR(SideEdge(b, y, side), SideEdge(a, y, side), 2e-3)
          << "y = " << y << ", side " << side;
  // The landmarks used for alignment keep their place; the brows move by at most 8 mm (a third of
  // the way into the blend).
  const std::vector<Vector3d> la = a.Landmarks(), lb = b.Landmarks();
  for (int i = 0; i < 68; ++i)
    EXPECT_LT((la[i] - lb[i]).norm(), i >= 17 && i <= 26 ? 8e-3 : 1e-3) << "landmark " << i;
  // Distances near the moved surface are distances, and roots lie on it.
  const double temple = SideEdge(b, 1.83, 1);
  EXPECT_NEAR(b.SignedDistance({temple + 0.003, 1.83, -0.01}), 0.003, 3e-4);
  EXPECT_NEAR(b.SignedDistance({0.02, 1.890, -0.008}), a.SignedDistance({0, 1.890, -0.008}), 3e-4);
  const double worst = WorstDistanceOutsideTheScalp(b);
  std::printf("shifted cranium: distance 3 mm out off by at most %.2f mm\n", 1000 * worst);
  EXPECT_LT(worst, 5e-4);
  EXPECT_FALSE(b.SharesShapeWith(n));
}

}  // namespace
}  // namespace hairgan
