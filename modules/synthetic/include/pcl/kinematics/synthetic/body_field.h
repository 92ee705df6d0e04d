#pragma once

#include <pcl/kinematics/synthetic/body_model.h>
#include <pcl/kinematics/synthetic/body_pose.h>
#include <pcl/kinematics/synthetic/iso_surface.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief A round cone: the convex hull of a sphere of radius \a ra at \a a and one of radius
  * \a rb at \a b, with its exact signed distance.
  */
class RoundCone
{
public:
  /** \brief Creates the cone; when one sphere contains the other it is that sphere. */
  RoundCone (const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb);

  /** \brief Exact signed distance from \a p to the surface (negative inside). */
  double
  distance (const Eigen::Vector3d& p) const;

  /** \brief Axis-aligned bounding box of the solid. */
  Eigen::AlignedBox3d
  bounds () const;

private:
  Eigen::Vector3d a_, b_, ba_;
  double ra_, rb_;
  double l2_ = 0.0, rr_ = 0.0, a2_ = 0.0, il2_ = 0.0;
  bool sphere_only_ = false;
};

/** \brief The signed distance field of a posed body: every limb a generalized cylinder (a
  * chain of round cones along its bone), all limbs joined by a smooth minimum.
  *
  * The smooth minimum is -k log(sum_i exp(-d_i / k)) with k = BodyModel::blend: symmetric in the
  * limbs, equal to the plain minimum where one limb is nearer than the others by several k, and
  * at most k log 2 below it where two limbs meet, which rounds the joints.
  */
class BodyField
{
public:
  /** \brief The field of \a body in the pose \a posed. */
  BodyField (const BodyModel& body, const PosedBody& posed);

  /** \brief Number of limbs (= BodyModel::boneCount ()). */
  int
  boneCount () const { return static_cast<int> (bones_.size ()); }

  /** \brief Signed distance from \a p to limb \a bone alone (bone b ends at joint b + 1). */
  double
  boneDistance (int bone, const Eigen::Vector3d& p) const;

  /** \brief The smooth union of all limbs at \a p. */
  double
  distance (const Eigen::Vector3d& p) const;

  /** \brief The limb whose own surface is nearest to \a p (smallest boneDistance). */
  int
  nearestBone (const Eigen::Vector3d& p) const;

  /** \brief Axis-aligned bounding box of limb \a bone. */
  const Eigen::AlignedBox3d&
  boneBounds (int bone) const { return bone_bounds_[bone]; }

  /** \brief Axis-aligned bounding box of the whole body. */
  Eigen::AlignedBox3d
  bounds () const;

  /** \brief The smooth-union blend radius. */
  double
  blend () const { return blend_; }

  /** \brief Samples the field into \a grid, evaluating each limb only within \a band of its
    * bounding box; samples farther than \a band from every limb get the value \a band.
    * Values are exact (up to the smooth union) wherever |value| < band.
    */
  void
  sample (ScalarGrid& grid, double band) const;

private:
  std::vector<std::vector<RoundCone>> bones_;
  std::vector<Eigen::AlignedBox3d> bone_bounds_;
  double blend_;
};

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
