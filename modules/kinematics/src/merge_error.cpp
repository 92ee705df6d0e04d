#include <pcl/kinematics/kinematics/merge_error.h>

#include <numeric>

namespace pcl {
namespace kinematics {

double
selfError (const Vertices& from, const Vertices& to, const std::vector<int>& annulus,
           const RigidMotion& own_motion)
{
  // Eq. (9): self-error, e (V^k (t), V^k (t + 1)) under the annulus' own rigid motion.
  return sumOfResidualNorms (own_motion, from, to, annulus);
}

double
castError (const Vertices& from, const Vertices& to, const std::vector<int>& annulus,
           const RigidMotion& cluster_motion)
{
  // Eq. (10): cast-error, the annulus' own vertices moved by the adjacent cluster's motion.
  return sumOfResidualNorms (cluster_motion, from, to, annulus);
}

double
mergeError (double cast_error, double self_error, double floor)
{
  // Eq. (11): merge-error = cast / self, both raised by the noise floor. With no floor and
  // nothing to measure (an empty annulus) there is no evidence either way: 1, a perfect merge.
  if (cast_error + floor <= 0.0 && self_error + floor <= 0.0)
    return 1.0;
  return (cast_error + floor) / (self_error + floor);
}

double
averagedMergeError (const std::vector<double>& merge_errors)
{
  if (merge_errors.empty ())
    return 1.0;
  // Eq. (12): the mean over the interval. The paper divides by the frame count; there is one
  // merge-error per pair of consecutive frames, so this divides by the number of pairs.
  return std::accumulate (merge_errors.begin (), merge_errors.end (), 0.0) /
         static_cast<double> (merge_errors.size ());
}

}  // namespace kinematics
}  // namespace pcl
