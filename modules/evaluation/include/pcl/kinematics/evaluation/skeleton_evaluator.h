#pragma once

#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/evaluation/evaluation_result.h>

#include <memory>

namespace pcl {
namespace kinematics {
namespace evaluation {

/** \brief Scores an estimated kinematic structure against a ground truth as
  * ../shared/EVALUATION.md defines it.
  *
  * \code
  * pcl::kinematics::evaluation::SkeletonEvaluator evaluator;
  * evaluator.setInputEstimate (estimate);
  * evaluator.setInputTruth (truth);
  * evaluator.setScale (first_frame.boundingBoxDiagonal ());
  * pcl::kinematics::evaluation::EvaluationResult result;
  * evaluator.evaluate (result);
  * \endcode
  */
class SkeletonEvaluator
{
public:
  using Ptr = std::shared_ptr<SkeletonEvaluator>;
  using ConstPtr = std::shared_ptr<const SkeletonEvaluator>;

  /** \brief An evaluator with EVALUATION.md's settings and no input. */
  SkeletonEvaluator () = default;

  /** \brief Sets the estimated skeleton. */
  void
  setInputEstimate (const Skeleton::ConstPtr& estimate) { estimate_ = estimate; }

  /** \brief The estimated skeleton. */
  const Skeleton::ConstPtr&
  getInputEstimate () const { return estimate_; }

  /** \brief Sets the ground-truth skeleton (same sequence, same frame count). */
  void
  setInputTruth (const Skeleton::ConstPtr& truth) { truth_ = truth; }

  /** \brief The ground-truth skeleton. */
  const Skeleton::ConstPtr&
  getInputTruth () const { return truth_; }

  /** \brief Sets the scale s: the diagonal of the axis-aligned bounding box of the input's
    * first frame, in the skeletons' units. No default; must be set (positive, finite).
    */
  void
  setScale (double scale) { scale_ = scale; }

  /** \brief The scale s (0 until set). */
  double
  getScale () const { return scale_; }

  /** \brief Sets the largest matching cost kept, as a fraction of s; assigned pairs above it
    * are dropped. Default 0.05 (5% of s, EVALUATION.md).
    */
  void
  setMaxMatchDistance (double fraction) { max_match_distance_ = fraction; }

  /** \brief The largest matching cost kept, as a fraction of s. */
  double
  getMaxMatchDistance () const { return max_match_distance_; }

  /** \brief Sets the bend threshold: without `articulated` flags, an interior ground-truth
    * joint counts when its angle varies by more than this, in degrees. Default 10.
    */
  void
  setBendAngleThreshold (double degrees) { bend_angle_threshold_ = degrees; }

  /** \brief The bend angle threshold, in degrees. */
  double
  getBendAngleThreshold () const { return bend_angle_threshold_; }

  /** \brief Sets the interval tolerance: an estimated interval start within this many frames
    * of a topology change hits it. Default 2.
    */
  void
  setIntervalTolerance (int frames) { interval_tolerance_ = frames; }

  /** \brief The interval tolerance, in frames. */
  int
  getIntervalTolerance () const { return interval_tolerance_; }

  /** \brief Computes every figure.
    * \param[out] result the figures, the counted joints and the matching
    * \throws KinematicsException when an input is missing or invalid (the message says
    *         whether the estimate or the ground truth), the frame counts differ, or a setting
    *         is out of range
    */
  void
  evaluate (EvaluationResult& result) const;

private:
  Skeleton::ConstPtr estimate_;
  Skeleton::ConstPtr truth_;
  double scale_ = 0.0;
  double max_match_distance_ = 0.05;
  double bend_angle_threshold_ = 10.0;
  int interval_tolerance_ = 2;
};

/** \brief Every figure of EVALUATION.md for \a estimate against \a truth at scale \a scale,
  * with the default settings of SkeletonEvaluator.
  * \throws KinematicsException as SkeletonEvaluator::evaluate()
  */
EvaluationResult
evaluateSkeleton (const Skeleton& estimate, const Skeleton& truth, double scale);

}  // namespace evaluation
}  // namespace kinematics
}  // namespace pcl
