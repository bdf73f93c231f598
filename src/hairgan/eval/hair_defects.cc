#include "hairgan/eval/hair_defects.h"

#include <algorithm>
#include <vector>

#include "hairgan/core/errors.h"

namespace hairgan {

ScalpHoles FindScalpHoles(const Image& hair_mask, const Image& bust_mask, int rows) {
  CheckArgument(hair_mask.channels == 1 && bust_mask.channels == 1 &&
                    hair_mask.width == bust_mask.width && hair_mask.height == bust_mask.height,
                "FindScalpHoles: hair and bust masks must be one-channel images of one size");
  const int w = hair_mask.width, h = hair_mask.height;
  auto hair = [&](int u, int v) { return hair_mask.at(u, v) > 0.5f; };
  std::vector<int> row_lo(h, w), row_hi(h, -1), col_lo(w, h), col_hi(w, -1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (hair(u, v)) {
        row_lo[v] = std::min(row_lo[v], u);
        row_hi[v] = std::max(row_hi[v], u);
        col_lo[u] = std::min(col_lo[u], v);
        col_hi[u] = std::max(col_hi[u], v);
      }
  std::vector<uint8_t> bare(static_cast<size_t>(w) * h, 0);
  for (int v = 0; v < (rows < 0 ? h : std::min(rows, h)); ++v)
    for (int u = 0; u < w; ++u)
      bare[static_cast<size_t>(v) * w + u] = !hair(u, v) && bust_mask.at(u, v) > 0.5f &&
                                             u > row_lo[v] && u < row_hi[v] && v > col_lo[u] &&
                                             v < col_hi[u];
  ScalpHoles holes;
  std::vector<int> stack;
  for (size_t start = 0; start < bare.size(); ++start) {
    if (bare[start] != 1) continue;
    int64_t size = 0;
    stack.assign(1, static_cast<int>(start));
    bare[start] = 2;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      ++size;
      const int u = i % w, v = i / w;
      const int next[4][2] = {{u - 1, v}, {u + 1, v}, {u, v - 1}, {u, v + 1}};
      for (const auto& q : next) {
        if (q[0] < 0 || q[1] < 0 || q[0] >= w || q[1] >= h) continue;
        const int j = q[1] * w + q[0];
        if (bare[j] == 1) {
          bare[j] = 2;
          stack.push_back(j);
        }
      }
    }
    ++holes.count;
    holes.total += size;
    holes.largest = std::max(holes.largest, size);
  }
  return holes;
}

StandingStrands CountStandingStrands(const HairModel& hair, double upper_head_y, double rise_m) {
  StandingStrands out;
  for (const Strand& s : hair.strands) {
    if (s.size() < 2 || s.front().y() <= upper_head_y) continue;
    ++out.upper_head_strands;
    float top = s.front().y();
    for (const auto& p : s) top = std::max(top, p.y());
    out.standing += top - s.front().y() > rise_m;
  }
  return out;
}

}  // namespace hairgan
