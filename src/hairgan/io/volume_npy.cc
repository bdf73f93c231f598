#include "hairgan/io/volume_npy.h"

#include <algorithm>
#include <cmath>

#include "hairgan/core/errors.h"
#include "hairgan/core/npy.h"

namespace hairgan {

void WriteVolumeNpy(const std::string& path, const Volume& v, bool int8) {
  const std::vector<int64_t> shape = {v.channels, v.depth, v.height, v.width};
  if (!int8) {
    WriteNpy(path, shape, v.data.data());
    return;
  }
  std::vector<int8_t> q(v.data.size());
  for (size_t i = 0; i < q.size(); ++i) {
    q[i] = static_cast<int8_t>(std::clamp(std::lround(v.data[i] * 127.0f), -127L, 127L));
  }
  WriteNpy(path, shape, q.data());
}

Volume ReadVolumeNpy(const std::string& path) {
  const NpyArray a = ReadNpy(path);
  if (a.shape.size() != 4) {
    throw FormatError(path, -1,
                      "expected a volume of shape [C, D, H, W], got " +
                          std::to_string(a.shape.size()) + " dimensions");
  }
  if (a.type == NpyType::kUint8)
    throw FormatError(path, -1, "volume must be float32 or int8, not uint8");
  Volume v(static_cast<int>(a.shape[0]), static_cast<int>(a.shape[1]), static_cast<int>(a.shape[2]),
           static_cast<int>(a.shape[3]));
  v.data = a.ToFloat(1.0f / 127.0f);
  for (size_t i = 0; i < v.data.size(); ++i) {
    if (!std::isfinite(v.data[i])) {
      throw FormatError(path, -1,
                        "volume holds a non-finite value at element " + std::to_string(i));
    }
  }
  return v;
}

}  // namespace hairgan
