#include "hairgan/io/hair_stats.h"

#include <algorithm>
#include <vector>

namespace hairgan {

namespace {

template <typename T>
double Median(std::vector<T> v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double upper = static_cast<double>(v[mid]);
  if (v.size() % 2 == 1) return upper;
  const double lower = static_cast<double>(*std::max_element(v.begin(), v.begin() + mid));
  return 0.5 * (lower + upper);
}

}  // namespace

HairModelStats ComputeHairModelStats(const HairModel& model) {
  HairModelStats st;
  st.strands = static_cast<int64_t>(model.strands.size());
  std::vector<int64_t> counts;
  std::vector<double> lengths;
  counts.reserve(model.strands.size());
  lengths.reserve(model.strands.size());
  bool any_point = false;
  for (const Strand& s : model.strands) {
    counts.push_back(static_cast<int64_t>(s.size()));
    st.points += static_cast<int64_t>(s.size());
    if (s.size() >= 2) lengths.push_back(100.0 * StrandLength(s));
    for (const Eigen::Vector3f& p : s) {
      if (!any_point) {
        st.box_min = st.box_max = p;
        any_point = true;
      }
      st.box_min = st.box_min.cwiseMin(p);
      st.box_max = st.box_max.cwiseMax(p);
    }
  }
  st.non_empty_strands = static_cast<int64_t>(lengths.size());
  if (!counts.empty()) {
    st.min_points = *std::min_element(counts.begin(), counts.end());
    st.max_points = *std::max_element(counts.begin(), counts.end());
    st.median_points = Median(counts);
  }
  if (!lengths.empty()) {
    st.min_length_cm = *std::min_element(lengths.begin(), lengths.end());
    st.max_length_cm = *std::max_element(lengths.begin(), lengths.end());
    st.median_length_cm = Median(lengths);
  }
  return st;
}

}  // namespace hairgan
