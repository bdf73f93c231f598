// The binary geometry of a viewer page (viewer.h): strands and bust mesh quantised to a grid and
// stored as 16-bit positions and 8-bit steps, about 3 bytes per strand point.
//
// Positions: a model-space point p (metres) is stored as the integer vector
//   q = round((p − origin) / quantum)   (each component in [−32767, 32767])
// with origin = ModelBox::Center() and quantum = max(min_quantum, max |p − origin|∞ / 32767) over
// every hair and bust point; decoding is p' = origin + quantum · q, so |p' − p| ≤ quantum / 2 per
// axis (0.05 mm at the default 0.1 mm; the model box is 0.73 m wide).
//
// Byte layout: little endian; sections in this order, each starting at a multiple of 4 bytes
// (zero padding between), named in the page metadata with their [offset, length]:
//   "counts"    uint32 × S         points of strand i (≥ 2); bit 31 set = its steps are "wide"
//   "roots"     int16 × 3 × S      q of each strand's first point (x, y, z)
//   "deltas8"   int8 × 3 × n8      q_k − q_{k−1} for k = 1 … m − 1 of every narrow strand, in order
//   "deltas16"  int16 × 3 × n16    the same for the wide strands (a step of more than 127 quanta),
//                                  modulo 2^16: q_k = int16(q_{k−1} + step) wraps back into range
//   "bust_vertices"  int16 × 3 × V      q of each bust vertex
//   "bust_faces"     uint16 or uint32 × 3 × F   vertex indices (uint16 when V ≤ 65535)
// S counts only strands with ≥ 2 points (1-point strands mean "no hair here"), in the model's
// order. The steps reproduce q exactly (no drift along a strand): q_k = q_0 + Σ steps.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

struct TriangleMesh;

struct ViewerGeometry {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // m
  double quantum = 0;                                // m
  int64_t strands = 0, points = 0, wide_strands = 0;
  int64_t bust_vertices = 0, bust_faces = 0;
  int index_bytes = 0;  // 2 or 4 with a bust, 0 without
  std::vector<uint8_t> bytes;
  // (name, {offset, length}) in layout order; every section is present (possibly empty).
  std::vector<std::pair<std::string, std::pair<size_t, size_t>>> sections;
};

// Encodes the hair (strands with < 2 points skipped) and the bust mesh (null = none; then the bust
// sections are empty). Throws InvalidArgument for a non-finite point (naming the strand or vertex)
// or `min_quantum` outside [1e-6, 1e-2] m.
ViewerGeometry EncodeViewerGeometry(const HairModel& hair, const TriangleMesh* bust_mesh,
                                    double min_quantum);

// Inverse of EncodeViewerGeometry (for tests and tools): the decoded strands (only those with ≥ 2
// points) and bust. Throws FormatError ("viewer geometry", byte offset) on inconsistent bytes.
HairModel DecodeViewerStrands(const ViewerGeometry& geometry);
TriangleMesh DecodeViewerBust(const ViewerGeometry& geometry);

// The mesh simplified by vertex clustering: vertices are binned into cubes of edge `cell` (m, > 0;
// cube corners on multiples of `cell` in model space), each cube's vertices are replaced by their
// mean, and faces that lose a corner (two in one cube) or repeat another face are dropped. Keeps
// the orientation of the faces that remain. A smooth surface moves by less than `cell` (and
// inwards where it is convex: the means lie on chords); where cubes cut thin parts a few faces
// fold over. The procedural bust (246k faces) keeps 42.7k faces at 5 mm, its vertices within
// 1.5 mm of the surface, 98.8 % of the faces facing out.
TriangleMesh ClusterMeshVertices(const TriangleMesh& mesh, double cell);

// Standard base64 (RFC 4648 §4, with '=' padding, no line breaks).
std::string EncodeBase64(const uint8_t* data, size_t size);

}  // namespace hairgan
