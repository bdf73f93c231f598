// Signed distance to a closed triangle mesh (internal to the bust layer).
//
// Closest triangle through a bounding-volume hierarchy (median splits, leaves of ≤ 4 triangles);
// the sign comes from the angle-weighted pseudo-normal of the closest feature (face, edge or
// vertex), which is exact for closed, consistently oriented meshes (Bærentzen & Aanæs 2005).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "hairgan/bust/bust.h"

namespace hairgan::bust_internal {

class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh);
  // Signed distance (< 0 inside) and, optionally, the closest surface point.
  double SignedDistance(const Eigen::Vector3d& p, Eigen::Vector3d* closest = nullptr) const;
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1;  // children (inner node) or -1
    int begin = 0, end = 0;     // triangle range in order_ (leaf)
  };
  int BuildNode(int begin, int end, std::vector<Eigen::Vector3d>& centroids);

  std::vector<std::array<Eigen::Vector3d, 3>> tri_;
  std::vector<Eigen::Vector3d> face_normal_;
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normal_;    // per face: edges ab, bc, ca
  std::vector<std::array<Eigen::Vector3d, 3>> vertex_normal_;  // per face: at a, b, c
  std::vector<int> order_;
  std::vector<Node> nodes_;
  Eigen::AlignedBox3d bounds_;
};

}  // namespace hairgan::bust_internal
