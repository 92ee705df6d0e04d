// Joints carried by the surface through intervals that did not measure them
// (carryJointsThroughUnmeasuredIntervals): a tube, turning at one hinge while it screws along
// as a whole, cut into three intervals; a joint inside each segment, known in one interval
// only, is carried into the others exactly where its segment took it, across the intervals'
// boundaries too (the parts move steadily, so one frame's motion continued is exact), forward
// and backward, and only through intervals that know it in no frame. Tips are left to the
// bone-length inference.

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/joint_carry.h>

#include "tube.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

using namespace pcl::kinematics;
namespace tube = pcl::kinematics::testing;

namespace {

constexpr int kFrames = 12;
constexpr int kIntervalFrames = 4;
const Eigen::Vector3d kHingeCentre (tube::ringX (40.0), 0.0, 0.0);

/** A screw about the hinge's axis (z through kHingeCentre), \a turn radians and \a advance
  * along the axis. */
Eigen::Isometry3d
screw (double turn, double advance)
{
  return Eigen::Translation3d (kHingeCentre + Eigen::Vector3d (0.0, 0.0, advance))
         * Eigen::AngleAxisd (turn, Eigen::Vector3d::UnitZ ()) * Eigen::Translation3d (-kHingeCentre);
}

/** Where a point of the straight tube is in frame f: the whole tube screws along the hinge's
  * axis and the part beyond the hinge turns about it as well, each at a steady rate, so that
  * every part's motion from one frame to the next is the same in every frame. */
Eigen::Vector3d
truePosition (const Eigen::Vector3d& point, int f)
{
  const double turn = 0.05 * f + (point.x () > kHingeCentre.x () ? 0.08 * f : 0.0);
  return screw (turn, 0.02 * f) * point;
}

/** The tube of tube.h so moved, cut into intervals of kIntervalFrames frames. */
std::vector<AlignedInterval::ConstPtr>
movingTubeIntervals ()
{
  const Faces faces = tube::tubeFaces ();
  std::vector<AlignedInterval::ConstPtr> intervals;
  for (int begin = 0; begin < kFrames; begin += kIntervalFrames)
  {
    auto interval = std::make_shared<AlignedInterval> ();
    interval->interval = Interval{begin, begin + kIntervalFrames - 1};
    interval->reference_frame = begin;
    std::vector<TriangleMesh> meshes;
    for (int f = begin; f < begin + kIntervalFrames; ++f)
    {
      Vertices vertices (tube::kAlong * tube::kAround, 3);
      for (int i = 0; i < tube::kAlong; ++i)
        for (int j = 0; j < tube::kAround; ++j)
        {
          const double phi = 2.0 * M_PI * j / tube::kAround;
          const Eigen::Vector3d straight (tube::ringX (i), tube::kRadius * std::cos (phi), tube::kRadius * std::sin (phi));
          vertices.row (tube::tubeVertex (i, j)) = truePosition (straight, f).transpose ();
        }
      meshes.emplace_back (std::move (vertices), faces);
    }
    interval->frames = MeshSequence (std::move (meshes));
    intervals.push_back (interval);
  }
  return intervals;
}

}  // namespace

TEST (JointCarry, AJointIsCarriedByItsOwnSegmentThroughIntervalsThatMissIt)
{
  const std::vector<AlignedInterval::ConstPtr> intervals = movingTubeIntervals ();
  // Joints on the tube's axis: 0 in the first segment, 1 in the bending one, 2 a tip, 3 known
  // in interval 0 and in one frame of interval 1.
  const std::vector<Eigen::Vector3d> points = {{0.4, 0.0, 0.0}, {1.6, 0.0, 0.0}, {1.9, 0.0, 0.0}, {0.8, 0.0, 0.0}};
  const std::vector<bool> is_tip = {false, false, true, false};
  JointTracks tracks (kFrames, std::vector<Skeleton::Position> (points.size ()));
  const auto know = [&] (int joint, int f) { tracks[f][joint] = truePosition (points[joint], f); };
  // Intervals: frames 0-3, 4-7 and 8-11.
  for (int f = 0; f < kIntervalFrames; ++f)
  {
    know (0, f);
    know (2, f);
    know (3, f);
  }
  for (int f = 2 * kIntervalFrames; f < kFrames; ++f)
    know (1, f);
  know (3, 5);

  const std::vector<std::vector<bool>> filled = carryJointsThroughUnmeasuredIntervals (intervals, is_tip, tracks);
  ASSERT_EQ (filled.size (), static_cast<std::size_t> (kFrames));
  for (int f = 0; f < kFrames; ++f)
  {
    const std::string frame = "frame " + std::to_string (f);
    // Forward through two intervals, and backward through two.
    EXPECT_EQ (filled[f][0], f >= 4) << frame;
    ASSERT_TRUE (tracks[f][0]) << frame;
    EXPECT_LT ((*tracks[f][0] - truePosition (points[0], f)).norm (), 1e-9) << frame;
    EXPECT_EQ (filled[f][1], f < 8) << frame;
    ASSERT_TRUE (tracks[f][1]) << frame;
    EXPECT_LT ((*tracks[f][1] - truePosition (points[1], f)).norm (), 1e-9) << frame;
    // A tip is not carried; nor a joint through an interval that knows it in one frame, nor
    // beyond that interval.
    EXPECT_FALSE (filled[f][2]) << frame;
    EXPECT_EQ (static_cast<bool> (tracks[f][2]), f < 4) << frame;
    EXPECT_FALSE (filled[f][3]) << frame;
    EXPECT_EQ (static_cast<bool> (tracks[f][3]), f < 4 || f == 5) << frame;
  }
  // The bending segment's joint moved with its own segment: the first segment's motion, which a
  // fit of the whole tube would mix in, would have put it far off.
  const Eigen::Vector3d by_first_segment = screw (0.05 * 8, 0.02 * 8).inverse () * *tracks[8][1];
  EXPECT_GT ((by_first_segment - *tracks[0][1]).norm (), 0.1);
}

TEST (JointCarry, APointIsCarriedFromAnyFrameOfTheInterval)
{
  const std::vector<AlignedInterval::ConstPtr> intervals = movingTubeIntervals ();
  const AlignedInterval& last = *intervals.back ();
  const Eigen::Vector3d point (1.5, 0.02, 0.0);
  const std::vector<Eigen::Vector3d> carried = carryThroughInterval (last, truePosition (point, 10), 2);
  ASSERT_EQ (carried.size (), static_cast<std::size_t> (kIntervalFrames));
  for (int i = 0; i < kIntervalFrames; ++i)
    EXPECT_LT ((carried[i] - truePosition (point, 8 + i)).norm (), 1e-9) << "frame " << 8 + i;
  EXPECT_THROW (carryThroughInterval (last, point, kIntervalFrames), KinematicsException);
  EXPECT_THROW (carryThroughInterval (last, point, -1), KinematicsException);
}

TEST (JointCarry, AStepOutOfAnIntervalContinuesItsLastMotion)
{
  const std::vector<AlignedInterval::ConstPtr> intervals = movingTubeIntervals ();
  for (const Eigen::Vector3d& point : {Eigen::Vector3d (0.3, 0.0, 0.05), Eigen::Vector3d (1.7, -0.03, 0.0)})
  {
    EXPECT_LT ((stepOutOfInterval (*intervals[0], truePosition (point, 3), true) - truePosition (point, 4)).norm (), 1e-9);
    EXPECT_LT ((stepOutOfInterval (*intervals[1], truePosition (point, 4), false) - truePosition (point, 3)).norm (), 1e-9);
  }
  AlignedInterval single = *intervals[0];
  single.interval = Interval{0, 0};
  single.frames = MeshSequence ({intervals[0]->frames[0]});
  const Eigen::Vector3d point (0.5, 0.0, 0.0);
  EXPECT_EQ (stepOutOfInterval (single, point, true), point);
}

TEST (JointCarry, MismatchedInputsThrow)
{
  std::vector<AlignedInterval::ConstPtr> intervals = movingTubeIntervals ();
  JointTracks tracks (kFrames, std::vector<Skeleton::Position> (2));
  EXPECT_THROW (carryJointsThroughUnmeasuredIntervals (intervals, {false}, tracks), KinematicsException);
  JointTracks short_tracks (kFrames - 1, std::vector<Skeleton::Position> (2));
  EXPECT_THROW (carryJointsThroughUnmeasuredIntervals (intervals, {false, false}, short_tracks), KinematicsException);
  std::swap (intervals[0], intervals[1]);
  EXPECT_THROW (carryJointsThroughUnmeasuredIntervals (intervals, {false, false}, tracks), KinematicsException);
  JointTracks none;
  EXPECT_TRUE (carryJointsThroughUnmeasuredIntervals ({}, {false, false}, none).empty ());
  EXPECT_THROW (carryJointsThroughUnmeasuredIntervals ({}, {false, false}, tracks), KinematicsException);
}
