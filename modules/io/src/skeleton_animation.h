#pragma once

#include <pcl/kinematics/common/skeleton.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {

/** A joint of an animation rig (BVH, glTF): it sits at skeleton joint \a joint and turns the
  * bone to skeleton joint \a child (-1: it turns nothing, as a joint of several children does,
  * whose bones each hang from a zero-length rig joint of their own).
  */
struct RigJoint
{
  std::string name;
  int joint = -1;
  int child = -1;
  int parent = -1;
  /** From the parent's origin, in the rest pose. */
  Eigen::Vector3d offset = Eigen::Vector3d::Zero ();
  std::vector<int> children;
  /** When the bone's child is a tip, which no rig joint of its own represents: the bone, from
    * this joint's origin in the rest pose (a BVH End Site). */
  bool ends_at_tip = false;
  Eigen::Vector3d end_site = Eigen::Vector3d::Zero ();
};

/** A skeleton's motion as a rig animates it: joints in depth-first order (parents first), and
  * per frame each joint's rotation relative to its parent and the root's position. The rest
  * pose (every rotation the identity) is the skeleton in frame \a rest_frame. A joint that
  * turns one bone turns it by the least rotation seen from its parent, so that a limb's twist,
  * which joint positions cannot tell, follows the body's; a joint of several bones (a pelvis)
  * by the rotation that turns them all best.
  */
struct SkeletonAnimation
{
  std::vector<RigJoint> joints;
  int rest_frame = 0;
  /** local[f][n]: joint n's rotation relative to its parent in frame f. */
  std::vector<std::vector<Eigen::Matrix3d>> local;
  /** root_position[f]: where the root is in frame f (its last known position where unknown). */
  std::vector<Eigen::Vector3d> root_position;
};

/** The rig and motion of \a skeleton (see formatBvh () for the rules).
  * \throws KinematicsException when the skeleton is invalid, empty, or has no frame with every
  *         joint known.
  */
SkeletonAnimation
animateSkeleton (const Skeleton& skeleton);

/** animateSkeleton () for a writer of \a format ("BVH", "glTF"), which also checks its
  * \a frame_time; every error names the format.
  */
SkeletonAnimation
animateForExport (const Skeleton& skeleton, double frame_time, const std::string& format);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
