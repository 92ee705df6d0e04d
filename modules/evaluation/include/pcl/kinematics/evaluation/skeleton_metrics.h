#pragma once

// The building blocks of the figures of ../shared/EVALUATION.md, one function per rule, so that
// each can be checked on its own. SkeletonEvaluator puts them together.

#include <pcl/kinematics/common/interval.h>
#include <pcl/kinematics/common/skeleton.h>

#include <vector>

namespace pcl {
namespace kinematics {
namespace evaluation {

/** \brief True when joint \a j has a parent and at least one child (neither root nor tip). */
bool
isInteriorJoint (const Skeleton& skeleton, int j);

/** \brief How much the angle between p - j and c - j varies over the frames, in degrees
  * (largest minus smallest), where j is \a joint, p its parent and c its child \a child.
  *
  * Frames where p, j or c is unknown, or where p or c coincides with j (the angle is undefined
  * there), are skipped; with fewer than two usable frames the range is 0.
  */
double
bendAngleRange (const Skeleton& skeleton, int joint, int child);

/** \brief The ground-truth joints that count (EVALUATION.md, 1.), in increasing id order.
  *
  * Only interior joints (isInteriorJoint()) can count. When \a truth has `articulated` flags, an
  * interior joint counts exactly when its flag is true; otherwise it counts when
  * bendAngleRange() exceeds \a bend_threshold_degrees for some child.
  */
std::vector<int>
countedTruthJoints (const Skeleton& truth, double bend_threshold_degrees = 10.0);

/** \brief The estimated joints that count (EVALUATION.md, 2.): those with two or more bones,
  * in increasing id order.
  */
std::vector<int>
countedEstimateJoints (const Skeleton& estimate);

/** \brief Mean over the frames where both positions are known of |a(joint_a, f) - b(joint_b, f)|
  * (the matching cost of EVALUATION.md, 3.), in the skeletons' units; +infinity when no frame
  * has both. Frames beyond the shorter skeleton are ignored (the evaluator checks the counts).
  */
double
meanJointDistance (const Skeleton& a, int joint_a, const Skeleton& b, int joint_b);

/** \brief Coefficient of variation of the length of each bone of \a skeleton over the frames:
  * population standard deviation / mean of the distance between the bone's two joints, as a
  * fraction (not percent), over the frames where both joints are known; NaN where fewer than
  * two such frames exist or the mean length is 0 (the ratio is undefined there).
  * \return one value per entry of skeleton.bones
  */
std::vector<double>
boneLengthVariations (const Skeleton& skeleton);

/** \brief `bone_length_cv` of EVALUATION.md: the mean of boneLengthVariations() over the bones
  * where it is defined, in percent; NaN when it is defined for no bone.
  */
double
boneLengthCv (const Skeleton& skeleton);

/** \brief How well estimated interval starts find the ground truth's topology changes. */
struct IntervalScore
{
  /** \brief `interval_hits`: hit_changes / all changes; NaN when there are no changes. */
  double hits = 0.0;
  /** \brief The changes that have an estimated interval start within the tolerance. */
  std::vector<int> hit_changes;
  /** \brief Estimated interval starts farther than the tolerance from every change; their
    * count is `interval_false`.
    */
  std::vector<int> false_starts;
};

/** \brief Scores the starts of \a estimated against \a changes (EVALUATION.md, 4.).
  *
  * Only the starts of the second and later intervals are compared: the first interval always
  * begins at frame 0, the start of the sequence, which is no detected change (a change is a
  * frame f >= 1 that differs from f - 1). One start may hit several changes.
  * \param[in] estimated the estimate's intervals, in order
  * \param[in] changes the ground truth's topology_changes
  * \param[in] tolerance a start within this many frames of a change (|start - change| <= it)
  *            hits the change
  */
IntervalScore
scoreIntervals (const std::vector<Interval>& estimated, const std::vector<int>& changes,
                int tolerance = 2);

}  // namespace evaluation
}  // namespace kinematics
}  // namespace pcl
