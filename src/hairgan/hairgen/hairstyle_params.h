// Parameters of a procedural hairstyle: family, part, front, and the per-family randomised shape
// parameters (DESIGN.md §11 gives the statistics the families are calibrated against).
//
// All lengths are in metres, heights are model-space y (metres, y up), angles in radians. A
// HairstyleParams fully determines a hair model together with the bust: GenerateHairstyle
// (generate_hairstyle.h) is deterministic for given params. Params serialise to JSON (ToJson /
// HairstyleParamsFromJson) so a manifest can reproduce every hairstyle.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "hairgan/core/random.h"

namespace hairgan {

// Hairstyle families. The first eight map onto one or two classes of the USC-HairSalon table in
// DESIGN.md §11 (noted after each); the others are styles that portraits show and the USC database
// lacks (FamilyMix gives their weights and docs/hairgen.md why).
enum class Family {
  kVeryShortCrop = 0,  // extra-short straight (20 of the USC styles)
  kShortLayered,       // short straight (110): shorter at nape and sides, tips near the ears
  kBob,                // medium straight (28): cut at chin height, optionally A-line
  kShoulderLength,     // long straight (29): cut at the shoulders
  kLongStraight,       // extra-long + longest straight (27 + 5): to the chest or the mid-back
  kLongWavy,           // long + extra-long curly (27 + 23): long, planar waves
  kLooseCurls,         // medium curly (65): helical curls of 6–12 mm radius
  kTightCurls,         // short curly (19): tight helical curls of 3.5–5 mm radius, big volume
  kBuzzCut,            // 0.5–2 cm all over, lying flat on the scalp
  kSlickedBack,        // everything combed back over the top, flat and sleek, tips at the nape
  kSideSwept,          // deep side part, the top swept across the forehead, one side longer
  kPonytail,           // gathered to a tie at the back (nape to crown), hanging from it
  kBun,                // gathered to a tie high on the back or the top, coiled in a bun there
  kUpdo,               // gathered low at the back into a flat chignon, loose face-framing tendrils
  kAfro,               // coily hair standing out from the scalp in a rounded volume
};
constexpr int kFamilyCount = 15;

// Where the hair parts on top of the head.
enum class Part { kCentre = 0, kSide, kNone };
// What the front hair does.
enum class Front {
  kNatural = 0,  // combed away from the part and down the sides, framing the face
  kFringe,       // bangs: front hair combed forward, hanging over the forehead, above the eyes
  kSweptBack,    // front hair combed back over the top, lifted
};
// What a tie does with the gathered hair (families kPonytail, kBun, kUpdo set it).
enum class Tie {
  kNone = 0,  // no tie: every strand grows freely from its root
  kPonytail,  // strands run over the scalp to the tie point, then hang from it in one bundle
  kBun,       // strands run over the scalp to the tie point, then coil around a bun on it
};
// Which side's front hair is tucked behind the ear (+x is the person's left).
enum class Tuck { kNone = 0, kPlusX, kMinusX, kBoth };

std::string FamilyName(Family family);  // "very_short_crop", "short_layered", "bob", ...
std::string PartName(Part part);        // "centre", "side", "none"
std::string FrontName(Front front);     // "natural", "fringe", "swept_back"
std::string TieName(Tie tie);           // "none", "ponytail", "bun"
std::string TuckName(Tuck tuck);        // "none", "plus_x", "minus_x", "both"
// Inverse of the above; throw InvalidArgument naming the value and listing the valid names.
Family ParseFamily(const std::string& name);
Part ParsePart(const std::string& name);
Front ParseFront(const std::string& name);
Tie ParseTie(const std::string& name);
Tuck ParseTuck(const std::string& name);

// Relative sampling weights of the families, indexed by static_cast<int>(Family): the USC-HairSalon
// class counts (DESIGN.md §11) for the first eight (they sum to 353), then the new families'
// weights on the same scale (they sum to 140; docs/hairgen.md gives the reasons). Total 493.
const std::array<double, kFamilyCount>& FamilyMix();
// True for the eight families that stand for USC-HairSalon classes (UscClassStatistics).
bool IsUscFamily(Family family);
// True when the family may have a fringe (not buzz cuts, slicked-back hair and afros).
bool FamilyAllowsFringe(Family family);

// Default share of sampled hairstyles with a fringe (Front::kFringe): a minority option, as in
// portraits (most foreheads are bare).
constexpr double kDefaultFringeFraction = 0.15;

// Options of the random parameter draws.
struct SampleOptions {
  // Share of SampleHairstyleParams draws with a fringe, in [0, 1]. RandomHairstyleParams gives a
  // family that allows one a fringe with probability min(1, fringe_fraction / s), s = the mix's
  // share of such families, so that the share over the mix is fringe_fraction.
  double fringe_fraction = kDefaultFringeFraction;
  void Check() const;  // throws InvalidArgument
};

// Polyline length range [min, max] in metres that every non-empty strand of a family lies in
// (whatever the random parameters), used by tests and as a sanity bound.
struct LengthRange {
  double min = 0, max = 0;
};
LengthRange FamilyLengthRange(Family family);

struct HairstyleParams {
  Family family = Family::kShortLayered;
  Part part = Part::kSide;
  Front front = Front::kNatural;

  // --- Sampling ---
  uint64_t seed = 1;            // seeds roots, per-strand noise and clumps
  int strand_count = 10000;     // roots sampled on the scalp, ≥ 1
  int points_per_strand = 100;  // points of every strand (root first, tip last), ≥ 2

  // --- Length over the scalp ---
  double length_top = 0.15;   // m, arc length of the centre line at the crown, (0, 1.2]
  double length_nape = 1.0;   // fraction of length_top at the nape (lowest roots), (0, 1.5]
  double length_side = 1.0;   // fraction of length_top over the ears (|azimuth| ≈ π/2), (0, 1.5]
  double length_front = 1.0;  // fraction of length_top at the front hairline (face-framing
                              // layers when < 1), (0, 1.5]
  double length_jitter = 0.08;  // relative per-strand random length variation (1σ), [0, 0.5]
  double cut_y = 0;             // m, tips end where the hair crosses this height (0: no cut line)
  double cut_front_drop =
      0;  // m, the cut line is this much lower at the front (A-line), [−0.1, 0.2]
  double cut_u_shape = 0;       // m, the cut line is this much lower at the centre back, [0, 0.15]
  double fringe_length = 0.07;  // m, length of the bangs (Front::kFringe), [0.02, 0.2]
  double fringe_width = 0.8;    // rad, half-width in azimuth of the fringe zone, [0.3, 1.4]

  // --- Shape and dynamics ---
  double part_offset = 0.025;  // m, x of a side part (sign: side), |·| ≤ 0.06; 0 for a centre part
  double lift = 0.25;          // rad, angle of the root direction above the scalp, [0, 1.5]
  double volume = 0.02;        // m, extra distance from the head of the top layers, [0, 0.08]
  double gravity = 1.0;        // gravity scale (1 = normal), [0, 3]
  double stiffness = 0.06;     // m, bending length: the strand turns towards gravity over about
                               // stiffness / gravity metres, (0, 1]
  double wave_amplitude = 0;  // m, amplitude of planar waves, [0, 0.05]
  double wave_period = 0.06;  // m, period of the waves along the strand, [0.01, 0.3]
  double curl_radius = 0;     // m, radius of helical curls around the centre line, [0, 0.04]
  double curl_pitch = 0.03;   // m, rise of the helix per turn along the centre line, [0.005, 0.3]
  double curl_start =
      0.03;               // m, arc length from the root where waves/curls reach full size, [0, 0.5]
  int clump_count = 300;  // clump guide strands, [0, 1e6] (at most strand_count are used)
  double clump_strength = 0.5;  // share of the way a tip moves to its clump guide, [0, 1]
  double clump_start = 0.5;     // fraction of the strand where clumping starts, [0, 1)
  double frizz = 0.001;  // m, amplitude of small smooth noise (grows towards the tip), [0, 0.02]

  // --- Variations (fields added by hairgen v2; HairstyleParamsFromJson reads a manifest without
  // them with these defaults) ---
  double sweep = 0;      // sideways combing of the top towards +x (> 0) or −x (< 0), [−1, 1]
  double asymmetry = 0;  // length factor 1 + a on the +x side, 1 − a on the −x side, [−0.5, 0.5]
  Tuck tuck = Tuck::kNone;  // front hair on this side goes behind the ear, which shows
  Tie tie = Tie::kNone;
  double tie_elevation = 0.5;  // rad, the tie point's elevation at the back of the head (0: the
                               // height of the head centre, π/2: the top), [−0.45, 1.5]
  double tie_radius = 0.01;    // m, radius of the bundle at the tie, [0.004, 0.03]
  double tail_radius = 0.02;   // m, radius the ponytail widens to below the tie, [0.004, 0.06]
  double bun_radius = 0.035;   // m, radius of the bun (Tie::kBun), [0.015, 0.07]
  double bun_flatten = 1;  // bun height along its axis / bun_radius (< 1: flat chignon), [0.3, 1]
  double tendrils = 0;  // share of the front hairline's side strands a tie leaves loose, [0, 0.6]

  void Check() const;  // throws InvalidArgument naming the field and value
};

// Random parameters of one family; part, front and the variations are drawn too (the caller may
// override them). Deterministic for the rng state. The seed field is drawn from rng as well.
HairstyleParams RandomHairstyleParams(Family family, Rng& rng, const SampleOptions& options = {});
// Draws the family with the mix of FamilyMix(), then RandomHairstyleParams.
HairstyleParams SampleHairstyleParams(Rng& rng, const SampleOptions& options = {});
// Draws a family with the mix of FamilyMix().
Family SampleFamily(Rng& rng);

// JSON with every field (enums as names). Round-trips exactly (doubles printed to full precision).
nlohmann::json ToJson(const HairstyleParams& params);
// Throws InvalidArgument naming the missing or bad field; checks the result. The variation fields
// (sweep … tendrils) may be missing (manifests written before they existed): they take their
// defaults (no sweep, asymmetry, tuck or tie).
HairstyleParams HairstyleParamsFromJson(const nlohmann::json& json);

}  // namespace hairgan
