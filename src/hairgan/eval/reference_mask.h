// Reference hair masks drawn by hand as polygons (tests/data/hair_masks/), and their rasteriser.
//
// A reference is a JSON file:
//   {"photo": "astronaut.png", "package": "python3-skimage",
//    "path": "/usr/lib/python3/dist-packages/skimage/data/astronaut.png",
//    "licence": "...", "description": "...", "width": 512, "height": 512,
//    "hair": [[[x, y], [x, y], ...], ...], "not_hair": [[[x, y], ...], ...]}
// Polygons are in photo pixels, continuous coordinates, x right and y down, pixel (u, v) covering
// [u, u + 1) × [v, v + 1) so its centre is (u + 0.5, v + 0.5) (the convention of photo/align.h).
// The mask is union(hair) minus union(not_hair): a pixel is hair when its centre lies inside at
// least one `hair` polygon and inside no `not_hair` polygon. "Inside" is the even-odd rule, so a
// self-overlapping polygon has holes where it overlaps itself; edges are closed implicitly (last
// point back to the first). "description", "package", "path" and "licence" are for people (and
// for scripts/devset.sh, which copies the photos from "path"); photo, width, height and hair are
// required, not_hair may be left out (no hole).
//
// Masks are width·height bytes, index [v·width + u], row 0 at the top, 1 = hair.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace hairgan {

using Polygon2d = std::vector<Eigen::Vector2d>;

struct ReferenceMask {
  std::string photo;          // file name of the photo it belongs to (matched by stem)
  std::string package;        // the Debian package that ships the photo ("" when not given)
  std::string path;           // the photo's path once the package is installed ("" when not given)
  std::string licence;        // the photo's licence, as its package states it
  std::string description;    // a word on the hair and the background
  int width = 0, height = 0;  // photo size, pixels (> 0)
  std::vector<Polygon2d> hair;      // each ≥ 3 points
  std::vector<Polygon2d> not_hair;  // each ≥ 3 points; cut out of the hair
};

// Pixels whose centres lie inside `polygon` (even-odd rule): width·height bytes, 1 inside. Exact
// for vertices anywhere (outside the image too); fewer than 3 points give an empty mask. Scanline
// fill: for each row, the crossings of y = v + 0.5 with the edges are sorted and pixels whose
// centre x lies in [x_{2k}, x_{2k+1}) are set, so two polygons sharing an edge never both claim a
// pixel. Throws InvalidArgument for a negative size.
std::vector<uint8_t> RasterizePolygon(const Polygon2d& polygon, int width, int height);

// union(hair) minus union(not_hair), width·height bytes (the header comment).
std::vector<uint8_t> RasterizeReferenceMask(const ReferenceMask& reference);

// Reads a reference file. Throws IoError when it cannot be read, FormatError naming the file and
// the byte offset for invalid JSON, FormatError naming the file and the field (e.g.
// "hair[2][5]: expected [x, y] with two finite numbers") for a missing or malformed field.
ReferenceMask ReadReferenceMask(const std::string& json_path);

}  // namespace hairgan
