#pragma once

#include <pcl/kinematics/common/skeleton.h>

#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Per-frame joint positions, positions[f][j] empty where unknown (as in Skeleton). */
using JointTracks = std::vector<std::vector<Skeleton::Position>>;

/** \brief How much the distance between joints \a a and \a b varies over the frames where
  * both are known: its standard deviation, in the units of the positions (0 for a rigid
  * link). Infinite when they are known together in fewer than two frames.
  *
  * Not divided by the mean length: a measured joint is off by about the same distance whatever
  * its bones, so a relative variation makes a long link look steadier than a short one of the
  * same part, and the tree takes links that cross a rigid part from end to end (the crane's
  * trunk, the horse's belly; doc/kinematics.md, "The tree's weights").
  */
double
lengthVariation (const JointTracks& tracks, int a, int b);

/** \brief Mean distance between joints \a a and \a b over the frames where both are known;
  * infinite when they never are.
  */
double
meanJointDistance (const JointTracks& tracks, int a, int b);

/** \brief The pairs of joints that are one joint measured twice, beyond the paper: mean
  * distance (meanJointDistance ()) below \a radius. Overlapping cones cut one joint into two
  * non-rigid areas a little apart, which share too few vertices to be united as areas.
  * Nearest pairs first, each joint in at most one pair, so that a chain of joints each near
  * the next (a short segment's two ends) is not collapsed into one.
  * \return the pairs (a < b), nearest first
  */
std::vector<std::pair<int, int>>
coincidentJoints (const JointTracks& tracks, double radius);

/** \brief Where the candidate \a bones leave the joints that are not tips in several groups (a
  * body part whose joints no rigid area links to the rest), links the nearest pair of joints of
  * two groups, until one group is left, so that spanningTreeByLengthVariation () spans every
  * joint. Tips are never linked this way: a tip hangs from its own limb.
  *
  * Nearest by meanJointDistance (). Two joints that no frame measures together (one seen only
  * before a contact, the other only after it) are linked only where no pair of the two groups
  * shares a frame, and then by the distance between their positions in the two frames nearest
  * in time.
  * \param[in] tracks joint positions per frame
  * \param[in] is_tip per joint, whether it is the tip of a limb
  * \param[in,out] bones candidate bones as joint pairs; the links are appended
  */
void
bridgeJointGroups (const JointTracks& tracks, const std::vector<bool>& is_tip, std::vector<std::pair<int, int>>& bones);

/** \brief Section 6.3.2: the redundant bones at branch points removed by a minimum spanning
  * tree of the candidate bones, each weighted by lengthVariation () — a real bone keeps its
  * length, a shortcut between two limbs does not.
  * \param[in] joint_count number of joints
  * \param[in] candidates candidate bones as joint pairs
  * \param[in] tracks joint positions per frame
  * \param[in] root the joint that becomes the root
  * \param[in] is_tip per joint, whether it is the tip of a limb (empty: none is). A tip ends
  *            its limb, as section 6.3.1's leaf bones make it: the tree spans the other joints
  *            first, then hangs each tip from its steadiest candidate to one of them, or from a
  *            joint that ends that tree and lies nearer the tip than that candidate's joint (a
  *            wrist rather than the elbow, which would leave the wrist an end that no part
  *            continues). Across intervals a tip gathers several candidates (during a contact
  *            its leaf bone may reach the part it touches), and a plain spanning tree could
  *            pass through it.
  * \return parent of every joint in the tree (-1 for the root)
  * \throws KinematicsException when the candidates do not connect every joint, naming one
  *         that is cut off, or an index is out of range.
  */
std::vector<int>
spanningTreeByLengthVariation (int joint_count, const std::vector<std::pair<int, int>>& candidates,
                               const JointTracks& tracks, int root, const std::vector<bool>& is_tip = {});

/** \brief The range of the angle at joint \a j between its bones to \a a and \a b over the
  * frames where all three are known: the (1 - \a trim) minus the \a trim quantile, in degrees
  * (by default the 95th minus the 5th percentile, so that a few badly measured frames do not
  * make a straight joint bend; 0: the whole range, for exact measurements). Infinite when they
  * are known together in fewer than two frames.
  * \throws KinematicsException when \a trim is not in [0, 0.5).
  */
double
boneAngleRange (const JointTracks& tracks, int j, int a, int b, double trim = 0.05);

/** \brief The mean over the frames of the angle at joint \a j between its bones to \a a and
  * \a b, in degrees (180: in line); NaN when they are never known together.
  */
double
meanBoneAngle (const JointTracks& tracks, int j, int a, int b);

/** \brief Default mean bone angle from which removeStraightJoints () reads a joint as in line. */
constexpr double kDefaultStraightMeanAngle = 150.0;

/** \brief Default running-median window of removeStraightJoints (): motion is smooth over a few
  * frames, the measurement noise of joint positions is not (on noisy point clouds the per-frame
  * jitter alone made cuts inside a shin "bend" 9-11 degrees). */
constexpr int kDefaultBendMedianFrames = 5;

/** \brief Removes from a tree the joints that do not articulate, beyond the paper: an interior
  * joint whose bone angle, smoothed over time by a running median of \a median_frames frames,
  * has a trimmed range (boneAngleRange ()'s) below \a min_range degrees and that is either
  * inside one limb (it carries a \a limb number >= 0, and each of its two tree neighbours the
  * same number or -1, the trunk's) or, wherever it lies, in line with its neighbours
  * (meanBoneAngle () at least \a min_mean_angle). Such a joint is the middle of one rigid
  * segment (a non-rigid area that the noise of Step II's alignment put there), and its bones
  * become one. A joint off the limbs at a corner of the tree (a hip off the pelvis, an arm's
  * base off an octopus' body) is kept however little it bends: it is where two parts meet. The
  * straightest joint goes first and the others are tested again on the contracted tree. Tips,
  * the root and branch points are never removed.
  * \param[in] tracks joint positions per frame
  * \param[in] limb per joint, the limb (cone track) it lies on, or -1
  * \param[in] is_tip per joint, whether it is a tip (never removed)
  * \param[in,out] parent the tree (-1 for the root); a removed joint's children take its parent
  *                and it gets parent -2
  * \param[in] min_range degrees; 0 removes nothing
  * \param[in] trim the quantiles of boneAngleRange ()
  * \param[in] min_mean_angle degrees; above 180 only joints inside one limb go
  * \param[in] median_frames the running median's window over the frames where the angle is
  *            known (1: the angles as measured, for exact measurements)
  * \return the number of joints removed
  */
int
removeStraightJoints (const JointTracks& tracks, const std::vector<int>& limb, const std::vector<bool>& is_tip,
                      std::vector<int>& parent, double min_range, double trim = 0.05,
                      double min_mean_angle = kDefaultStraightMeanAngle, int median_frames = kDefaultBendMedianFrames);

/** \brief Unites the two ends of every tree bone shorter than \a min_length when neither is a
  * tip, beyond the paper. Step III cannot place two joints much nearer than the width of an
  * annulus (1/40 of the largest leaf distance, about 2.5% of the diagonal on a human), so such a
  * bone joins one joint measured twice: two areas of overlapping cones, or of two intervals,
  * each with its own joint a little apart. One copy counts as a false joint beside the true
  * one. The shortest bone goes first: its parent end stays, takes the other's children and
  * moves to the mean of the two tracks (in a frame where only one is known, to that one).
  * \param[in,out] tracks joint positions per frame
  * \param[in] is_tip per joint, whether it is a tip (never united)
  * \param[in,out] parent the tree (-1 for the root); a united child gets parent -2
  * \param[in] min_length in the units of the positions; 0 unites nothing
  * \return the united pairs as (removed child, kept parent), in the order united
  */
std::vector<std::pair<int, int>>
uniteShortBones (JointTracks& tracks, const std::vector<bool>& is_tip, std::vector<int>& parent, double min_length);

}  // namespace kinematics
}  // namespace pcl
