#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>
#include <pcl/kinematics/synthetic/body_model.h>
#include <pcl/kinematics/synthetic/body_pose.h>

#include <memory>
#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief Linear blend skinning of a template surface made in a body's rest pose: every vertex
  * follows a weighted mean of the rigid motions of the limbs near it, so that one connectivity
  * serves every frame and vertex correspondence across frames is known.
  *
  * Weights fall off smoothly with the distance to each limb's own surface: w_b =
  * exp(-(d_b - d_min) / sigma), sigma = 0.3 x the vertex's distance to the nearest limb's axis
  * (about the local limb radius), keeping the strongest \a influences limbs, normalised.
  */
class LinearBlendSkinning
{
public:
  using Ptr = std::shared_ptr<LinearBlendSkinning>;
  using ConstPtr = std::shared_ptr<const LinearBlendSkinning>;

  /** \brief Skinning weights of \a rest_vertices, a surface of \a body in its rest pose.
    * \throws KinematicsException for an invalid body or \a influences < 1.
    */
  LinearBlendSkinning (const BodyModel& body, const Vertices& rest_vertices, int influences = 4);

  /** \brief The template vertices moved to the pose \a posed. */
  Vertices
  deform (const PosedBody& posed) const;

  /** \brief Per vertex, the (bone, weight) pairs, weights summing to 1 (bone b ends at joint b + 1). */
  const std::vector<std::vector<std::pair<int, double>>>&
  weights () const { return weights_; }

  /** \brief Per vertex, the bone of largest weight (the nearest limb in the rest pose). */
  const std::vector<int>&
  dominantBones () const { return dominant_; }

private:
  std::vector<int> parent_of_bone_;  // the joint whose frame moves bone b
  Vertices rest_vertices_;
  std::vector<std::vector<std::pair<int, double>>> weights_;
  std::vector<int> dominant_;
};

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
