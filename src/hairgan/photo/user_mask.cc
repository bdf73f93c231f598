#include "hairgan/photo/user_mask.h"

#include "hairgan/core/errors.h"
#include "hairgan/core/types.h"
#include "hairgan/io/png.h"

namespace hairgan {
namespace {

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

MaskSpace ParseMaskSpace(const std::string& name) {
  if (name == "auto") return MaskSpace::kAuto;
  if (name == "photo") return MaskSpace::kPhoto;
  if (name == "aligned") return MaskSpace::kAligned;
  throw InvalidArgument("mask space '" + name + "': expected auto, photo or aligned");
}

const char* MaskSpaceName(MaskSpace space) {
  switch (space) {
    case MaskSpace::kAuto:
      return "auto";
    case MaskSpace::kPhoto:
      return "photo";
    case MaskSpace::kAligned:
      return "aligned";
  }
  return "?";
}

UserMask ReadUserMask(const std::string& path, MaskSpace space, int aligned_size, int photo_width,
                      int photo_height) {
  const Image picture = ReadPng(path);
  const bool aligned_fits = picture.width == aligned_size && picture.height == aligned_size;
  const bool photo_fits = picture.width == photo_width && picture.height == photo_height;
  const std::string size = SizeText(picture.width, picture.height);
  const std::string aligned_text =
      "the aligned model-space image (" + SizeText(aligned_size, aligned_size) + ")";
  const std::string photo_text = "the photo (" + SizeText(photo_width, photo_height) + ")";
  if (space == MaskSpace::kAuto) {
    const PngText text = ReadPngText(path);
    const auto tag = text.find(kMaskSpaceKey);
    if (tag != text.end() && tag->second == "aligned" && aligned_fits) {
      space = MaskSpace::kAligned;
    } else if (photo_fits) {
      space = MaskSpace::kPhoto;
    } else if (aligned_fits) {
      space = MaskSpace::kAligned;
    } else {
      throw InvalidArgument(path + ": hair mask of " + size + " pixels fits neither " +
                            aligned_text + " nor " + photo_text);
    }
  } else if (space == MaskSpace::kAligned && !aligned_fits) {
    throw InvalidArgument(path + ": hair mask of " + size + " pixels given as aligned must be " +
                          aligned_text);
  } else if (space == MaskSpace::kPhoto && !photo_fits) {
    throw InvalidArgument(path + ": hair mask of " + size +
                          " pixels given in photo space must be " + "the size of " + photo_text);
  }
  UserMask mask;
  mask.width = picture.width;
  mask.height = picture.height;
  mask.space = space;
  const size_t n = static_cast<size_t>(picture.width) * picture.height;
  mask.pixels.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const float* p = &picture.pixels[i * picture.channels];
    const float grey = picture.channels >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
    mask.pixels[i] = grey > 127.5f / 255.0f;
  }
  return mask;
}

void WriteAlignedMaskPng(const std::string& path, const std::vector<uint8_t>& mask, int size) {
  CheckArgument(size > 0 && mask.size() == static_cast<size_t>(size) * size,
                path + ": aligned mask has " + std::to_string(mask.size()) + " pixels, expected " +
                    std::to_string(size) + "²");
  Image image(size, size, 1);
  for (size_t i = 0; i < mask.size(); ++i) image.pixels[i] = mask[i] ? 1.0f : 0.0f;
  WritePng(path, image, {{kMaskSpaceKey, "aligned"}});
}

}  // namespace hairgan
