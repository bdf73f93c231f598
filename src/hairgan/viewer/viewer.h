// Interactive 3D viewer page: one self-contained HTML file (WebGL2, no network, no server) that
// shows a hair model on its bust, for any strand file and for every reconstruction.
//
// Frame: everything the page draws is in model space (DESIGN.md §2: metres, y up, +z towards the
// camera, the face looks along +z). Its default view is the camera of DESIGN.md §2: orthographic,
// looking along −z, the model box's front face x ∈ [org.x, max.x], y ∈ [org.y, max.y] filling the
// largest centred square of the window; so in a square S × S window, page pixel (u, v) covers the
// same model-space square as pixel (u, v) of RenderStrands at size S (row 0 at the top). Orbiting
// turns the model about the box centre (yaw about +y as in render/views.h, then pitch about the
// view's x axis); zoom scales the orthographic extent; pan moves it in the view plane.
//
// Drawing (plain WebGL2): strands as 1-pixel lines shaded as RenderStrands does (Kajiya–Kay
// diffuse and two shifted highlights in linear light, a brightness per strand, darker roots), the
// light fixed to the camera; hair lying behind the front surface of the hair is darkened
// (self-shadowing, from a quarter-resolution depth pass); the bust Lambert-shaded, hiding hair
// more than 0.5 mm behind it; the photo on the plane z = org.z, seen from the front only.
// Controls: drag = orbit, shift- or right-drag = pan, wheel = zoom about the cursor, R = reset;
// check boxes for the bust and the photo, a slider for the share of strands drawn.
//
// Page content, in order (template: viewer_page.html, embedded into the library at build time):
//   <script id="hairgan-meta" type="application/json">   the metadata below
//   <script id="hairgan-geometry" type="application/octet-stream">   base64 of the geometry bytes
//   <img id="hairgan-photo" src="data:image/...;base64,…">   the backdrop photo (only when given)
// Metadata (JSON object): "format": "hairgan-viewer/1", "title", "source" (legend file name),
// "strands", "points" (drawn strands with ≥ 2 points, their points), "quantum" (m), "origin"
// ([x, y, z], m), "sections" ({name: [byte offset, byte length]}, see viewer_geometry.h),
// "bust" (null or {"vertices", "faces", "index_bytes"}), "box" ({"min", "max"}, the model box, m),
// "hair_color", "skin_color", "background" (sRGB [0, 1]), "head_center" ([x, y, z], m), "photo"
// (null or {"width", "height"}).
//
// URL fragment flags (combined with '&'; `shot`, `silhouette`, `yaw`, `pitch` apply again when
// the fragment changes, and the page redraws):
//   shot          hides the control panel (for screenshots)
//   silhouette    hair white on black, the bust only as an occluder, no photo (to compare with
//                 RenderStrands' mask)
//   yaw=D&pitch=D starts from an orbited view (degrees)
//   test          records how many pixels of the first frame differ from the background (with
//                 `silhouette`: the hair's pixels)
//   bench=N       orbits for N frames (default 120) as a drag does and records the
//                 requestAnimationFrame intervals
// While the view moves (drag, wheel, bench), a page whose full frame took over 50 ms (a software
// rasteriser) draws an even subset of the strands sized for about 40 ms (at least 5 %), without
// the self-shadowing pass, and everything again 250 ms after the last movement.
//
// The page reports on <body> data attributes (strings): data-state ("loading", "ready", "error"),
// data-errors (every console error or warning, script error and WebGL problem, joined by " | ";
// absent when there was none), data-strands, data-points, data-decoded-ms (performance.now() when
// the geometry was decoded), data-first-frame-ms (performance.now() when the first frame was
// complete), data-frame-ms (the time that frame took), data-antialias (multisampling: off where
// the browser renders WebGL in software), data-frames (frames drawn so far), data-drawn-strands
// and data-camera (of the last frame: "yaw pitch zoom pan_x pan_y", degrees and metres),
// data-drawn-pixels (`test`), data-bench-frames, data-bench-median-ms, data-bench-p90-ms,
// data-bench-mean-ms, data-bench-strands (`bench`).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

struct TriangleMesh;

struct ViewerOptions {
  std::string title = "hairgan";  // page title (<title> and the legend's first line)
  std::string source;             // legend "file": what the strands came from; "" = not shown
  // Colours, sRGB [0, 1]; the defaults are RenderOptions' (brown hair, skin, grey background).
  Eigen::Vector3f hair_color{0.36f, 0.23f, 0.14f};
  Eigen::Vector3f skin_color{0.80f, 0.62f, 0.52f};
  Eigen::Vector3f background{0.40f, 0.42f, 0.46f};
  // Centre the hair "shell" normals point away from, for the highlights (as RenderOptions), m.
  Eigen::Vector3d head_center{0.0, 1.72, 0.0};
  // Backdrop photo: a PNG or JPEG file in the camera of DESIGN.md §2 (covering the model box's
  // front face, e.g. a reconstruction's aligned.png), square; "" = none. Its bytes are embedded as
  // they are and drawn on the plane z = org.z behind the hair, seen from the front.
  std::string photo_path;
  // The bust is simplified by vertex clustering in cubes of this edge (viewer_geometry.h
  // ClusterMeshVertices), m, [0, 0.05]; 0 = the mesh as given. The bust only frames the hair: 5 mm
  // keeps its outline and shading and a sixth of the procedural bust's 246k faces.
  double bust_cell = 0.005;
  // Finest position grid, m, [1e-6, 1e-2]; coarser when a point lies too far from the box centre
  // for 16-bit coordinates (viewer_geometry.h).
  double quantum = 1e-4;
  // Throws InvalidArgument naming the field.
  void Check() const;
};

// What a page holds.
struct ViewerPageInfo {
  int64_t bytes = 0;         // size of the HTML file
  int64_t strands = 0;       // strands drawn (≥ 2 points)
  int64_t points = 0;        // their points
  int64_t wide_strands = 0;  // strands whose steps needed 16-bit deltas
  int64_t bust_faces = 0;    // 0 without a bust
  double quantum = 0;        // position grid used, m
  bool photo = false;        // a backdrop photo is embedded
};

// The page as a string (what WriteViewerPage writes). `bust_mesh` (model space, as posed; null =
// none) is drawn as the bust and hides the hair behind it. Throws InvalidArgument for bad options
// or non-finite points, IoError / FormatError (naming the file) for an unreadable photo or one that
// is not a square PNG or JPEG.
std::string MakeViewerPage(const ViewerOptions& options, const HairModel& hair,
                           const TriangleMesh* bust_mesh, ViewerPageInfo* info = nullptr);

// Writes the page to `path` (atomically; the folder must exist) and returns what it holds.
ViewerPageInfo WriteViewerPage(const ViewerOptions& options, const HairModel& hair,
                               const TriangleMesh* bust_mesh, const std::string& path);

// The hair colour of a photo: the per-channel median of `image` (RGB, or grey) over the pixels
// where `mask` is non-zero (mask: width × height bytes, row-major like the image). The median
// ignores highlights, the background showing through and mask errors on up to half the pixels.
// nullopt when the mask is empty; throws InvalidArgument when the sizes differ or the image has
// fewer than 1 or more than 4 channels.
std::optional<Eigen::Vector3f> MedianMaskedColor(const Image& image,
                                                 const std::vector<uint8_t>& mask);

}  // namespace hairgan
