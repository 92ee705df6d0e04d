#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/joint_carry.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <string>

namespace pcl {
namespace kinematics {
namespace {

/** The vertices of \a frame that carry \a point (carryThroughInterval ()). */
std::vector<int>
carryingVertices (const TriangleMesh& frame, const Eigen::Vector3d& point)
{
  const Eigen::VectorXd distances = (frame.vertices ().rowwise () - point.transpose ()).rowwise ().norm ();
  const double reach = distances.minCoeff () + kJointCarryReach * frame.boundingBoxDiagonal ();
  std::vector<int> near;
  for (Eigen::Index v = 0; v < distances.size (); ++v)
    if (distances[v] <= reach)
      near.push_back (static_cast<int> (v));
  return near;
}

bool
unknownThroughout (const JointTracks& tracks, const Interval& interval, std::size_t joint)
{
  for (int f = interval.begin; f <= interval.end; ++f)
    if (tracks[f][joint])
      return false;
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d>
carryThroughInterval (const AlignedInterval& interval, const Eigen::Vector3d& point, int from)
{
  if (from < 0 || from >= interval.frames.size ())
    throw KinematicsException ("carryThroughInterval: frame " + std::to_string (from) + " of an interval of "
                               + std::to_string (interval.frames.size ()) + " frames");
  const TriangleMesh& start = interval.frames[from];
  const std::vector<int> near = carryingVertices (start, point);
  std::vector<Eigen::Vector3d> carried;
  for (int f = 0; f < interval.frames.size (); ++f)
    carried.push_back (fitRigidMotion (start.vertices (), interval.frames[f].vertices (), near).apply (point));
  return carried;
}

Eigen::Vector3d
stepOutOfInterval (const AlignedInterval& interval, const Eigen::Vector3d& point, bool forward)
{
  const int count = interval.frames.size ();
  if (count < 2)
    return point;
  const TriangleMesh& edge = interval.frames[forward ? count - 1 : 0];
  const TriangleMesh& inner = interval.frames[forward ? count - 2 : 1];
  return fitRigidMotion (inner.vertices (), edge.vertices (), carryingVertices (edge, point)).apply (point);
}

std::vector<std::vector<bool>>
carryJointsThroughUnmeasuredIntervals (const std::vector<AlignedInterval::ConstPtr>& intervals,
                                       const std::vector<bool>& is_tip, JointTracks& tracks)
{
  int next = 0;
  for (const AlignedInterval::ConstPtr& interval : intervals)
  {
    if (interval->interval.begin != next || interval->frames.size () != interval->interval.end - next + 1)
      throw KinematicsException ("carryJointsThroughUnmeasuredIntervals: the intervals must follow each other from "
                                 "frame 0, each with one aligned frame per input frame");
    next = interval->interval.end + 1;
  }
  if (next != static_cast<int> (tracks.size ()))
    throw KinematicsException ("carryJointsThroughUnmeasuredIntervals: the intervals cover " + std::to_string (next)
                               + " frames, the tracks " + std::to_string (tracks.size ()));
  for (const std::vector<Skeleton::Position>& frame : tracks)
    if (frame.size () != is_tip.size ())
      throw KinematicsException ("carryJointsThroughUnmeasuredIntervals: " + std::to_string (is_tip.size ())
                                 + " tip flags for " + std::to_string (frame.size ()) + " joints");

  std::vector<std::vector<bool>> filled (tracks.size (), std::vector<bool> (is_tip.size (), false));
  const auto fill = [&] (const AlignedInterval& interval, std::size_t joint, const Eigen::Vector3d& point, int from) {
    const std::vector<Eigen::Vector3d> carried = carryThroughInterval (interval, point, from);
    for (std::size_t i = 0; i < carried.size (); ++i)
    {
      tracks[interval.interval.begin + i][joint] = carried[i];
      filled[interval.interval.begin + i][joint] = true;
    }
  };
  for (std::size_t joint = 0; joint < is_tip.size (); ++joint)
  {
    if (is_tip[joint])
      continue;
    for (std::size_t i = 1; i < intervals.size (); ++i)
    {
      const AlignedInterval& interval = *intervals[i];
      const Skeleton::Position& before = tracks[interval.interval.begin - 1][joint];
      if (before && unknownThroughout (tracks, interval.interval, joint))
        fill (interval, joint, stepOutOfInterval (*intervals[i - 1], *before, true), 0);
    }
    for (std::size_t i = intervals.size (); i-- > 1;)
    {
      const AlignedInterval& interval = *intervals[i - 1];
      const Skeleton::Position& after = tracks[interval.interval.end + 1][joint];
      if (after && unknownThroughout (tracks, interval.interval, joint))
        fill (interval, joint, stepOutOfInterval (*intervals[i], *after, false), interval.frames.size () - 1);
    }
  }
  return filled;
}

}  // namespace kinematics
}  // namespace pcl
