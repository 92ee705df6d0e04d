#include "skeleton_animation.h"

#include <pcl/kinematics/io/gltf_io.h>

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/rotation_fit.h>

#include <Eigen/Geometry>

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

/** Rig joint names are single tokens (BVH's grammar wants them so). */
std::string
tokenName (const std::string& name, int joint)
{
  std::string token = name.empty () ? "joint_" + std::to_string (joint) : name;
  for (char& c : token)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '{' || c == '}')
      c = '_';
  return token;
}

class HierarchyBuilder
{
public:
  HierarchyBuilder (const Skeleton& skeleton, int rest) : skeleton_ (skeleton), rest_ (skeleton.positions[rest]) {}

  std::vector<RigJoint>
  build ()
  {
    addJoint (skeleton_.root (), -1, Eigen::Vector3d::Zero ());
    return std::move (nodes_);
  }

private:
  Eigen::Vector3d
  restBone (int from, int to) const
  {
    return *rest_[to] - *rest_[from];
  }

  int
  addNode (RigJoint node)
  {
    const int index = static_cast<int> (nodes_.size ());
    if (node.parent >= 0)
      nodes_[node.parent].children.push_back (index);
    nodes_.push_back (std::move (node));
    return index;
  }

  /** Node \a at turns the bone to \a child: a tip ends it, any other joint hangs from it. */
  void
  hangChild (int at, int child)
  {
    const int from = nodes_[at].joint;
    nodes_[at].child = child;
    if (skeleton_.children (child).empty ())
    {
      nodes_[at].ends_at_tip = true;
      nodes_[at].end_site = restBone (from, child);
    }
    else
      addJoint (child, at, restBone (from, child));
  }

  void
  addJoint (int joint, int parent, const Eigen::Vector3d& offset)
  {
    RigJoint node;
    node.name = tokenName (skeleton_.joints[joint].name, joint);
    node.joint = joint;
    node.parent = parent;
    node.offset = offset;
    const int at = addNode (std::move (node));
    const std::vector<int> children = skeleton_.children (joint);
    if (children.size () == 1)
      hangChild (at, children[0]);
    else if (children.empty ())
      nodes_[at].ends_at_tip = true;  // a skeleton of one joint: an End Site at the joint itself
    else
      for (const int child : children)
      {
        RigJoint branch;
        branch.name = nodes_[at].name + "_to_" + tokenName (skeleton_.joints[child].name, child);
        branch.joint = joint;
        branch.parent = at;
        hangChild (addNode (std::move (branch)), child);
      }
  }

  const Skeleton& skeleton_;
  const std::vector<Skeleton::Position>& rest_;
  std::vector<RigJoint> nodes_;
};

/** The rotation R that best turns the \a from directions onto the \a to directions (Kabsch,
  * fitRotation ()), or nothing when they do not fix one (fewer than two directions). */
std::optional<Eigen::Matrix3d>
bestRotation (const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to)
{
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (std::size_t i = 0; i < from.size (); ++i)
    covariance += from[i].normalized () * to[i].normalized ().transpose ();
  const Eigen::Vector3d sigma = computeSignedSvd3 (covariance).singular_values.cwiseAbs ();
  if (!(sigma[1] > 1e-6 * sigma[0]))
    return std::nullopt;
  return fitRotation (covariance);
}

/** Per rig joint, its rotation relative to its parent in frame \a f, where the rest pose has
  * none: a joint that turns one bone, the least rotation from the bone's rest direction onto its
  * direction in f, both seen from the parent (so that a limb's twist follows the body's); a
  * joint of several bones, the rotation that best turns them all (a pelvis turning about the
  * spine). Where a bone's end is unknown, the rotation of \a previous (a neighbouring frame,
  * nearer the rest frame) is kept.
  */
std::vector<Eigen::Matrix3d>
localRotations (const Skeleton& skeleton, const std::vector<RigJoint>& joints, int f,
                const std::vector<Eigen::Matrix3d>& previous, const std::vector<Skeleton::Position>& rest)
{
  const std::vector<Skeleton::Position>& now = skeleton.positions[f];
  std::vector<Eigen::Matrix3d> local = previous;
  std::vector<Eigen::Matrix3d> world (joints.size ());
  for (std::size_t n = 0; n < joints.size (); ++n)  // parents come before their children
  {
    const RigJoint& joint = joints[n];
    const Eigen::Matrix3d inherited = joint.parent >= 0 ? world[joint.parent] : Eigen::Matrix3d::Identity ();
    // The bones this joint turns: its own, or those of its zero-length joints, one per child.
    std::vector<int> ends;
    if (joint.child >= 0)
      ends.push_back (joint.child);
    else
      for (const int c : joint.children)
        if (joints[c].joint == joint.joint && joints[c].child >= 0)
          ends.push_back (joints[c].child);
    std::vector<Eigen::Vector3d> from, to;
    for (const int e : ends)
      if (now[joint.joint] && now[e])
      {
        const Eigen::Vector3d bone = inherited.transpose () * (*now[e] - *now[joint.joint]);
        const Eigen::Vector3d rest_bone = *rest[e] - *rest[joint.joint];
        if (bone.norm () > 0.0 && rest_bone.norm () > 0.0)
        {
          from.push_back (rest_bone);
          to.push_back (bone);
        }
      }
    if (joint.child >= 0 && from.size () == 1)
      local[n] = Eigen::Quaterniond::FromTwoVectors (from[0], to[0]).toRotationMatrix ();
    else if (joint.child < 0 && from.size () == ends.size () && !ends.empty ())
    {
      if (const std::optional<Eigen::Matrix3d> best = bestRotation (from, to))
        local[n] = *best;
    }
    world[n] = inherited * local[n];
  }
  return local;
}

}  // namespace

int
rigRestFrame (const Skeleton& skeleton)
{
  skeleton.validate ();
  for (int f = 0; f < skeleton.frameCount (); ++f)
  {
    bool known = true;
    for (const Skeleton::Position& p : skeleton.positions[f])
      known = known && p.has_value ();
    if (known)
      return f;
  }
  throw KinematicsException ("no frame of the skeleton has every joint's position, so there is no rest pose");
}

SkeletonAnimation
animateSkeleton (const Skeleton& skeleton)
{
  if (skeleton.jointCount () == 0 || skeleton.frameCount () == 0)
    throw KinematicsException ("the skeleton has no joints or no frames");
  SkeletonAnimation animation;
  animation.rest_frame = rigRestFrame (skeleton);  // validates the skeleton
  const std::vector<Skeleton::Position>& rest = skeleton.positions[animation.rest_frame];
  animation.joints = HierarchyBuilder (skeleton, animation.rest_frame).build ();

  // Rotations outward in time from the rest frame (the identity there), so that a joint whose
  // bone is unknown in a frame can keep the rotation of the frame nearer the rest.
  const int frames = skeleton.frameCount ();
  const int rest_frame = animation.rest_frame;
  const std::size_t count = animation.joints.size ();
  animation.local.resize (static_cast<std::size_t> (frames));
  animation.local[rest_frame].assign (count, Eigen::Matrix3d::Identity ());
  for (int f = rest_frame + 1; f < frames; ++f)
    animation.local[f] = localRotations (skeleton, animation.joints, f, animation.local[f - 1], rest);
  for (int f = rest_frame - 1; f >= 0; --f)
    animation.local[f] = localRotations (skeleton, animation.joints, f, animation.local[f + 1], rest);
  const int root = skeleton.root ();
  Eigen::Vector3d root_position = *rest[root];
  for (int f = 0; f < frames; ++f)
  {
    if (skeleton.positions[f][root])
      root_position = *skeleton.positions[f][root];
    animation.root_position.push_back (root_position);
  }
  return animation;
}

SkeletonAnimation
animateForExport (const Skeleton& skeleton, double frame_time, const std::string& format)
{
  if (!(frame_time > 0.0) || !std::isfinite (frame_time))
    throw KinematicsException (format + ": the frame time must be a positive number of seconds, not "
                               + std::to_string (frame_time));
  try
  {
    return animateSkeleton (skeleton);
  }
  catch (const KinematicsException& e)
  {
    throw KinematicsException (format + ": " + e.what ());
  }
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
