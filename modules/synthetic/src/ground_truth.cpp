#include <pcl/kinematics/synthetic/ground_truth.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace kinematics {
namespace synthetic {

double
jointAngle (const Skeleton& skeleton, int frame, int joint, int child)
{
  const int parent = skeleton.joints[joint].parent;
  const auto& positions = skeleton.positions[frame];
  if (parent < 0 || !positions[joint] || !positions[parent] || !positions[child])
    return std::numeric_limits<double>::quiet_NaN ();
  const Eigen::Vector3d to_parent = *positions[parent] - *positions[joint];
  const Eigen::Vector3d to_child = *positions[child] - *positions[joint];
  const double norms = to_parent.norm () * to_child.norm ();
  if (!(norms > 0.0))
    return std::numeric_limits<double>::quiet_NaN ();
  const double cosine = std::clamp (to_parent.dot (to_child) / norms, -1.0, 1.0);
  return std::acos (cosine) * 180.0 / M_PI;
}

double
jointBendRange (const Skeleton& skeleton, int joint)
{
  if (skeleton.joints[joint].parent < 0)
    return 0.0;
  double range = 0.0;
  for (int child : skeleton.children (joint))
  {
    double lo = std::numeric_limits<double>::infinity ();
    double hi = -std::numeric_limits<double>::infinity ();
    for (int f = 0; f < skeleton.frameCount (); ++f)
    {
      const double angle = jointAngle (skeleton, f, joint, child);
      if (std::isnan (angle))
        continue;
      lo = std::min (lo, angle);
      hi = std::max (hi, angle);
    }
    if (hi >= lo)
      range = std::max (range, hi - lo);
  }
  return range;
}

std::vector<bool>
articulatedJoints (const Skeleton& skeleton, double min_bend_degrees)
{
  std::vector<bool> articulated (skeleton.joints.size (), false);
  for (int j = 0; j < skeleton.jointCount (); ++j)
    articulated[j] = jointBendRange (skeleton, j) > min_bend_degrees;
  return articulated;
}

std::vector<int>
topologyChanges (const MeshSequence& frames)
{
  std::vector<int> changes;
  for (int f = 1; f < frames.size (); ++f)
  {
    const MeshTopology& before = frames[f - 1].topology ();
    const MeshTopology& now = frames[f].topology ();
    if (now.componentCount () != before.componentCount () ||
        now.eulerCharacteristic () != before.eulerCharacteristic ())
      changes.push_back (f);
  }
  return changes;
}

std::vector<Interval>
intervalsFromChanges (const std::vector<int>& changes, int frame_count)
{
  std::vector<Interval> intervals;
  int begin = 0;
  for (int change : changes)
  {
    if (change <= begin || change >= frame_count)
      continue;
    intervals.push_back ({begin, change - 1});
    begin = change;
  }
  if (frame_count > 0)
    intervals.push_back ({begin, frame_count - 1});
  return intervals;
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
