#include <pcl/kinematics/evaluation/skeleton_metrics.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace pcl {
namespace kinematics {
namespace evaluation {
namespace {

constexpr double kRadiansToDegrees = 180.0 / EIGEN_PI;

/** The angle between \a a and \a b in radians, in [0, pi]; atan2 keeps it accurate near 0 and
  * pi, where acos of the normalised dot product loses digits.
  */
double
angleBetween (const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2 (a.cross (b).norm (), a.dot (b));
}

bool
bendsAtSomeChild (const Skeleton& truth, int joint, double bend_threshold_degrees)
{
  for (const int child : truth.children (joint))
    if (bendAngleRange (truth, joint, child) > bend_threshold_degrees)
      return true;
  return false;
}

}  // namespace

bool
isInteriorJoint (const Skeleton& skeleton, int j)
{
  return skeleton.joints[j].parent >= 0 && !skeleton.children (j).empty ();
}

double
bendAngleRange (const Skeleton& skeleton, int joint, int child)
{
  const int parent = skeleton.joints[joint].parent;
  if (parent < 0)
    return 0.0;
  double smallest = std::numeric_limits<double>::infinity ();
  double largest = -std::numeric_limits<double>::infinity ();
  for (const auto& frame : skeleton.positions)
  {
    if (!frame[parent] || !frame[joint] || !frame[child])
      continue;
    const Eigen::Vector3d to_parent = *frame[parent] - *frame[joint];
    const Eigen::Vector3d to_child = *frame[child] - *frame[joint];
    if (to_parent.squaredNorm () == 0.0 || to_child.squaredNorm () == 0.0)
      continue;
    const double angle = angleBetween (to_parent, to_child) * kRadiansToDegrees;
    smallest = std::min (smallest, angle);
    largest = std::max (largest, angle);
  }
  return largest > smallest ? largest - smallest : 0.0;
}

std::vector<int>
countedTruthJoints (const Skeleton& truth, double bend_threshold_degrees)
{
  // EVALUATION.md, 1.: tips and the root never count; the articulated flags, where given,
  // replace the bending test among the interior joints.
  const bool flags_given = !truth.articulated.empty ();
  std::vector<int> counted;
  for (int j = 0; j < truth.jointCount (); ++j)
  {
    if (!isInteriorJoint (truth, j))
      continue;
    const bool counts = flags_given ? static_cast<bool> (truth.articulated[j])
                                    : bendsAtSomeChild (truth, j, bend_threshold_degrees);
    if (counts)
      counted.push_back (j);
  }
  return counted;
}

std::vector<int>
countedEstimateJoints (const Skeleton& estimate)
{
  std::vector<int> counted;
  for (int j = 0; j < estimate.jointCount (); ++j)
    if (estimate.degree (j) >= 2)
      counted.push_back (j);
  return counted;
}

double
meanJointDistance (const Skeleton& a, int joint_a, const Skeleton& b, int joint_b)
{
  const int frames = std::min (a.frameCount (), b.frameCount ());
  double sum = 0.0;
  int known = 0;
  for (int f = 0; f < frames; ++f)
  {
    const Skeleton::Position& pa = a.positions[f][joint_a];
    const Skeleton::Position& pb = b.positions[f][joint_b];
    if (!pa || !pb)
      continue;
    sum += (*pa - *pb).norm ();
    ++known;
  }
  return known > 0 ? sum / known : std::numeric_limits<double>::infinity ();
}

std::vector<double>
boneLengthVariations (const Skeleton& skeleton)
{
  std::vector<double> variations;
  variations.reserve (skeleton.bones.size ());
  for (const SkeletonBone& bone : skeleton.bones)
  {
    std::vector<double> lengths;
    for (const auto& frame : skeleton.positions)
      if (frame[bone.parent] && frame[bone.child])
        lengths.push_back ((*frame[bone.parent] - *frame[bone.child]).norm ());
    double variation = std::numeric_limits<double>::quiet_NaN ();
    if (lengths.size () >= 2)
    {
      double mean = 0.0;
      for (const double length : lengths)
        mean += length;
      mean /= static_cast<double> (lengths.size ());
      // Two passes (deviations from the mean), not E[x^2] - E[x]^2, which cancels badly when
      // the lengths barely vary, the usual case.
      double squares = 0.0;
      for (const double length : lengths)
        squares += (length - mean) * (length - mean);
      if (mean > 0.0)
        variation = std::sqrt (squares / static_cast<double> (lengths.size ())) / mean;
    }
    variations.push_back (variation);
  }
  return variations;
}

double
boneLengthCv (const Skeleton& skeleton)
{
  double sum = 0.0;
  int defined = 0;
  for (const double variation : boneLengthVariations (skeleton))
  {
    if (std::isnan (variation))
      continue;
    sum += variation;
    ++defined;
  }
  return defined > 0 ? 100.0 * sum / defined : std::numeric_limits<double>::quiet_NaN ();
}

IntervalScore
scoreIntervals (const std::vector<Interval>& estimated, const std::vector<int>& changes,
                int tolerance)
{
  std::vector<int> starts;
  for (std::size_t i = 1; i < estimated.size (); ++i)
    starts.push_back (estimated[i].begin);
  auto within = [tolerance] (int a, int b) { return std::abs (a - b) <= tolerance; };

  IntervalScore score;
  for (const int change : changes)
    if (std::any_of (starts.begin (), starts.end (),
                     [&] (int start) { return within (start, change); }))
      score.hit_changes.push_back (change);
  for (const int start : starts)
    if (std::none_of (changes.begin (), changes.end (),
                      [&] (int change) { return within (start, change); }))
      score.false_starts.push_back (start);
  score.hits = changes.empty () ? std::numeric_limits<double>::quiet_NaN ()
                                : static_cast<double> (score.hit_changes.size ()) /
                                      static_cast<double> (changes.size ());
  return score;
}

}  // namespace evaluation
}  // namespace kinematics
}  // namespace pcl
