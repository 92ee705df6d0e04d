#pragma once

#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief A skeleton rig as libigl stores it (and the rigged models passed on with the
  * Sumner-Popovic and Vlasic data sets): the joints' rest positions and the bones between them.
  * With a rig's poses it gives the ground truth of an animation (posedRigSkeleton ()).
  */
struct Rig
{
  /** \brief Rest position of every joint, one row per joint. */
  Vertices joints;
  /** \brief bones[b] = (parent joint, child joint), 0-based, in file order; bone b's transform
    * is block b of a pose's .Tmat file.
    */
  std::vector<std::pair<int, int>> bones;
};

/** \brief One bone's transform in one pose, libigl's 4 x 3 layout: a rest point p goes to
  * [p 1] * T (rows 0-2 the transposed linear part, row 3 the translation).
  */
using BoneTransform = Eigen::Matrix<double, 4, 3>;

/** \brief Parses a TGF skeleton: one line "index x y z" per joint, a line "#", then one line
  * "parent child" per bone with 1-based joint indices (further columns are ignored), optionally
  * a closing "#". The bones must form one tree: every joint but one root has exactly one
  * parent, and every joint is reached from the root.
  * \param[in] text the file's content
  * \param[in] origin the file name for error messages
  * \throws KinematicsException naming \a origin and the line of the first error.
  */
Rig
parseTgf (const std::string& text, const std::string& origin = "<string>");

/** \brief Reads the TGF skeleton file \a path (see parseTgf ()).
  * \throws KinematicsException when the file cannot be read or is not a valid tree.
  */
Rig
readTgf (const std::string& path);

/** \brief Parses one pose's bone transforms: \a bone_count blocks of four rows of three numbers
  * (a libigl .Tmat file), whitespace-separated.
  * \throws KinematicsException naming \a origin when the count of numbers is not 12 per bone or
  * a number is not finite.
  */
std::vector<BoneTransform>
parseBoneTransforms (const std::string& text, int bone_count, const std::string& origin = "<string>");

/** \brief Reads the bone transforms file \a path (see parseBoneTransforms ()). */
std::vector<BoneTransform>
readBoneTransforms (const std::string& path, int bone_count);

/** \brief The ground truth of a posed rig (skeleton-json.md): the rig's tree, bones with their
  * rest lengths, and in frame f every joint carried by pose f's transforms — a bone's child
  * joint by that bone, the root by its first bone. An empty pose is the rest pose. Joints are
  * named "joint_<n>" with n the TGF's 1-based index.
  * \throws KinematicsException when the rig has no bone or a pose has the wrong bone count.
  */
Skeleton
posedRigSkeleton (const Rig& rig, const std::vector<std::vector<BoneTransform>>& poses, const std::string& source);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
