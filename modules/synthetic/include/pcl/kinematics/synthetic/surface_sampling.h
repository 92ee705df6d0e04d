#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <cstdint>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief \a count points drawn uniformly over the area of \a mesh (a triangle with the
  * probability of its share of the area, a point uniform inside it), as a depth camera or a
  * multi-view stereo rig would give them: with no order and no relation to the mesh's
  * vertices. The same \a seed gives the same points.
  * \throws KinematicsException when \a count < 1 or the mesh has no area.
  */
Vertices
sampleSurfacePoints (const TriangleMesh& mesh, int count, std::uint64_t seed);

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
