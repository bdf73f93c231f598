#include "hairgan/photo/photo_files.h"

#include "hairgan/core/file_util.h"
#include "hairgan/io/maps_io.h"
#include "hairgan/io/png.h"
#include "hairgan/photo/user_mask.h"

namespace hairgan {

std::vector<std::string> WritePhotoFiles(const std::string& folder, const PhotoResult& r) {
  MakeDirectories(folder);
  const std::string dir = folder + "/";
  std::vector<std::string> names;
  auto path = [&](const std::string& name) {
    names.push_back(name);
    return dir + name;
  };
  const int s = r.aligned.width;
  WritePng(path("aligned.png"), r.aligned);
  WriteAlignedMaskPng(path("mask.png"), r.mask, s);
  WritePng(path("overlay.png"), PhotoOverlay(r));
  if (!r.person.pixels.empty()) WritePng(path("person.png"), r.person);
  if (!r.mask_seeds.labels.empty()) {
    // GrabCut seeds: black = background, white = hair, dark / light grey = probable ones.
    static const float kGrey[4] = {0.0f, 1.0f, 0.33f, 0.67f};
    Image seeds(s, s, 1);
    for (size_t i = 0; i < r.mask_seeds.labels.size(); ++i)
      seeds.pixels[i] = kGrey[r.mask_seeds.labels[i] & 3];
    WritePng(path("seeds.png"), seeds);
  }
  WriteMapsNpy(path("x.npy"), r.x);
  return names;
}

}  // namespace hairgan
