#pragma once

#include <pcl/kinematics/common/skeleton.h>

#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Per-frame joint positions, positions[f][j] empty where unknown (as in Skeleton). */
using JointTracks = std::vector<std::vector<Skeleton::Position>>;

/** \brief How much the distance between joints \a a and \a b varies over the frames where
  * both are known: its standard deviation divided by its mean (0 for a rigid link). Infinite
  * when they are known together in fewer than two frames.
  */
double
lengthVariation (const JointTracks& tracks, int a, int b);

/** \brief Section 6.3.2: the redundant bones at branch points removed by a minimum spanning
  * tree of the candidate bones, each weighted by lengthVariation () — a real bone keeps its
  * length, a shortcut between two limbs does not.
  * \param[in] joint_count number of joints
  * \param[in] candidates candidate bones as joint pairs
  * \param[in] tracks joint positions per frame
  * \param[in] root the joint that becomes the root
  * \return parent of every joint in the tree (-1 for the root)
  * \throws KinematicsException when the candidates do not connect every joint, naming one
  *         that is cut off, or an index is out of range.
  */
std::vector<int>
spanningTreeByLengthVariation (int joint_count, const std::vector<std::pair<int, int>>& candidates,
                               const JointTracks& tracks, int root);

}  // namespace kinematics
}  // namespace pcl
