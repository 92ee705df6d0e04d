#pragma once

// Internal to the kinematics module: which areas of a segmentation touch.

#include <pcl/kinematics/common/triangle_mesh.h>
#include <pcl/kinematics/kinematics/kinematic_structure.h>

#include <set>
#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace detail {

/** Pairs (smaller label, larger label) of areas that share a vertex or are joined by a mesh edge
  * of \a reference. */
std::set<std::pair<int, int>>
adjacentAreas (const TriangleMesh& reference, const std::vector<SurfaceArea>& areas);

}  // namespace detail
}  // namespace kinematics
}  // namespace pcl
