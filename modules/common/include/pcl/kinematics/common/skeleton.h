#pragma once

#include <pcl/kinematics/common/interval.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A node of the kinematic tree. */
struct SkeletonJoint
{
  /** \brief Index of the joint in Skeleton::joints. */
  int id = 0;
  /** \brief Human-readable name, e.g. "joint_3" or "left_elbow". */
  std::string name;
  /** \brief Index of the parent joint; -1 for the root. */
  int parent = -1;
};

/** \brief A bone: the link of a joint to its parent, with one length for the whole sequence. */
struct SkeletonBone
{
  /** \brief Parent joint index. */
  int parent = -1;
  /** \brief Child joint index. */
  int child = -1;
  /** \brief Length in the input's units. */
  double length = 0.0;
};

/** \brief A kinematic tree with per-frame joint positions: the content of skeleton.json
  * (`../shared/spec/skeleton-json.md`), for estimates and ground truth alike.
  */
struct Skeleton
{
  using Ptr = std::shared_ptr<Skeleton>;
  using ConstPtr = std::shared_ptr<const Skeleton>;
  /** \brief A joint position that may be unknown in a frame. */
  using Position = std::optional<Eigen::Vector3d>;

  /** \brief Free text: the input path, or the generator preset and seed. */
  std::string source;
  /** \brief Every node of the tree; joints[j].id == j, exactly one root. */
  std::vector<SkeletonJoint> joints;
  /** \brief One bone per non-root joint. */
  std::vector<SkeletonBone> bones;
  /** \brief positions[f][j]: joint j in frame f, or empty where unknown. */
  std::vector<std::vector<Position>> positions;
  /** \brief Estimates only: inferred[f][j] is true where joint j was not measured in frame f
    * and its position there was inferred (a tip hidden by a contact, or a joint carried by the
    * surface through an interval that did not measure it); empty when nothing is marked.
    */
  std::vector<std::vector<bool>> inferred;
  /** \brief Topology-coherent intervals (Step I), covering all frames in order. */
  std::vector<Interval> intervals;

  /** \brief Ground truth only: frames whose surface topology differs from the previous frame. */
  std::vector<int> topology_changes;
  /** \brief Ground truth only: per joint, whether it bends during the sequence (empty if unknown). */
  std::vector<bool> articulated;
  /** \brief Ground truth only: the body's height in the first frame. */
  std::optional<double> height;
  /** \brief Ground truth only: the first frame's bounding-box diagonal (the scale s). */
  std::optional<double> bbox_diagonal;

  /** \brief Number of frames. */
  int
  frameCount () const { return static_cast<int> (positions.size ()); }

  /** \brief Number of joints. */
  int
  jointCount () const { return static_cast<int> (joints.size ()); }

  /** \brief Index of the root joint, or -1 when there is none. */
  int
  root () const;

  /** \brief Number of bones at joint \a j (its degree in the tree). */
  int
  degree (int j) const;

  /** \brief Children of joint \a j. */
  std::vector<int>
  children (int j) const;

  /** \brief Checks the invariants of the format.
    * \throws KinematicsException naming the first violation.
    */
  void
  validate () const;
};

}  // namespace kinematics
}  // namespace pcl
