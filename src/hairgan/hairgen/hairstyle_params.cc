#include "hairgan/hairgen/hairstyle_params.h"

#include <cmath>
#include <sstream>

#include "hairgan/core/errors.h"

namespace hairgan {

namespace {

const char* const kFamilyNames[kFamilyCount] = {"very_short_crop", "short_layered", "bob",
                                                "shoulder_length", "long_straight", "long_wavy",
                                                "loose_curls",     "tight_curls"};
const char* const kPartNames[3] = {"centre", "side", "none"};
const char* const kFrontNames[3] = {"natural", "fringe", "swept_back"};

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

const std::array<double, kFamilyCount>& FamilyMix() {
  // USC-HairSalon class counts (DESIGN.md §11): crop ← extra-short straight, layered ← short
  // straight, bob ← medium straight, shoulder ← long straight, long straight ← extra-long + longest
  // straight, long wavy ← long + extra-long curly, loose curls ← medium curly, tight curls ← short
  // curly.
  static const std::array<double, kFamilyCount> mix = {20, 110, 28, 29, 27 + 5, 27 + 23, 65, 19};
  return mix;
}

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
      return {0.01, 0.80};
    case Family::kTightCurls:
      return {0.01, 0.60};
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
  CheckRange(lift, 0, 1.2, "lift");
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
}

Family SampleFamily(Rng& rng) { return static_cast<Family>(Pick(FamilyMix(), rng)); }

HairstyleParams RandomHairstyleParams(Family family, Rng& rng) {
  HairstyleParams p;
  p.family = family;
  p.seed = rng.NextU64();
  // Part and front: side parts are the most common, no part mostly for crops and curls.
  const bool curly = family == Family::kLooseCurls || family == Family::kTightCurls;
  const bool cropped = family == Family::kVeryShortCrop;
  p.part =
      static_cast<Part>(Pick(std::array<double, 3>{0.3, 0.45, cropped || curly ? 0.5 : 0.25}, rng));
  p.front = static_cast<Front>(Pick(std::array<double, 3>{0.45, 0.3, cropped ? 0.4 : 0.2}, rng));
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
      p.length_top = rng.Uniform(0.55, 0.75);
      p.cut_y = rng.Uniform(1.30, 1.46);
      p.cut_u_shape = rng.Uniform(0, 0.06);
      p.length_nape = rng.Uniform(0.85, 1.0);
      p.length_side = rng.Uniform(0.35, 0.75);
      p.length_front = rng.Uniform(0.2, 0.6);
      p.fringe_length = rng.Uniform(0.06, 0.12);
      p.lift = rng.Uniform(0.1, 0.3);
      p.volume = rng.Uniform(0.012, 0.028);
      p.stiffness = rng.Uniform(0.03, 0.06);
      p.frizz = rng.Uniform(0.0002, 0.001);
      break;
    case Family::kLongWavy:
      p.length_top = rng.Uniform(0.45, 0.7);
      p.cut_y = rng.Uniform(1.28, 1.48);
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
  }
  return p;
}

HairstyleParams SampleHairstyleParams(Rng& rng) {
  const Family family = SampleFamily(rng);
  return RandomHairstyleParams(family, rng);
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
  p.Check();
  return p;
}

}  // namespace hairgan
