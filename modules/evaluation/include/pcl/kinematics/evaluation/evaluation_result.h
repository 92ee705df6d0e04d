#pragma once

#include <limits>
#include <vector>

namespace pcl {
namespace kinematics {
namespace evaluation {

/** \brief One pair of the optimal assignment of estimated to ground-truth joints. */
struct JointMatch
{
  /** \brief Id of the estimated joint. */
  int estimate = -1;
  /** \brief Id of the ground-truth joint. */
  int truth = -1;
  /** \brief Matching cost (mean distance over the frames where both are known), in percent of
    * the scale s; +infinity when no frame has both positions.
    */
  double error = 0.0;
};

/** \brief The figures of ../shared/EVALUATION.md for one estimate against one ground truth,
  * with what they were computed from (for a readable report).
  *
  * A figure whose denominator is empty is NaN ("undefined"), never 0: `joint_error_mean` and
  * `joint_error_max` without a matched pair, `recall` without a counted ground-truth joint,
  * `precision` without a counted estimated joint, `bone_length_cv` without a bone whose length
  * is known in two frames, `interval_hits` without a topology change in the ground truth.
  */
struct EvaluationResult
{
  /** \brief `joint_error_mean`: mean matched cost, percent of s (the headline figure). */
  double joint_error_mean = std::numeric_limits<double>::quiet_NaN ();
  /** \brief `joint_error_max`: largest matched cost, percent of s. */
  double joint_error_max = std::numeric_limits<double>::quiet_NaN ();
  /** \brief `recall`: matched / counted ground-truth joints. */
  double recall = std::numeric_limits<double>::quiet_NaN ();
  /** \brief `precision`: matched / counted estimated joints. */
  double precision = std::numeric_limits<double>::quiet_NaN ();
  /** \brief `bone_length_cv`: mean over the estimate's bones of std / mean length, percent. */
  double bone_length_cv = std::numeric_limits<double>::quiet_NaN ();
  /** \brief `interval_hits`: fraction of the topology changes with an estimated interval start
    * within the tolerance (2 frames).
    */
  double interval_hits = std::numeric_limits<double>::quiet_NaN ();
  /** \brief `interval_false`: estimated interval starts (after frame 0) farther than the
    * tolerance from every topology change.
    */
  int interval_false = 0;

  /** \brief The scale s the distances were divided by, in input units. */
  double scale = 0.0;
  /** \brief Ground-truth joints that count, increasing ids. */
  std::vector<int> counted_truth;
  /** \brief Estimated joints that count, increasing ids. */
  std::vector<int> counted_estimate;
  /** \brief The kept pairs of the optimal assignment, by increasing truth id. */
  std::vector<JointMatch> matches;
  /** \brief Pairs of the optimal assignment dropped for a cost above the match distance, by
    * increasing truth id.
    */
  std::vector<JointMatch> dropped;
  /** \brief All topology changes of the ground truth. */
  std::vector<int> topology_changes;
  /** \brief The topology changes that an estimated interval start hit. */
  std::vector<int> hit_changes;
  /** \brief The estimated interval starts counted by `interval_false`. */
  std::vector<int> false_starts;
};

}  // namespace evaluation
}  // namespace kinematics
}  // namespace pcl
