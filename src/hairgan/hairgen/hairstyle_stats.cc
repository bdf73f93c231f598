#include "hairgan/hairgen/hairstyle_stats.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hairgan/core/errors.h"

namespace hairgan {

namespace {
double Percentile(std::vector<double>& values, double q) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1,
                            static_cast<size_t>(std::ceil(q * values.size())) - (q > 0 ? 1 : 0));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}
StrandStatistics Row(double l10, double l50, double l90, double y10, double y50, double y90,
                     double x90) {
  StrandStatistics s;
  s.length_cm[0] = l10, s.length_cm[1] = l50, s.length_cm[2] = l90;
  s.tip_y[0] = y10, s.tip_y[1] = y50, s.tip_y[2] = y90;
  s.abs_x_p90_cm = x90;
  return s;
}
}  // namespace

StrandStatistics ComputeStrandStatistics(const HairModel& model) {
  std::vector<double> lengths, tips, abs_x;
  for (const Strand& strand : model.strands) {
    for (const Eigen::Vector3f& q : strand) abs_x.push_back(std::abs(q.x()));
    if (strand.size() < 2) continue;
    lengths.push_back(100 * StrandLength(strand));
    tips.push_back(strand.back().y());
  }
  StrandStatistics s;
  const double qs[3] = {0.1, 0.5, 0.9};
  for (int i = 0; i < 3; ++i) {
    s.length_cm[i] = Percentile(lengths, qs[i]);
    s.tip_y[i] = Percentile(tips, qs[i]);
  }
  s.abs_x_p90_cm = 100 * Percentile(abs_x, 0.9);
  return s;
}

StrandStatistics UscClassStatistics(Family family) {
  switch (family) {
    case Family::kVeryShortCrop:
      return Row(5, 10, 16, 1.62, 1.74, 1.86, 10);
    case Family::kShortLayered:
      return Row(9, 14, 20, 1.60, 1.65, 1.74, 11);
    case Family::kBob:
      return Row(11, 22, 40, 1.43, 1.58, 1.74, 12);
    case Family::kShoulderLength:
      return Row(9, 35, 54, 1.31, 1.48, 1.76, 14);
    case Family::kLongStraight:
      return Row(10, 26, 58, 1.24, 1.58, 1.73, 13);
    case Family::kLongWavy:  // mean of long curly and extra-long curly
      return Row(11, 32.5, 56.5, 1.295, 1.515, 1.735, 15.5);
    case Family::kLooseCurls:
      return Row(9, 21, 39, 1.45, 1.61, 1.75, 13);
    case Family::kTightCurls:
      return Row(9, 15, 18, 1.60, 1.65, 1.73, 12);
    default:
      break;
  }
  throw InvalidArgument("family " + FamilyName(family) + " has no USC-HairSalon class");
}

StrandStatistics FamilyTargetStatistics(Family family) {
  if (IsUscFamily(family)) return UscClassStatistics(family);
  switch (family) {
    case Family::kBuzzCut:  // clipper length; tips on the scalp from the nape to the crown
      return Row(0.5, 1.2, 2.2, 1.70, 1.80, 1.88, 9);
    case Family::kSlickedBack:  // combed back; tips at the back of the head and the nape
      return Row(7, 14, 24, 1.62, 1.72, 1.82, 10);
    case Family::kSideSwept:  // short to chin length
      return Row(8, 20, 36, 1.50, 1.62, 1.76, 12);
    case Family::kPonytail:  // tips from the nape to the mid-back
      return Row(20, 40, 70, 1.28, 1.50, 1.72, 11);
    case Family::kBun:  // tips in the bun, high on the head
      return Row(20, 35, 60, 1.75, 1.85, 1.95, 10);
    case Family::kUpdo:  // tips in the chignon at the back, or tendrils
      return Row(15, 35, 60, 1.55, 1.70, 1.80, 11);
    case Family::kAfro:  // coils standing out around the head
      return Row(4, 10, 25, 1.68, 1.80, 1.92, 11);
    default:
      break;
  }
  return {};
}

}  // namespace hairgan
