#include "hairgan/core/types.h"

namespace hairgan {

int64_t HairModel::PointCount() const {
  int64_t n = 0;
  for (const Strand& s : strands) n += static_cast<int64_t>(s.size());
  return n;
}

int64_t HairModel::NonEmptyStrandCount() const {
  int64_t n = 0;
  for (const Strand& s : strands) n += s.size() >= 2 ? 1 : 0;
  return n;
}

double StrandLength(const Strand& strand) {
  double length = 0;
  for (size_t i = 1; i < strand.size(); ++i)
    length += (strand[i] - strand[i - 1]).cast<double>().norm();
  return length;
}

}  // namespace hairgan
