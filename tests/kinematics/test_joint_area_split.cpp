#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/joint_area_split.h>
#include <pcl/kinematics/kinematics/joint_pivot.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include "tube.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace {

using testing::hingedTube;
using testing::kAround;
using testing::kSpacing;
using testing::ringAreas;
using testing::ringX;

// Rigid [0, 14), joint [14, 20), rigid [20, 34), joint [34, 50), rigid [50, 64), joint [64, 70),
// rigid [70, 80): the middle joint area is the one that may hold two hinges.
const std::vector<int> kCuts{0, 14, 20, 34, 50, 64, 70, 80};

Eigen::Vector3d
pivotBetween (const AlignedInterval& interval, const SurfaceArea& a, const SurfaceArea& b)
{
  const std::vector<std::vector<RigidMotion>> parts{areaMotions (interval, a.vertices), areaMotions (interval, b.vertices)};
  return fitJointPivot (parts, Eigen::Vector3d::Zero (), 0.0);
}

const Eigen::Vector3d kFirstAxis = Eigen::Vector3d (0.0, 0.3, 1.0).normalized ();
const Eigen::Vector3d kSecondAxis = Eigen::Vector3d::UnitY ();

/** Distance of \a p from the axis of the hinge at \a ring. */
double
distanceFromAxis (const Eigen::Vector3d& p, double ring, const Eigen::Vector3d& axis)
{
  const Eigen::Vector3d offset = p - Eigen::Vector3d (ringX (ring), 0.0, 0.0);
  return (offset - offset.dot (axis) * axis).norm ();
}

TEST (JointAreaSplit, AnAreaWithTwoHingesBecomesTwoJointsAtTheHinges)
{
  for (const auto& [first, second] : {std::pair{37.5, 46.0}, std::pair{38.0, 45.0}})
  {
    const AlignedInterval interval = hingedTube ({{17.0, Eigen::Vector3d::UnitZ (), 30.0},
                                                 {first, kFirstAxis, 35.0},
                                                 {second, kSecondAxis, 40.0},
                                                 {67.0, Eigen::Vector3d::UnitZ (), 30.0}},
                                                1e-3, 24, static_cast<unsigned> (first * 10));
    IntervalSegmentation segmentation = ringAreas (interval, kCuts, true);
    ASSERT_EQ (splitCompoundJointAreas (interval, segmentation), 1) << "hinges at rings " << first << ", " << second;
    ASSERT_EQ (segmentation.areas.size (), kCuts.size () + 1);
    const SurfaceArea& near_first = segmentation.areas[3];
    const SurfaceArea& middle = segmentation.areas[7];
    const SurfaceArea& near_second = segmentation.areas[8];
    EXPECT_EQ (near_first.kind, AreaKind::NonRigid);
    EXPECT_EQ (middle.kind, AreaKind::Rigid);
    EXPECT_EQ (near_second.kind, AreaKind::NonRigid);
    // The rigid middle turns about each hinge with the part beyond it: each pivot lies on its
    // hinge's axis (a hinge fixes no point along it), within a ring.
    const Eigen::Vector3d p1 = pivotBetween (interval, segmentation.areas[2], middle);
    const Eigen::Vector3d p2 = pivotBetween (interval, middle, segmentation.areas[4]);
    EXPECT_LT (distanceFromAxis (p1, first, kFirstAxis), kSpacing);
    EXPECT_LT (distanceFromAxis (p2, second, kSecondAxis), kSpacing);
    // The old area's vertices are divided among the three, each labelled by its own.
    std::size_t count = 0;
    for (const SurfaceArea* area : {&near_first, &middle, &near_second})
    {
      count += area->vertices.size ();
      for (int v : area->vertices)
        EXPECT_EQ (segmentation.labels[v], area->label);
    }
    EXPECT_EQ (count, 16u * kAround);
    // The one-hinge areas are untouched.
    EXPECT_EQ (segmentation.areas[1].vertices.size (), 6u * kAround);
    EXPECT_EQ (segmentation.areas[5].vertices.size (), 6u * kAround);
  }
}

TEST (JointAreaSplit, AnAreaWithThreeHingesBecomesThreeJoints)
{
  // Three hinges in the 16 rings of the middle joint area, one in each of its first, third
  // and fifth fifths, as a tail's joints in one area.
  const std::vector<std::pair<double, Eigen::Vector3d>> hinges{
      {35.8, kFirstAxis}, {42.0, kSecondAxis}, {48.2, Eigen::Vector3d::UnitZ ()}};
  const AlignedInterval interval = hingedTube ({{17.0, Eigen::Vector3d::UnitZ (), 30.0},
                                               {hinges[0].first, hinges[0].second, 35.0},
                                               {hinges[1].first, hinges[1].second, 40.0},
                                               {hinges[2].first, hinges[2].second, 35.0},
                                               {67.0, Eigen::Vector3d::UnitZ (), 30.0}},
                                              1e-3, 24, 11);
  IntervalSegmentation segmentation = ringAreas (interval, kCuts, true);
  ASSERT_EQ (splitCompoundJointAreas (interval, segmentation), 1);
  ASSERT_EQ (segmentation.areas.size (), kCuts.size () + 3);
  // From the first side: the old area, then the new ones in order, non-rigid and rigid in turn.
  const std::vector<const SurfaceArea*> bands{&segmentation.areas[3], &segmentation.areas[7], &segmentation.areas[8],
                                              &segmentation.areas[9], &segmentation.areas[10]};
  for (std::size_t k = 0; k < bands.size (); ++k)
    EXPECT_EQ (bands[k]->kind, k % 2 == 0 ? AreaKind::NonRigid : AreaKind::Rigid) << "band " << k;
  // Each hinge is the pivot of the rigid pieces on either side of it, within a ring of its axis.
  const std::vector<const SurfaceArea*> chain{&segmentation.areas[2], bands[1], bands[3], &segmentation.areas[4]};
  for (std::size_t h = 0; h < hinges.size (); ++h)
    EXPECT_LT (distanceFromAxis (pivotBetween (interval, *chain[h], *chain[h + 1]), hinges[h].first, hinges[h].second),
               kSpacing)
        << "hinge at ring " << hinges[h].first;

  // Split into at most two joints, as the version before did, the area is not a chain of two
  // bones (its middle third holds the middle hinge).
  JointAreaSplitSettings two;
  two.max_joints = 2;
  IntervalSegmentation unsplit = ringAreas (interval, kCuts, true);
  EXPECT_EQ (splitCompoundJointAreas (interval, unsplit, two), 0);
  JointAreaSplitSettings four;
  four.max_joints = 4;
  EXPECT_THROW (splitCompoundJointAreas (interval, unsplit, four), KinematicsException);
}

TEST (JointAreaSplit, AnAreaWithOneHingeIsLeftAlone)
{
  // The same long joint area, but one hinge in it, at either end or in the middle.
  for (double ring : {36.0, 42.0, 48.0})
  {
    const AlignedInterval interval = hingedTube ({{17.0, Eigen::Vector3d::UnitZ (), 30.0},
                                                 {ring, Eigen::Vector3d (0.0, 0.3, 1.0), 40.0},
                                                 {67.0, Eigen::Vector3d::UnitZ (), 30.0}},
                                                1e-3, 24, static_cast<unsigned> (ring));
    IntervalSegmentation segmentation = ringAreas (interval, kCuts, true);
    EXPECT_EQ (splitCompoundJointAreas (interval, segmentation), 0) << "hinge at ring " << ring;
    EXPECT_EQ (segmentation.areas.size (), kCuts.size () - 1);
  }
}

TEST (JointAreaSplit, ASecondHingeThatBarelyBendsIsNoJoint)
{
  // Two hinges in the area, the second turning by 3 degrees: under the minimum bend.
  const AlignedInterval interval = hingedTube ({{17.0, Eigen::Vector3d::UnitZ (), 30.0},
                                               {37.5, Eigen::Vector3d::UnitZ (), 40.0},
                                               {46.0, Eigen::Vector3d::UnitY (), 3.0},
                                               {67.0, Eigen::Vector3d::UnitZ (), 30.0}},
                                              1e-3, 24, 3);
  IntervalSegmentation segmentation = ringAreas (interval, kCuts, true);
  EXPECT_EQ (splitCompoundJointAreas (interval, segmentation), 0);
}

TEST (JointAreaSplit, TooFewJointsToTellTheTypicalResidual)
{
  // Only the two-hinge area has two rigid neighbours: no typical residual to compare with.
  const AlignedInterval interval = hingedTube ({{37.5, Eigen::Vector3d::UnitZ (), 35.0},
                                               {46.0, Eigen::Vector3d::UnitY (), 40.0}},
                                              1e-3, 24, 5);
  IntervalSegmentation segmentation = ringAreas (interval, {0, 34, 50, 80}, true);
  EXPECT_EQ (splitCompoundJointAreas (interval, segmentation), 0);
  EXPECT_EQ (segmentation.areas.size (), 3u);
}

}  // namespace
}  // namespace kinematics
}  // namespace pcl
