// The bust pass of the strand rasteriser (render.h): the bust's triangle mesh rasterised with a
// z-buffer in the camera of DESIGN.md §2, keeping the front-most depth and the interpolated vertex
// normal of every pixel. The hair pass shades the bust from it (Lambert) and hides the hair
// fragments behind it. Internal to the render layer.
#pragma once

#include <limits>
#include <vector>

#include "hairgan/render/render.h"

namespace hairgan::render_internal {

// Depth of a pixel no surface covers.
constexpr float kNoDepth = -std::numeric_limits<float>::infinity();

// Front-most bust depth (model-space z) and interpolated normal per pixel, S × S row-major (empty
// without a mesh).
struct BustLayer {
  std::vector<float> z;        // S·S, kNoDepth where the bust is not seen
  std::vector<float> normals;  // S·S·3, unnormalised
  bool Seen(size_t i) const { return !z.empty() && z[i] != kNoDepth; }
};

// Rasterises `mesh` (model space, posed) at options.size: a pixel is covered when its centre lies
// in a projected triangle (either winding); nearer (larger z) wins, the first triangle in mesh
// order on a tie. Null or a mesh without faces: an empty layer. Throws InvalidArgument when a face
// refers to a vertex the mesh does not have.
BustLayer RasteriseBust(const RenderOptions& options, const TriangleMesh* mesh);

}  // namespace hairgan::render_internal
