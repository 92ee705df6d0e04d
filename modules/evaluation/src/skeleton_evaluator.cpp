#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/evaluation/hungarian.h>
#include <pcl/kinematics/evaluation/skeleton_evaluator.h>
#include <pcl/kinematics/evaluation/skeleton_metrics.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pcl {
namespace kinematics {
namespace evaluation {
namespace {

struct Settings
{
  double scale;
  double max_match_distance;
  double bend_angle_threshold;
  int interval_tolerance;
};

void
validateInput (const Skeleton& skeleton, const std::string& role)
{
  try
  {
    skeleton.validate ();
  }
  catch (const KinematicsException& error)
  {
    throw KinematicsException ("the " + role + " is invalid: " + error.reason (), error.file (),
                               error.frame ());
  }
}

void
checkInputs (const Skeleton& estimate, const Skeleton& truth, const Settings& settings)
{
  if (!std::isfinite (settings.scale) || settings.scale <= 0.0)
    throw KinematicsException ("the scale s must be positive and finite, got " +
                               std::to_string (settings.scale));
  if (!(settings.max_match_distance >= 0.0) || !(settings.bend_angle_threshold >= 0.0) ||
      settings.interval_tolerance < 0)
    throw KinematicsException ("the match distance, bend angle threshold and interval "
                               "tolerance must not be negative");
  validateInput (estimate, "estimate");
  validateInput (truth, "ground truth");
  if (estimate.frameCount () != truth.frameCount ())
    throw KinematicsException ("the estimate has " + std::to_string (estimate.frameCount ()) +
                               " frames and the ground truth " +
                               std::to_string (truth.frameCount ()) +
                               "; both must describe the same sequence");
}

/** Matching costs of EVALUATION.md, 3.: rows are the counted estimated joints, columns the
  * counted ground-truth joints, entries in input units (+infinity where no frame has both).
  */
Eigen::MatrixXd
matchingCosts (const Skeleton& estimate, const std::vector<int>& rows, const Skeleton& truth,
               const std::vector<int>& cols)
{
  Eigen::MatrixXd cost (rows.size (), cols.size ());
  for (std::size_t r = 0; r < rows.size (); ++r)
    for (std::size_t c = 0; c < cols.size (); ++c)
      cost (r, c) = meanJointDistance (estimate, rows[r], truth, cols[c]);
  return cost;
}

/** The Hungarian method needs finite costs. A pair without a common frame cannot be compared,
  * so it gets a cost above the total of all finite pairs: the optimum then uses as few such
  * pairs as it can and, among those choices, minimises the true total. Such pairs are always
  * dropped afterwards.
  */
Eigen::MatrixXd
finiteCosts (const Eigen::MatrixXd& cost)
{
  double finite_total = 0.0;
  for (Eigen::Index i = 0; i < cost.size (); ++i)
    if (std::isfinite (cost.data ()[i]))
      finite_total += cost.data ()[i];
  const double unknown = 1.0 + 2.0 * finite_total;
  return cost.unaryExpr ([unknown] (double c) { return std::isfinite (c) ? c : unknown; });
}

void
matchJoints (const Skeleton& estimate, const Skeleton& truth, const Settings& settings,
             EvaluationResult& result)
{
  const Eigen::MatrixXd cost =
      matchingCosts (estimate, result.counted_estimate, truth, result.counted_truth);
  const std::vector<int> assignment = solveAssignment (finiteCosts (cost));
  // EVALUATION.md, 3.: a pair whose cost exceeds 5% of s is dropped (a cost of exactly 5% stays).
  const double max_cost = settings.max_match_distance * settings.scale;
  for (std::size_t r = 0; r < assignment.size (); ++r)
  {
    if (assignment[r] == kUnassigned)
      continue;
    const double raw = cost (static_cast<Eigen::Index> (r), assignment[r]);
    const JointMatch match{result.counted_estimate[r], result.counted_truth[assignment[r]],
                           100.0 * raw / settings.scale};
    (raw <= max_cost ? result.matches : result.dropped).push_back (match);
  }
  auto by_truth = [] (const JointMatch& a, const JointMatch& b) { return a.truth < b.truth; };
  std::sort (result.matches.begin (), result.matches.end (), by_truth);
  std::sort (result.dropped.begin (), result.dropped.end (), by_truth);
}

double
ratioOrNaN (std::size_t numerator, std::size_t denominator)
{
  return denominator == 0 ? std::numeric_limits<double>::quiet_NaN ()
                          : static_cast<double> (numerator) / static_cast<double> (denominator);
}

EvaluationResult
evaluateWith (const Skeleton& estimate, const Skeleton& truth, const Settings& settings)
{
  checkInputs (estimate, truth, settings);
  EvaluationResult result;
  result.scale = settings.scale;
  result.counted_truth = countedTruthJoints (truth, settings.bend_angle_threshold);
  result.counted_estimate = countedEstimateJoints (estimate);
  matchJoints (estimate, truth, settings, result);

  if (!result.matches.empty ())
  {
    double sum = 0.0;
    double largest = 0.0;
    for (const JointMatch& match : result.matches)
    {
      sum += match.error;
      largest = std::max (largest, match.error);
    }
    result.joint_error_mean = sum / static_cast<double> (result.matches.size ());
    result.joint_error_max = largest;
  }
  result.recall = ratioOrNaN (result.matches.size (), result.counted_truth.size ());
  result.precision = ratioOrNaN (result.matches.size (), result.counted_estimate.size ());
  result.bone_length_cv = boneLengthCv (estimate);

  IntervalScore intervals =
      scoreIntervals (estimate.intervals, truth.topology_changes, settings.interval_tolerance);
  result.interval_hits = intervals.hits;
  result.interval_false = static_cast<int> (intervals.false_starts.size ());
  result.topology_changes = truth.topology_changes;
  result.hit_changes = std::move (intervals.hit_changes);
  result.false_starts = std::move (intervals.false_starts);
  return result;
}

}  // namespace

void
SkeletonEvaluator::evaluate (EvaluationResult& result) const
{
  if (!estimate_ || !truth_)
    throw KinematicsException ("SkeletonEvaluator needs both an estimate and a ground truth");
  result = evaluateWith (*estimate_, *truth_,
                         Settings{scale_, max_match_distance_, bend_angle_threshold_,
                                  interval_tolerance_});
}

EvaluationResult
evaluateSkeleton (const Skeleton& estimate, const Skeleton& truth, double scale)
{
  const SkeletonEvaluator defaults;
  return evaluateWith (estimate, truth,
                       Settings{scale, defaults.getMaxMatchDistance (),
                                defaults.getBendAngleThreshold (),
                                defaults.getIntervalTolerance ()});
}

}  // namespace evaluation
}  // namespace kinematics
}  // namespace pcl
