// Strand exports for other tools: USD ASCII (`.usda`), PLY lines (`.ply`) and OBJ lines (`.obj`).
// Write-only: the project's own formats for reading back are `.data` and `.hair` (usc_data.h,
// cyhair.h).
//
// All three write model-space points (metres, y up, +z towards the camera; DESIGN.md §2), each
// strand root first, and only the strands with at least 2 points: a 1-point "no hair at this root"
// strand (or a 0-point strand) has no segment to draw and is left out, so a file holds
// HairModel::NonEmptyStrandCount() curves in the model's strand order. Coordinates are printed in
// the shortest form that reads back to the same float (text formats) or stored as float32 (binary
// PLY). Non-finite coordinates are refused with InvalidArgument before anything is written; every
// writer is atomic (core/file_util.h).
//
// .usda: one `BasisCurves` prim /hair/strands, type "linear", nonperiodic, with curveVertexCounts,
//   points, widths (diameters, m: one constant value, or per vertex when the tip width differs),
//   extent, and a constant primvars:displayColor; stage metadata upAxis = "Y", metersPerUnit = 1,
//   defaultPrim = "hair". This is the form Blender's USD importer turns into a curves object (poly
//   curves, radius = width / 2, the Y-up stage rotated to Blender's Z up) and Houdini/Solaris
//   displays as curves; usdview and Omniverse read it too.
// .ply: `element vertex` (float x, y, z) and `element edge` (int vertex1, vertex2), one edge per
//   segment, binary little endian (default) or ASCII. Blender's PLY importer loads the edges.
// .obj: `v x y z` lines for every point (1-based indices), then the segments: by default one
//   two-index `l a b` line per segment, strand by strand, root first (the form every OBJ importer
//   reads: Blender 3.4's default importer keeps only the first edge of a longer `l` line), or one
//   `l i1 … im` polyline per strand (ObjWriteOptions::polylines; smaller, for importers that read
//   polylines, e.g. Blender's legacy Python importer).
#pragma once

#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

struct UsdaWriteOptions {
  // Hair diameter at the root, m, in (0, 0.01]. Default 0.1 mm: human scalp hair is 0.02–0.18 mm
  // thick (median about 0.08 mm); a reconstructed model has ~10,000 strands instead of ~100,000, so
  // the upper half of that range keeps renders from looking sparse. Blender: radius = width / 2.
  double root_width_m = 1e-4;
  // Diameter at the tip, m, in (0, 0.01]; when it differs from root_width_m, widths are written per
  // vertex (interpolation "vertex"), linear in the point index from root to tip.
  double tip_width_m = 1e-4;
  // Constant display colour, linear RGB in [0, 1] (primvars:displayColor).
  float color[3] = {0.30f, 0.20f, 0.12f};

  void Check() const;
};

struct PlyWriteOptions {
  bool binary = true;  // binary little endian (smaller, faster) or ASCII
};

struct ObjWriteOptions {
  bool polylines = false;  // one `l` polyline per strand instead of one `l a b` line per segment
};

void WriteUsda(const std::string& path, const HairModel& model,
               const UsdaWriteOptions& options = {});
void WritePly(const std::string& path, const HairModel& model, const PlyWriteOptions& options = {});
void WriteObj(const std::string& path, const HairModel& model, const ObjWriteOptions& options = {});

}  // namespace hairgan
