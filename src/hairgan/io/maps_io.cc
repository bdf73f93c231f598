#include "hairgan/io/maps_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "hairgan/core/errors.h"
#include "hairgan/core/npy.h"
#include "hairgan/io/png.h"

namespace hairgan {

namespace fs = std::filesystem;

std::vector<uint8_t> QuantizeMaps(const Maps& maps) {
  std::vector<uint8_t> bytes(maps.data.size());
  for (size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<uint8_t>(std::lround(std::clamp(maps.data[i], 0.0f, 1.0f) * 255.0f));
  return bytes;
}

void WriteMapsNpy(const std::string& path, const Maps& maps) {
  CheckArgument(
      maps.channels >= 1 && maps.height >= 1 && maps.width >= 1 &&
          maps.data.size() == static_cast<size_t>(maps.channels) * maps.height * maps.width,
      path + ": maps must be [C, H, W] with C, H, W >= 1 and C*H*W values");
  WriteNpy(path, {maps.channels, maps.height, maps.width}, QuantizeMaps(maps).data());
}

Maps ReadMapsNpy(const std::string& path, int channels) {
  const NpyArray a = ReadNpy(path);
  const std::string expected =
      channels > 0 ? "[" + std::to_string(channels) + ", S, S]" : std::string("[C, H, W]");
  if (a.shape.size() != 3 || a.shape[0] < 1 || (channels > 0 && a.shape[0] != channels) ||
      (channels > 0 && a.shape[1] != a.shape[2])) {
    throw FormatError(path, -1, "expected maps X of shape " + expected);
  }
  if (a.type == NpyType::kInt8)
    throw FormatError(path, -1, "maps X must be uint8 (x 255) or float32, not int8");
  Maps maps(static_cast<int>(a.shape[0]), static_cast<int>(a.shape[1]),
            static_cast<int>(a.shape[2]));
  maps.data = a.ToFloat(1.0f / 255.0f);
  return maps;
}

Maps ReadOrientationPngs(const std::string& folder) {
  CheckArgument(fs::is_directory(folder), folder + ": not a folder (with Ori.png and Conf.png)");
  const std::string ori_path = (fs::path(folder) / "Ori.png").string(),
                    conf_path = (fs::path(folder) / "Conf.png").string();
  CheckArgument(fs::exists(ori_path) && fs::exists(conf_path),
                folder + ": no Ori.png and Conf.png");
  const Image ori = ReadPng(ori_path), conf = ReadPng(conf_path);
  if (ori.channels < 3) throw FormatError(ori_path, -1, "orientation map must be RGB");
  if (conf.width != ori.width || conf.height != ori.height)
    throw FormatError(conf_path, -1, "size differs from Ori.png");
  if (ori.width != ori.height) throw FormatError(ori_path, -1, "maps must be square");
  Maps maps(3, ori.height, ori.width);
  for (int v = 0; v < ori.height; ++v) {
    for (int u = 0; u < ori.width; ++u) {
      maps.at(0, v, u) = ori.at(u, v, 0);
      maps.at(1, v, u) = ori.at(u, v, 1);
      maps.at(2, v, u) = conf.at(u, v, 0);
    }
  }
  return maps;
}

}  // namespace hairgan
