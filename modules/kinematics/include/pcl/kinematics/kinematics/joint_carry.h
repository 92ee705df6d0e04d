#pragma once

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/kinematics/joint_tree.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief How far round a joint the surface that carries it reaches (carryThroughInterval ()),
  * as a fraction of the bounding-box diagonal beyond the vertex nearest the joint: about a
  * limb's radius, so that the vertices are the ring or cap of the limb round the joint. */
constexpr double kJointCarryReach = 0.03;

/** \brief Where \a point, a joint in frame \a from of \a interval (an index into its frames),
  * is in every frame of the interval when the surface round it carries it rigidly: the
  * vertices within kJointCarryReach of the diagonal beyond the vertex nearest the point, moved
  * from frame \a from to each frame by their least-squares rigid motion (fitRigidMotion ()).
  * Beyond the paper. A joint inside a limb moves with the ring of the limb round it; where that
  * ring bends with the joint, its rigid fit is the mean motion of the two sides.
  * \return positions[i]: in frame interval.interval.begin + i
  * \throws KinematicsException when \a from is not a frame of the interval
  */
std::vector<Eigen::Vector3d>
carryThroughInterval (const AlignedInterval& interval, const Eigen::Vector3d& point, int from);

/** \brief Where \a point, a joint in the last frame of \a interval (\a forward) or its first,
  * is one frame later (earlier), just outside the interval: the motion of the surface round it
  * (as carryThroughInterval () chooses it) over the interval's last (first) two frames, applied
  * once more. The next interval's surface has other vertices, so the motion across the boundary
  * can only be continued; for a part that moves steadily this is exact. An interval of one
  * frame leaves \a point where it is.
  */
Eigen::Vector3d
stepOutOfInterval (const AlignedInterval& interval, const Eigen::Vector3d& point, bool forward);

/** \brief Fills \a tracks, for every joint but the tips, through each interval in which it is
  * unknown in every frame, by carryThroughInterval () from where stepOutOfInterval () takes it
  * from the frame next to that interval: forward from earlier intervals first, then backward
  * from later ones. Beyond the paper. Contact cuts a sequence into intervals too short for
  * every joint to bend in each, and a joint that an interval does not measure would otherwise
  * be inferred from the fixed-length skeleton's smoothness alone over the whole interval,
  * which cannot follow the body for more than a few frames (a quadruped's shoulder drifted 12%
  * of the diagonal from where it was).
  * Tips, hidden where a contact hides them, keep their own inference (BoneLengthOptimizer).
  * \param[in] intervals the intervals, contiguous, covering the frames of \a tracks
  * \param[in] is_tip per joint, whether it is a tip (never filled)
  * \param[in,out] tracks joint positions per frame
  * \return filled[f][j]: whether tracks[f][j] was filled here
  * \throws KinematicsException when the intervals do not cover the frames of \a tracks one
  *         after the other, or \a is_tip does not have one flag per joint
  */
std::vector<std::vector<bool>>
carryJointsThroughUnmeasuredIntervals (const std::vector<AlignedInterval::ConstPtr>& intervals,
                                       const std::vector<bool>& is_tip, JointTracks& tracks);

}  // namespace kinematics
}  // namespace pcl
