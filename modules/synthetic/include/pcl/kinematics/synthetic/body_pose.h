#pragma once

#include <pcl/kinematics/synthetic/body_model.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief The configuration of a body in one frame: the root's placement and every joint's
  * degree-of-freedom angles.
  */
struct BodyPose
{
  /** \brief Translation of the root from its rest position. */
  Eigen::Vector3d root_translation = Eigen::Vector3d::Zero ();
  /** \brief Rotation of the whole body about the root's rest position. */
  Eigen::Matrix3d root_rotation = Eigen::Matrix3d::Identity ();
  /** \brief angles[j][k]: angle of degree of freedom k of joint j (radians). */
  std::vector<std::vector<double>> angles;
};

/** \brief A posed body: where every joint is, and the rigid motion of every joint's frame.
  *
  * transforms[j] maps rest coordinates to posed coordinates for everything that moves with
  * joint j's frame, x -> positions[j] + R (x - rest_position[j]); the limb ending at joint c
  * moves with the frame of its parent, transforms[parent(c)].
  */
struct PosedBody
{
  /** \brief Posed position of every joint. */
  std::vector<Eigen::Vector3d> positions;
  /** \brief Rest-to-posed rigid motion of every joint's frame. */
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> transforms;
};

/** \brief The rest pose of \a body: no root motion, every angle 0. */
BodyPose
restPose (const BodyModel& body);

/** \brief Rotation of joint \a j for the angles of \a pose: the product of its degrees of
  * freedom's rotations in order.
  */
Eigen::Matrix3d
jointRotation (const BodyModel& body, const BodyPose& pose, int j);

/** \brief Forward kinematics: the joint positions and frames of \a body in \a pose.
  * Limbs are rigid, so every bone keeps its rest length exactly.
  * \throws KinematicsException when \a pose does not match \a body.
  */
PosedBody
poseBody (const BodyModel& body, const BodyPose& pose);

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
