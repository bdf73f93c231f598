// Iso-surface extraction by marching tetrahedra (internal to the bust layer).
//
// The sample lattice (spacing h from `box.min()`) is cut into cubes and each cube into the 6 Kuhn
// tetrahedra sharing its main diagonal; neighbouring cubes split their shared faces the same way,
// so the extracted surface is closed and 2-manifold wherever the samples on the lattice border are
// outside (> 0). Triangles are counter-clockwise seen from outside (normals point to > 0).
#pragma once

#include <Eigen/Geometry>
#include <functional>

#include "hairgan/bust/bust.h"

namespace hairgan::bust_internal {

TriangleMesh MarchingTetrahedra(const std::function<double(const Eigen::Vector3d&)>& distance,
                                const Eigen::AlignedBox3d& box, double h);

}  // namespace hairgan::bust_internal
