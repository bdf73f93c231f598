#include "hairgan/render/contact_sheet.h"

#include <algorithm>
#include <string>

#include "hairgan/core/errors.h"

namespace hairgan {

void ContactSheetOptions::Check() const {
  CheckArgument(columns >= 0,
                "ContactSheetOptions.columns = " + std::to_string(columns) + " is negative");
  CheckArgument(separator_px >= 0, "ContactSheetOptions.separator_px = " +
                                       std::to_string(separator_px) + " is negative");
  for (int i = 0; i < 3; ++i) {
    CheckArgument(separator_color[i] >= 0 && separator_color[i] <= 1,
                  "ContactSheetOptions.separator_color has a component outside [0, 1]");
  }
}

Image TileImages(const std::vector<Image>& images, const ContactSheetOptions& options) {
  options.Check();
  CheckArgument(!images.empty(), "TileImages: no images to tile");
  const int channels = images[0].channels;
  CheckArgument(channels >= 1 && channels <= 4,
                "TileImages: images must have 1 to 4 channels, got " + std::to_string(channels));
  int cell_w = 0, cell_h = 0;
  for (size_t i = 0; i < images.size(); ++i) {
    CheckArgument(images[i].channels == channels, "TileImages: image " + std::to_string(i) +
                                                      " has " + std::to_string(images[i].channels) +
                                                      " channels, image 0 has " +
                                                      std::to_string(channels));
    cell_w = std::max(cell_w, images[i].width);
    cell_h = std::max(cell_h, images[i].height);
  }
  const int n = static_cast<int>(images.size());
  const int cols = options.columns == 0 ? n : std::min(options.columns, n);
  const int rows = (n + cols - 1) / cols;
  const int sep = options.separator_px;
  Image sheet(cols * cell_w + (cols - 1) * sep, rows * cell_h + (rows - 1) * sep, channels);
  float fill[4];
  for (int c = 0; c < 4; ++c) fill[c] = c < 3 ? options.separator_color[c] : 1.0f;
  if (channels == 2) fill[1] = 1.0f;  // grey + alpha
  for (size_t p = 0; p < sheet.pixels.size(); ++p) sheet.pixels[p] = fill[p % channels];
  for (int i = 0; i < n; ++i) {
    const Image& image = images[i];
    const int x0 = (i % cols) * (cell_w + sep), y0 = (i / cols) * (cell_h + sep);
    for (int v = 0; v < image.height; ++v) {
      std::copy_n(&image.pixels[static_cast<size_t>(v) * image.width * channels],
                  static_cast<size_t>(image.width) * channels, &sheet.at(x0, y0 + v));
    }
  }
  return sheet;
}

}  // namespace hairgan
