#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief One rotational degree of freedom of a joint: a rotation about an axis fixed in the
  * joint's rest frame, with anatomical limits and the part of them that free motion sweeps.
  *
  * Angles are in radians; 0 is the rest pose. The free motion of a sequence sweeps
  * [motion_lower, motion_upper] exactly once or more; contact poses (inverse kinematics) may
  * use the whole [lower, upper].
  */
struct JointDof
{
  /** \brief Rotation axis in rest coordinates (normalised on use). */
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX ();
  /** \brief Anatomical lower limit (radians). */
  double lower = 0.0;
  /** \brief Anatomical upper limit (radians). */
  double upper = 0.0;
  /** \brief Lower end of the range that free motion sweeps (radians, >= lower). */
  double motion_lower = 0.0;
  /** \brief Upper end of the range that free motion sweeps (radians, <= upper). */
  double motion_upper = 0.0;
  /** \brief When set, the main oscillation of this degree of freedom follows the body's shared
    * rhythm, delayed by this phase (radians): gaits, arm swing, travelling waves of a snake.
    * When empty, its phase and frequency are drawn from the seed independently.
    */
  std::optional<double> wave_phase;
};

/** \brief A node of the body's tree: a joint, and the limb (bone) from its parent to it.
  *
  * The limb is a generalized cylinder around the straight segment from the parent's rest
  * position to this joint's: \a radii are its radii at evenly spaced points from the parent
  * end (first) to this end (last), blended by round cones between consecutive samples.
  */
struct BodyJoint
{
  /** \brief Unique name, e.g. "left_elbow". */
  std::string name;
  /** \brief Index of the parent joint (smaller than this joint's index); -1 for the root. */
  int parent = -1;
  /** \brief Position in the rest pose, in the body's units. */
  Eigen::Vector3d rest_position = Eigen::Vector3d::Zero ();
  /** \brief Radius profile of the limb from the parent to this joint (at least two values,
    * all positive); empty for the root.
    */
  std::vector<double> radii;
  /** \brief Rotations at this joint, applied in order dofs[0] * dofs[1] * ... to everything
    * below it (the limbs to its children). Empty for tips.
    */
  std::vector<JointDof> dofs;
};

/** \brief A deliberate contact: a tip (e.g. a hand) is brought onto another part of the body
  * (e.g. the hip) for a span of frames, which gives the surface a handle (genus + 1).
  */
struct ContactTarget
{
  /** \brief Readable description, e.g. "right hand on right hip". */
  std::string name;
  /** \brief The tip joint whose end sphere makes the contact. */
  int effector = -1;
  /** \brief The highest joint whose degrees of freedom may move to reach the target. */
  int chain_root = -1;
  /** \brief The joint at the end of the limb that is touched (the limb from its parent). */
  int target_bone = -1;
  /** \brief Where along the touched limb, 0 (its parent end) to 1 (its joint end). */
  double target_position = 0.5;
  /** \brief Direction in rest coordinates from the touched limb's axis to the contact point. */
  Eigen::Vector3d target_direction = Eigen::Vector3d::UnitX ();
  /** \brief How far the effector's end sphere sinks into the touched limb, in multiples of the
    * effector's end radius (> 1 puts its centre inside, so the surfaces really join).
    */
  double overlap = 1.25;
  /** \brief Optional starting angles for the chain: hint[j] is empty or one angle per
    * degree of freedom of joint j.
    */
  std::vector<std::vector<double>> hint;
};

/** \brief A body to animate: a tree of limbs with joints, the blending of their surfaces, and
  * optional contacts. Joints are listed parents first; joint 0 is the root. The limb ending at
  * joint j (j >= 1) is bone j - 1 of the ground-truth Skeleton and part label j - 1.
  */
struct BodyModel
{
  using Ptr = std::shared_ptr<BodyModel>;
  using ConstPtr = std::shared_ptr<const BodyModel>;

  /** \brief Name of the body, e.g. "human". */
  std::string name;
  /** \brief The joints, parents first, root first. */
  std::vector<BodyJoint> joints;
  /** \brief Smooth-union blend radius between limbs, in the body's units (> 0). */
  double blend = 0.01;
  /** \brief Smallest gap that free motion must keep between limbs that are apart in the rest
    * pose (the generator raises it to what the grid resolution needs).
    */
  double min_clearance = 0.03;
  /** \brief The body's up direction: the root turns about it and `height` is measured along it. */
  Eigen::Vector3d up = Eigen::Vector3d::UnitY ();
  /** \brief Amplitude of the root's translation (sway and bob), in the body's units. */
  double root_sway = 0.0;
  /** \brief Amplitude of the root's turning about \a up (radians). */
  double root_turn = 0.0;
  /** \brief Contacts this body can make; the seed picks one when contact is asked for. */
  std::vector<ContactTarget> contacts;

  /** \brief Number of joints. */
  int
  jointCount () const { return static_cast<int> (joints.size ()); }

  /** \brief Number of limbs (bones): one per joint except the root. */
  int
  boneCount () const { return jointCount () > 0 ? jointCount () - 1 : 0; }

  /** \brief Index of the joint called \a name, or -1. */
  int
  findJoint (const std::string& name) const;

  /** \brief Index of the joint called \a name. \throws KinematicsException when absent. */
  int
  joint (const std::string& name) const;

  /** \brief Children of joint \a j, in index order. */
  std::vector<int>
  children (int j) const;

  /** \brief True when \a joint is \a ancestor or lies below it. */
  bool
  isInSubtree (int joint, int ancestor) const;

  /** \brief Rest length of the limb ending at joint \a j (j >= 1). */
  double
  boneLength (int j) const;

  /** \brief Radius of the limb ending at joint \a j at parameter \a t in [0, 1] from its
    * parent end (linear between the profile samples).
    */
  double
  boneRadius (int j, double t) const;

  /** \brief The smallest radius of any limb. */
  double
  minimumRadius () const;

  /** \brief Total number of degrees of freedom over all joints. */
  int
  dofCount () const;

  /** \brief Checks the structure: one root first, parents before children, unique names,
    * positive radii and bone lengths, limits that contain the motion ranges, no degrees of
    * freedom at tips, contacts that name a tip, a chain above it and a limb outside the chain.
    * \throws KinematicsException naming the first problem.
    */
  void
  validate () const;
};

/** \brief A copy of \a body with every limb length and radius scaled by a factor in
  * [1 - amount, 1 + amount] drawn from \a seed; left and right limbs (names starting with
  * "left_"/"right_") get the same factors so the body stays symmetric. Rest positions, radii
  * and contact geometry follow; joint limits are unchanged. \a amount must lie in [0, 0.2].
  */
BodyModel
varyProportions (const BodyModel& body, std::uint64_t seed, double amount);

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
