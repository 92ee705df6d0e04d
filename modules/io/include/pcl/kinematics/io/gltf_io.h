#pragma once

#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include <string>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief Settings of formatGltf () and writeGltf (). */
struct GltfOptions
{
  /** \brief Seconds per frame of the animation (1/30 unless the capture's rate is known). */
  double frame_time = 1.0 / 30.0;
  /** \brief Bones that move each vertex of the surface, 1 to 4 (glTF's JOINTS_0 / WEIGHTS_0). */
  int bones_per_vertex = 4;
};

/** \brief The frame whose pose is a rig's rest pose (formatBvh (), formatGltf ()): the first in
  * which every joint of \a skeleton is known.
  * \throws KinematicsException when there is none or the skeleton is invalid.
  */
int
rigRestFrame (const Skeleton& skeleton);

/** \brief An animated, skinned rig as glTF 2.0 (one .gltf file with its buffer embedded),
  * which Blender, three.js, Unity and Unreal import (beyond the paper: the rig an animator asks
  * of captured motion).
  *
  * The joints and their motion are those of formatBvh () (one glTF node per BVH joint, the
  * rotations as quaternions, the root's position as its translation, one keyframe per frame).
  * \a surface, the body in the rest frame (rigRestFrame ()), is skinned to them by linear blend
  * skinning: each vertex follows its \a options.bones_per_vertex nearest bones in the rest pose,
  * weighted by the inverse fourth power of its distance to each (a distance-based default, as a
  * rigging tool's automatic weights before an artist paints them). Its degenerate and duplicate
  * triangles are left out. On a generated human the skinned surface stays within 0.23–0.27% of
  * the diagonal of the body at the median vertex, which moved by 7–8% (tests/io/test_gltf_io.cpp).
  * \throws KinematicsException as formatBvh (), when \a surface is empty, or when an option is
  *         out of range.
  */
std::string
formatGltf (const Skeleton& skeleton, const TriangleMesh& surface, const GltfOptions& options = {});

/** \brief Writes formatGltf () to \a path; the file appears whole or not at all.
  * \throws KinematicsException as formatGltf (), or naming the file when it cannot be written.
  */
void
writeGltf (const std::string& path, const Skeleton& skeleton, const TriangleMesh& surface,
           const GltfOptions& options = {});

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
