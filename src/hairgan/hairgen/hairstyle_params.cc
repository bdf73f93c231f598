#include "hairgan/hairgen/hairstyle_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hairgan/core/errors.h"

namespace hairgan {

namespace {

const char* const kFamilyNames[kFamilyCount] = {"very_short_crop",
                                                "short_layered",
                                                "bob",
                                                "shoulder_length",
                                                "long_straight",
                                                "long_wavy",
                                                "loose_curls",
                                                "tight_curls",
                                                "buzz_cut",
                                                "slicked_back",
                                                "side_swept",
                                                "ponytail",
                                                "bun",
                                                "updo",
                                                "afro"};
const char* const kPartNames[3] = {"centre", "side", "none"};
const char* const kFrontNames[3] = {"natural", "fringe", "swept_back"};
const char* const kTieNames[3] = {"none", "ponytail", "bun"};
const char* const kTuckNames[4] = {"none", "plus_x", "minus_x", "both"};

template <typename E, int N>
E ParseName(const std::string& name, const char* const (&names)[N], const char* what) {
  for (int i = 0; i < N; ++i)
    if (name == names[i]) return static_cast<E>(i);
  std::string valid;
  for (int i = 0; i < N; ++i) valid += std::string(i ? ", " : "") + names[i];
  throw InvalidArgument(std::string("unknown ") + what + " '" + name + "' (valid: " + valid + ")");
}

void CheckRange(double v, double lo, double hi, const char* field) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "hairstyle parameter " << field << " = " << v << " is outside [" << lo << ", " << hi
      << "]";
    throw InvalidArgument(s.str());
  }
}

// Picks index i with probability weights[i] / Σ weights.
template <size_t N>
int Pick(const std::array<double, N>& weights, Rng& rng) {
  double total = 0;
  for (double w : weights) total += w;
  double u = rng.Uniform() * total;
  for (size_t i = 0; i < N; ++i) {
    if (u < weights[i]) return static_cast<int>(i);
    u -= weights[i];
  }
  return static_cast<int>(N) - 1;
}

}  // namespace

std::string FamilyName(Family family) { return kFamilyNames[static_cast<int>(family)]; }
std::string PartName(Part part) { return kPartNames[static_cast<int>(part)]; }
std::string FrontName(Front front) { return kFrontNames[static_cast<int>(front)]; }
Family ParseFamily(const std::string& name) {
  return ParseName<Family>(name, kFamilyNames, "family");
}
Part ParsePart(const std::string& name) { return ParseName<Part>(name, kPartNames, "part"); }
Front ParseFront(const std::string& name) { return ParseName<Front>(name, kFrontNames, "front"); }
std::string TieName(Tie tie) { return kTieNames[static_cast<int>(tie)]; }
std::string TuckName(Tuck tuck) { return kTuckNames[static_cast<int>(tuck)]; }
Tie ParseTie(const std::string& name) { return ParseName<Tie>(name, kTieNames, "tie"); }
Tuck ParseTuck(const std::string& name) { return ParseName<Tuck>(name, kTuckNames, "tuck"); }

const std::array<double, kFamilyCount>& FamilyMix() {
  // USC-HairSalon class counts (DESIGN.md §11): crop ← extra-short straight, layered ← short
  // straight, bob ← medium straight, shoulder ← long straight, long straight ← extra-long + longest
  // straight, long wavy ← long + extra-long curly, loose curls ← medium curly, tight curls ← short
  // curly. Then the styles USC lacks, on the same scale (docs/hairgen.md, "Families and the mix"):
  // buzz 20, slicked back 15, side swept 25, ponytail 30, bun 18, updo 12, afro 20.
  static const std::array<double, kFamilyCount> mix = {20, 110, 28, 29, 27 + 5, 27 + 23, 65, 19,
                                                       20, 15,  25, 30, 18,     12,      20};
  return mix;
}

bool IsUscFamily(Family family) { return static_cast<int>(family) < 8; }

bool FamilyAllowsFringe(Family family) {
  return family != Family::kBuzzCut && family != Family::kSlickedBack && family != Family::kAfro;
}

void SampleOptions::Check() const { CheckRange(fringe_fraction, 0, 1, "fringe_fraction"); }

LengthRange FamilyLengthRange(Family family) {
  // Bounds of the random draws below plus clumping/curl/frizz slack; fringe strands may be short.
  switch (family) {
    case Family::kVeryShortCrop:
      return {0.005, 0.22};
    case Family::kShortLayered:
      return {0.01, 0.32};
    case Family::kBob:
      return {0.01, 0.50};
    case Family::kShoulderLength:
      return {0.01, 0.70};
    case Family::kLongStraight:
      return {0.01, 0.95};
    case Family::kLongWavy:
      return {0.01, 1.20};
    case Family::kLooseCurls:
      return {0.01, 0.90};
    case Family::kTightCurls:
      return {0.01, 0.60};
    case Family::kBuzzCut:
      return {0.002, 0.04};
    case Family::kSlickedBack:
      return {0.005, 0.40};
    case Family::kSideSwept:
      return {0.01, 0.55};
    case Family::kPonytail:
      return {0.01, 1.00};
    case Family::kBun:
    case Family::kUpdo:
      return {0.01, 0.90};
    case Family::kAfro:
      return {0.005, 0.75};
  }
  return {0, 0};
}

void HairstyleParams::Check() const {
  CheckRange(static_cast<int>(family), 0, kFamilyCount - 1, "family");
  CheckRange(strand_count, 1, 1e7, "strand_count");
  CheckRange(points_per_strand, 2, 10000, "points_per_strand");
  CheckRange(length_top, 1e-3, 1.2, "length_top");
  CheckRange(length_nape, 1e-3, 1.5, "length_nape");
  CheckRange(length_side, 1e-3, 1.5, "length_side");
  CheckRange(length_front, 1e-3, 1.5, "length_front");
  CheckRange(length_jitter, 0, 0.5, "length_jitter");
  if (cut_y != 0) CheckRange(cut_y, 1.0, 2.0, "cut_y");
  CheckRange(cut_front_drop, -0.1, 0.2, "cut_front_drop");
  CheckRange(cut_u_shape, 0, 0.15, "cut_u_shape");
  CheckRange(fringe_length, 0.02, 0.2, "fringe_length");
  CheckRange(fringe_width, 0.3, 1.4, "fringe_width");
  CheckRange(part_offset, -0.06, 0.06, "part_offset");
  CheckRange(lift, 0, 1.5, "lift");
  CheckRange(volume, 0, 0.08, "volume");
  CheckRange(gravity, 0, 3, "gravity");
  CheckRange(stiffness, 1e-3, 1, "stiffness");
  CheckRange(wave_amplitude, 0, 0.05, "wave_amplitude");
  CheckRange(wave_period, 0.01, 0.3, "wave_period");
  CheckRange(curl_radius, 0, 0.04, "curl_radius");
  CheckRange(curl_pitch, 0.005, 0.3, "curl_pitch");
  CheckRange(curl_start, 0, 0.5, "curl_start");
  CheckRange(clump_count, 0, 1e6, "clump_count");
  CheckRange(clump_strength, 0, 1, "clump_strength");
  CheckRange(clump_start, 0, 0.999, "clump_start");
  CheckRange(frizz, 0, 0.02, "frizz");
  CheckRange(sweep, -1, 1, "sweep");
  CheckRange(asymmetry, -0.5, 0.5, "asymmetry");
  CheckRange(static_cast<int>(tuck), 0, 3, "tuck");
  CheckRange(static_cast<int>(tie), 0, 2, "tie");
  CheckRange(tie_elevation, -0.45, 1.5, "tie_elevation");
  CheckRange(tie_radius, 0.004, 0.03, "tie_radius");
  CheckRange(tail_radius, 0.004, 0.06, "tail_radius");
  CheckRange(bun_radius, 0.015, 0.07, "bun_radius");
  CheckRange(bun_flatten, 0.3, 1, "bun_flatten");
  CheckRange(tendrils, 0, 0.6, "tendrils");
}

Family SampleFamily(Rng& rng) { return static_cast<Family>(Pick(FamilyMix(), rng)); }

namespace {

// Share of the mix's weight on families that may have a fringe.
double FringeEligibleShare() {
  double all = 0, eligible = 0;
  for (int f = 0; f < kFamilyCount; ++f) {
    all += FamilyMix()[f];
    if (FamilyAllowsFringe(static_cast<Family>(f))) eligible += FamilyMix()[f];
  }
  return eligible / all;
}

double Sign(double x) { return x >= 0 ? 1 : -1; }

}  // namespace

HairstyleParams RandomHairstyleParams(Family family, Rng& rng, const SampleOptions& options) {
  options.Check();
  HairstyleParams p;
  p.family = family;
  p.seed = rng.NextU64();
  // Part: side parts are the most common, no part mostly for crops and curls.
  const bool curly = family == Family::kLooseCurls || family == Family::kTightCurls;
  const bool cropped = family == Family::kVeryShortCrop;
  p.part =
      static_cast<Part>(Pick(std::array<double, 3>{0.3, 0.45, cropped || curly ? 0.5 : 0.25}, rng));
  // Front: a fringe with the configured share over the mix (a minority option); otherwise natural
  // or, less often, swept back.
  const bool fringe = FamilyAllowsFringe(family) &&
                      rng.Bernoulli(std::min(1.0, options.fringe_fraction / FringeEligibleShare()));
  const double swept_back = cropped ? 0.45 : family == Family::kShortLayered ? 0.3 : 0.15;
  p.front = fringe                      ? Front::kFringe
            : rng.Bernoulli(swept_back) ? Front::kSweptBack
                                        : Front::kNatural;
  p.part_offset =
      p.part == Part::kSide ? (rng.Bernoulli(0.5) ? 1 : -1) * rng.Uniform(0.02, 0.045) : 0;
  p.fringe_width = rng.Uniform(0.55, 1.0);
  p.length_jitter = rng.Uniform(0.04, 0.12);
  p.frizz = rng.Uniform(0.0003, 0.0015);
  p.clump_count = static_cast<int>(rng.Uniform(150, 500));
  p.clump_strength = rng.Uniform(0.25, 0.6);
  p.clump_start = rng.Uniform(0.3, 0.7);
  p.curl_start = rng.Uniform(0.02, 0.06);
  p.gravity = rng.Uniform(0.8, 1.2);
  // Volume from flat to big: a quarter of the styles lie flat, a fifth are big.
  const double volume_draw = rng.Uniform();
  const double volume_scale = volume_draw < 0.25 ? 0.4 : volume_draw > 0.8 ? 1.7 : 1.0;
  // Variation draws (used by the families that take them).
  const double u_tuck = rng.Uniform(), u_tuck_side = rng.Uniform();
  const double u_sweep = rng.Uniform(), sweep_amount = rng.Uniform(0.25, 0.6);
  const double u_asym = rng.Uniform(), asym_amount = rng.Uniform(-0.15, 0.15);
  switch (family) {
    case Family::kVeryShortCrop:
      p.length_top = rng.Uniform(0.08, 0.16);
      p.length_nape = rng.Uniform(0.3, 0.6);
      p.length_side = rng.Uniform(0.3, 0.6);
      p.fringe_length = rng.Uniform(0.03, 0.06);
      p.lift = rng.Uniform(0.1, 0.35);
      p.volume = rng.Uniform(0.006, 0.016);
      p.stiffness = rng.Uniform(0.08, 0.2);
      p.clump_strength = rng.Uniform(0.1, 0.35);
      break;
    case Family::kShortLayered:
      // Longer on top, short at the sides and the nape (ears half or fully shown): with sides at
      // 55–90 % of the top the cut read as a rounded bob.
      p.length_top = rng.Uniform(0.13, 0.21);
      p.length_nape = rng.Uniform(0.35, 0.7);
      p.length_side = rng.Uniform(0.35, 0.65);
      p.cut_y = rng.Bernoulli(0.3) ? rng.Uniform(1.62, 1.68) : 0;
      p.fringe_length = rng.Uniform(0.05, 0.1);
      p.lift = rng.Uniform(0.15, 0.45);
      p.volume = rng.Uniform(0.01, 0.028);
      p.stiffness = rng.Uniform(0.05, 0.12);
      break;
    case Family::kBob:
      p.length_top = rng.Uniform(0.30, 0.40);
      p.cut_y = rng.Uniform(1.53, 1.62);
      p.cut_front_drop = rng.Bernoulli(0.5) ? rng.Uniform(0.0, 0.05) : 0;
      p.fringe_length = rng.Uniform(0.06, 0.11);
      p.lift = rng.Uniform(0.15, 0.4);
      p.volume = rng.Uniform(0.012, 0.03);
      p.length_front = rng.Uniform(0.6, 1.0);
      p.stiffness = rng.Uniform(0.04, 0.09);
      break;
    case Family::kShoulderLength:
      p.length_top = rng.Uniform(0.42, 0.55);
      p.cut_y = rng.Uniform(1.40, 1.50);
      p.cut_u_shape = rng.Uniform(0, 0.04);
      p.length_front = rng.Uniform(0.5, 1.0);
      p.fringe_length = rng.Uniform(0.06, 0.12);
      p.length_side = rng.Uniform(0.6, 1.0);
      p.lift = rng.Uniform(0.1, 0.35);
      p.volume = rng.Uniform(0.012, 0.028);
      p.stiffness = rng.Uniform(0.03, 0.07);
      break;
    case Family::kLongStraight:
      // To the chest (cut 1.33–1.42 m) or the mid-back (1.24–1.33 m; the box ends at 1.22 m).
      p.length_top = rng.Uniform(0.55, 0.85);
      p.cut_y = rng.Uniform(1.24, 1.42);
      p.cut_u_shape = rng.Uniform(0, 0.06);
      p.length_nape = rng.Uniform(0.85, 1.0);
      p.length_side = rng.Uniform(0.45, 0.9);
      p.length_front = rng.Uniform(0.3, 0.8);
      p.fringe_length = rng.Uniform(0.06, 0.12);
      p.lift = rng.Uniform(0.1, 0.3);
      p.volume = rng.Uniform(0.01, 0.026);
      p.stiffness = rng.Uniform(0.03, 0.06);
      p.frizz = rng.Uniform(0.0002, 0.001);
      break;
    case Family::kLongWavy:
      p.length_top = rng.Uniform(0.45, 0.8);
      p.cut_y = rng.Uniform(1.26, 1.48);
      p.cut_u_shape = rng.Uniform(0, 0.05);
      p.length_side = rng.Uniform(0.45, 0.9);
      p.length_front = rng.Uniform(0.3, 0.8);
      p.fringe_length = rng.Uniform(0.06, 0.12);
      p.lift = rng.Uniform(0.15, 0.4);
      p.volume = rng.Uniform(0.015, 0.035);
      p.stiffness = rng.Uniform(0.03, 0.07);
      p.wave_amplitude = rng.Uniform(0.006, 0.018);
      p.wave_period = rng.Uniform(0.05, 0.10);
      p.curl_start = rng.Uniform(0.06, 0.14);
      p.clump_strength = rng.Uniform(0.4, 0.7);
      break;
    case Family::kLooseCurls:
      p.length_top = rng.Uniform(0.22, 0.38);
      p.cut_y = rng.Bernoulli(0.6) ? rng.Uniform(1.45, 1.58) : 0;
      p.length_nape = rng.Uniform(0.7, 1.0);
      p.fringe_length = rng.Uniform(0.05, 0.1);
      p.lift = rng.Uniform(0.2, 0.45);
      p.volume = rng.Uniform(0.02, 0.04);
      p.stiffness = rng.Uniform(0.04, 0.08);
      p.curl_radius = rng.Uniform(0.006, 0.012);
      p.curl_pitch = rng.Uniform(0.04, 0.08);
      p.curl_start = rng.Uniform(0.03, 0.08);
      p.clump_strength = rng.Uniform(0.5, 0.8);
      p.clump_count = static_cast<int>(rng.Uniform(250, 600));
      p.frizz = rng.Uniform(0.0008, 0.002);
      break;
    case Family::kTightCurls:
      p.length_top = rng.Uniform(0.17, 0.23);
      p.length_nape = rng.Uniform(0.7, 1.0);
      p.length_side = rng.Uniform(0.8, 1.0);
      p.fringe_length = rng.Uniform(0.04, 0.07);
      p.lift = rng.Uniform(0.2, 0.45);
      p.volume = rng.Uniform(0.015, 0.03);
      p.stiffness = rng.Uniform(0.03, 0.06);
      p.curl_radius = rng.Uniform(0.0035, 0.005);
      p.curl_pitch = rng.Uniform(0.022, 0.032);
      p.curl_start = rng.Uniform(0.005, 0.02);
      p.clump_strength = rng.Uniform(0.5, 0.8);
      p.clump_count = static_cast<int>(rng.Uniform(400, 900));
      p.frizz = rng.Uniform(0.001, 0.003);
      break;
    case Family::kBuzzCut:
      // Clipper length all over, combed radially from the whorl, lying on the scalp.
      p.part = Part::kNone;
      p.part_offset = 0;
      p.front = Front::kNatural;
      p.length_top = rng.Uniform(0.006, 0.02);
      p.length_nape = rng.Uniform(0.5, 1.0);
      p.length_side = rng.Uniform(0.5, 1.0);
      p.lift = rng.Uniform(0.03, 0.12);
      p.volume = 0;
      p.stiffness = rng.Uniform(0.02, 0.05);
      p.clump_strength = rng.Uniform(0.0, 0.1);
      p.frizz = rng.Uniform(0.0001, 0.0004);
      break;
    case Family::kSlickedBack:
      // Everything combed back over the top; sleek (strong clumps, little frizz).
      p.part = rng.Bernoulli(0.6) ? Part::kNone : Part::kSide;
      if (p.part == Part::kNone) p.part_offset = 0;
      if (p.part_offset == 0 && p.part == Part::kSide) p.part_offset = 0.03;
      p.front = Front::kSweptBack;
      p.tuck = Tuck::kBoth;  // the sides go back above and behind the ears
      p.length_top = rng.Uniform(0.12, 0.24);
      p.length_nape = rng.Uniform(0.5, 0.9);
      p.length_side = rng.Uniform(0.45, 0.8);
      p.length_front = rng.Uniform(0.9, 1.2);
      p.lift = rng.Uniform(0.05, 0.2);
      p.volume = rng.Uniform(0.003, 0.012);
      p.stiffness = rng.Uniform(0.05, 0.1);
      p.clump_strength = rng.Uniform(0.5, 0.8);
      p.frizz = rng.Uniform(0.0001, 0.0005);
      break;
    case Family::kSideSwept:
      // A deep side part; the top swept across the forehead to the other side, which is longer.
      p.part = Part::kSide;
      p.part_offset = (rng.Bernoulli(0.5) ? 1 : -1) * rng.Uniform(0.04, 0.055);
      if (p.front == Front::kSweptBack) p.front = Front::kNatural;
      p.length_top = rng.Uniform(0.16, 0.32);
      p.length_nape = rng.Uniform(0.6, 1.0);
      p.length_side = rng.Uniform(0.5, 1.0);
      p.length_front = rng.Uniform(0.7, 1.1);
      p.cut_y = rng.Bernoulli(0.4) ? rng.Uniform(1.52, 1.62) : 0;
      p.fringe_length = rng.Uniform(0.06, 0.12);
      p.lift = rng.Uniform(0.1, 0.3);
      p.volume = rng.Uniform(0.006, 0.02);
      p.stiffness = rng.Uniform(0.04, 0.09);
      p.sweep = -Sign(p.part_offset) * rng.Uniform(0.5, 1.0);
      p.asymmetry = Sign(p.sweep) * rng.Uniform(0.15, 0.4);
      break;
    case Family::kPonytail:
      p.tie = Tie::kPonytail;
      p.length_top = rng.Uniform(0.35, 0.7);
      p.length_nape = rng.Uniform(0.9, 1.0);
      p.length_side = rng.Uniform(0.9, 1.0);
      p.length_front = rng.Uniform(0.9, 1.0);
      p.tie_elevation = rng.Uniform(-0.3, 1.1);  // low at the nape to high on the crown
      p.tie_radius = rng.Uniform(0.007, 0.013);
      p.tail_radius = rng.Uniform(0.012, 0.03);
      p.tendrils = rng.Bernoulli(0.5) ? 0 : rng.Uniform(0.03, 0.15);
      p.fringe_length = rng.Uniform(0.06, 0.12);
      p.lift = rng.Uniform(0.0, 0.1);
      p.volume = rng.Uniform(0.002, 0.01);
      p.stiffness = rng.Uniform(0.04, 0.08);
      if (rng.Bernoulli(0.3)) {
        p.wave_amplitude = rng.Uniform(0.004, 0.012);
        p.wave_period = rng.Uniform(0.05, 0.1);
      } else if (rng.Bernoulli(0.2)) {
        p.curl_radius = rng.Uniform(0.005, 0.01);
        p.curl_pitch = rng.Uniform(0.04, 0.07);
      }
      break;
    case Family::kBun:
    case Family::kUpdo:
      p.tie = Tie::kBun;
      p.length_top = rng.Uniform(0.3, 0.6);
      p.length_nape = rng.Uniform(0.9, 1.0);
      p.length_side = rng.Uniform(0.9, 1.0);
      p.length_front = rng.Uniform(0.9, 1.0);
      p.tie_radius = rng.Uniform(0.008, 0.014);
      p.fringe_length = rng.Uniform(0.06, 0.12);
      p.lift = rng.Uniform(0.0, 0.1);
      p.stiffness = rng.Uniform(0.04, 0.08);
      if (family == Family::kBun) {
        // A high bun or top knot.
        p.tie_elevation = rng.Uniform(0.7, 1.4);
        p.bun_radius = rng.Uniform(0.03, 0.05);
        p.bun_flatten = rng.Uniform(0.7, 1.0);
        p.tendrils = rng.Bernoulli(0.6) ? 0 : rng.Uniform(0.03, 0.12);
        p.volume = rng.Uniform(0.002, 0.01);
      } else {
        // A low chignon, softly lifted on top, loose strands framing the face.
        p.tie_elevation = rng.Uniform(-0.35, 0.15);
        p.bun_radius = rng.Uniform(0.03, 0.045);
        p.bun_flatten = rng.Uniform(0.4, 0.7);
        p.tendrils = rng.Uniform(0.08, 0.25);
        p.volume = rng.Uniform(0.008, 0.025);
        if (rng.Bernoulli(0.5)) {
          p.wave_amplitude = rng.Uniform(0.004, 0.01);
          p.wave_period = rng.Uniform(0.05, 0.1);
        }
      }
      break;
    case Family::kAfro:
      // Coils standing out from the scalp: a rounded volume, shortest on the crown (the box ends
      // 6 cm above the head), widest at the sides.
      p.part = rng.Bernoulli(0.85) ? Part::kNone : Part::kCentre;
      p.part_offset = 0;
      p.front = Front::kNatural;
      p.length_top = rng.Uniform(0.2, 0.3);
      p.length_nape = rng.Uniform(1.0, 1.3);
      p.length_side = rng.Uniform(1.0, 1.5);
      p.length_front = rng.Uniform(0.5, 0.8);
      p.lift = rng.Uniform(1.1, 1.45);
      p.gravity = rng.Uniform(0.1, 0.35);
      p.stiffness = rng.Uniform(0.3, 0.8);
      p.volume = rng.Uniform(0.045, 0.065);  // how far the coils stand out (the box allows 6 cm)
      p.curl_radius = rng.Uniform(0.003, 0.005);
      p.curl_pitch = rng.Uniform(0.008, 0.014);
      p.curl_start = rng.Uniform(0.0, 0.01);
      p.clump_strength = rng.Uniform(0.3, 0.6);
      p.clump_count = static_cast<int>(rng.Uniform(800, 1500));
      p.frizz = rng.Uniform(0.002, 0.004);
      break;
  }
  p.volume = std::min(0.08, p.volume * volume_scale);
  // Variations of the free-falling medium and long families: front hair tucked behind one or both
  // ears (a quarter), the top swept sideways towards the heavier side of a side part, a little
  // length asymmetry.
  const bool medium_or_long = family == Family::kBob || family == Family::kShoulderLength ||
                              family == Family::kLongStraight || family == Family::kLongWavy ||
                              family == Family::kSideSwept || family == Family::kLooseCurls;
  if (medium_or_long && u_tuck < 0.25)
    p.tuck = u_tuck_side < 0.35 ? Tuck::kPlusX : u_tuck_side < 0.7 ? Tuck::kMinusX : Tuck::kBoth;
  if (p.tie == Tie::kNone && p.part == Part::kSide && p.sweep == 0 && u_sweep < 0.25 &&
      family != Family::kBuzzCut && family != Family::kAfro)
    p.sweep = -Sign(p.part_offset) * sweep_amount;
  if (p.tie == Tie::kNone && p.asymmetry == 0 && u_asym < 0.15 && family != Family::kBuzzCut &&
      family != Family::kAfro)
    p.asymmetry = asym_amount;
  return p;
}

HairstyleParams SampleHairstyleParams(Rng& rng, const SampleOptions& options) {
  const Family family = SampleFamily(rng);
  return RandomHairstyleParams(family, rng, options);
}

nlohmann::json ToJson(const HairstyleParams& p) {
  nlohmann::json j;
  j["family"] = FamilyName(p.family);
  j["part"] = PartName(p.part);
  j["front"] = FrontName(p.front);
  j["seed"] = p.seed;
  j["strand_count"] = p.strand_count;
  j["points_per_strand"] = p.points_per_strand;
  j["length_top"] = p.length_top;
  j["length_nape"] = p.length_nape;
  j["length_side"] = p.length_side;
  j["length_front"] = p.length_front;
  j["length_jitter"] = p.length_jitter;
  j["cut_y"] = p.cut_y;
  j["cut_front_drop"] = p.cut_front_drop;
  j["cut_u_shape"] = p.cut_u_shape;
  j["fringe_length"] = p.fringe_length;
  j["fringe_width"] = p.fringe_width;
  j["part_offset"] = p.part_offset;
  j["lift"] = p.lift;
  j["volume"] = p.volume;
  j["gravity"] = p.gravity;
  j["stiffness"] = p.stiffness;
  j["wave_amplitude"] = p.wave_amplitude;
  j["wave_period"] = p.wave_period;
  j["curl_radius"] = p.curl_radius;
  j["curl_pitch"] = p.curl_pitch;
  j["curl_start"] = p.curl_start;
  j["clump_count"] = p.clump_count;
  j["clump_strength"] = p.clump_strength;
  j["clump_start"] = p.clump_start;
  j["frizz"] = p.frizz;
  j["sweep"] = p.sweep;
  j["asymmetry"] = p.asymmetry;
  j["tuck"] = TuckName(p.tuck);
  j["tie"] = TieName(p.tie);
  j["tie_elevation"] = p.tie_elevation;
  j["tie_radius"] = p.tie_radius;
  j["tail_radius"] = p.tail_radius;
  j["bun_radius"] = p.bun_radius;
  j["bun_flatten"] = p.bun_flatten;
  j["tendrils"] = p.tendrils;
  return j;
}

HairstyleParams HairstyleParamsFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw InvalidArgument("hairstyle parameters: expected a JSON object");
  auto get = [&](const char* key) -> const nlohmann::json& {
    auto it = j.find(key);
    if (it == j.end())
      throw InvalidArgument(std::string("hairstyle parameters: missing field '") + key + "'");
    return *it;
  };
  auto num = [&](const char* key) {
    const nlohmann::json& v = get(key);
    if (!v.is_number())
      throw InvalidArgument(std::string("hairstyle parameters: field '") + key +
                            "' is not a number");
    return v.get<double>();
  };
  auto str = [&](const char* key) {
    const nlohmann::json& v = get(key);
    if (!v.is_string())
      throw InvalidArgument(std::string("hairstyle parameters: field '") + key +
                            "' is not a string");
    return v.get<std::string>();
  };
  HairstyleParams p;
  p.family = ParseFamily(str("family"));
  p.part = ParsePart(str("part"));
  p.front = ParseFront(str("front"));
  const nlohmann::json& seed = get("seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<int64_t>() >= 0))
    throw InvalidArgument("hairstyle parameters: field 'seed' is not a non-negative integer");
  p.seed = seed.get<uint64_t>();
  p.strand_count = static_cast<int>(num("strand_count"));
  p.points_per_strand = static_cast<int>(num("points_per_strand"));
  p.length_top = num("length_top");
  p.length_nape = num("length_nape");
  p.length_side = num("length_side");
  p.length_front = num("length_front");
  p.length_jitter = num("length_jitter");
  p.cut_y = num("cut_y");
  p.cut_front_drop = num("cut_front_drop");
  p.cut_u_shape = num("cut_u_shape");
  p.fringe_length = num("fringe_length");
  p.fringe_width = num("fringe_width");
  p.part_offset = num("part_offset");
  p.lift = num("lift");
  p.volume = num("volume");
  p.gravity = num("gravity");
  p.stiffness = num("stiffness");
  p.wave_amplitude = num("wave_amplitude");
  p.wave_period = num("wave_period");
  p.curl_radius = num("curl_radius");
  p.curl_pitch = num("curl_pitch");
  p.curl_start = num("curl_start");
  p.clump_count = static_cast<int>(num("clump_count"));
  p.clump_strength = num("clump_strength");
  p.clump_start = num("clump_start");
  p.frizz = num("frizz");
  // Variations: optional (a manifest written before they existed has none; defaults then).
  auto optional_num = [&](const char* key, double fallback) {
    return j.contains(key) ? num(key) : fallback;
  };
  p.sweep = optional_num("sweep", p.sweep);
  p.asymmetry = optional_num("asymmetry", p.asymmetry);
  if (j.contains("tuck")) p.tuck = ParseTuck(str("tuck"));
  if (j.contains("tie")) p.tie = ParseTie(str("tie"));
  p.tie_elevation = optional_num("tie_elevation", p.tie_elevation);
  p.tie_radius = optional_num("tie_radius", p.tie_radius);
  p.tail_radius = optional_num("tail_radius", p.tail_radius);
  p.bun_radius = optional_num("bun_radius", p.bun_radius);
  p.bun_flatten = optional_num("bun_flatten", p.bun_flatten);
  p.tendrils = optional_num("tendrils", p.tendrils);
  p.Check();
  return p;
}

}  // namespace hairgan
