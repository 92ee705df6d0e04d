#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/evaluation/skeleton_evaluator.h>
#include <pcl/kinematics/kinematics/joint_pivot.h>
#include <pcl/kinematics/kinematics/kinematic_cylinders.h>
#include <pcl/kinematics/kinematics/joint_tree.h>
#include <pcl/kinematics/kinematics/kinematic_estimator.h>

#include "scenario.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

using namespace pcl::kinematics;
using pcl::kinematics::testing::makeScenario;
using pcl::kinematics::testing::Scenario;

namespace {

/** Step III with the recommended cone settings on \a intervals, \a configure applied first. */
KinematicStructure
estimateStructure (const std::vector<AlignedInterval::ConstPtr>& intervals,
                   const std::function<void (KinematicEstimator&)>& configure = {})
{
  KinematicEstimator estimator;
  estimator.setConeEstimator (recommendedConeSettings ());
  if (configure)
    configure (estimator);
  estimator.setInputIntervals (intervals);
  KinematicStructure structure;
  estimator.estimate (structure);
  return structure;
}

long
interiorJointCount (const KinematicStructure& structure)
{
  return std::count (structure.is_tip.begin (), structure.is_tip.end (), false);
}

/** Checks that \a united, the structure of \a s with some joints united, has fewer interior
  * joints than \a apart, is a valid tree whose areas name its own joints, and scores no lower
  * precision against the truth. */
void
expectUnitedJointsNoWorse (const KinematicStructure& united, const KinematicStructure& apart, const Scenario& s)
{
  EXPECT_LT (interiorJointCount (united), interiorJointCount (apart));
  EXPECT_NO_THROW (united.skeleton.validate ());
  for (const SurfaceArea& area : united.segmentations.front ().areas)
    EXPECT_LT (area.joint, static_cast<int> (united.skeleton.joints.size ()));
  const auto precision = [&] (const KinematicStructure& structure) {
    return evaluation::evaluateSkeleton (structure.skeleton, s.sequence.ground_truth,
                                         *s.sequence.ground_truth.bbox_diagonal)
        .precision;
  };
  EXPECT_GE (precision (united), precision (apart));
}

RigidMotion
rotationAbout (const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& shift)
{
  RigidMotion m;
  m.rotation = rotation;
  m.translation = centre - rotation * centre + shift;
  return m;
}

TEST (JointPivot, RecoversTheCentreOfABallJoint)
{
  std::mt19937 random (7);
  std::normal_distribution<double> normal (0.0, 1.0);
  const Eigen::Vector3d centre (0.3, -1.2, 0.8);
  std::vector<std::vector<RigidMotion>> parts (2);
  for (int f = 0; f < 12; ++f)
  {
    // Both parts move with the body (a shared shift and turn) and bend about the centre.
    const Eigen::Vector3d shift (normal (random), normal (random), normal (random));
    const Eigen::Matrix3d body = Eigen::AngleAxisd (0.3 * normal (random), Eigen::Vector3d (normal (random), normal (random), normal (random)).normalized ()).toRotationMatrix ();
    // Bends about each axis in turn: a ball joint that moves every way.
    const Eigen::Matrix3d bend = Eigen::AngleAxisd (0.4 + 0.2 * std::abs (normal (random)), Eigen::Vector3d::Unit (f % 3)).toRotationMatrix ();
    parts[0].push_back (rotationAbout (centre, body, shift));
    parts[1].push_back (rotationAbout (centre, body * bend, shift));
  }
  // Bends about every axis determine every direction: the prior (an area's centroid, near the
  // joint) does not bias the answer.
  const Eigen::Vector3d pivot = fitJointPivot (parts, centre + Eigen::Vector3d (0.05, -0.03, 0.04));
  EXPECT_LT ((pivot - centre).norm (), 1e-9);
  for (int f = 0; f < 12; ++f)
    EXPECT_LT ((pivotInFrame (parts, pivot, f) - parts[0][f].apply (centre)).norm (), 1e-3);
}

// The residual is the distance the two parts carry a point apart: none at a hinge's axis, and
// 2 r sin (theta / 2) at a distance r from it when the hinge turns by theta.
TEST (JointPivot, TheResidualIsHowFarThePartsCarryThePointApart)
{
  const Eigen::Vector3d centre (0.4, 1.1, -0.2);
  const Eigen::Vector3d shift (0.3, -0.1, 0.2);
  const Eigen::Matrix3d body = Eigen::AngleAxisd (0.5, Eigen::Vector3d (1.0, 2.0, 0.5).normalized ()).toRotationMatrix ();
  std::vector<std::vector<RigidMotion>> parts (2);
  double expected = 0.0;  // mean square at 0.1 from the axis
  const std::vector<double> angles{0.1, 0.4, 0.7, 1.0};
  for (double angle : angles)
  {
    parts[0].push_back (rotationAbout (centre, body, shift));
    parts[1].push_back (rotationAbout (centre, body * Eigen::AngleAxisd (angle, Eigen::Vector3d::UnitZ ()).toRotationMatrix (), shift));
    expected += std::pow (2.0 * 0.1 * std::sin (angle / 2.0), 2) / static_cast<double> (angles.size ());
  }
  EXPECT_NEAR (pivotResidual (parts, centre), 0.0, 1e-12);
  EXPECT_NEAR (pivotResidual (parts, centre + Eigen::Vector3d (0.0, 0.0, 0.7)), 0.0, 1e-12);
  EXPECT_NEAR (pivotResidual (parts, centre + Eigen::Vector3d (0.06, 0.08, 0.3)), std::sqrt (expected), 1e-12);
  EXPECT_EQ (pivotResidual ({parts[0]}, centre + Eigen::Vector3d::Ones ()), 0.0);
}

TEST (JointPivot, AHingeTakesThePriorAlongItsAxisAndMotionlessPartsThePrior)
{
  const Eigen::Vector3d centre (1.0, 2.0, 3.0);
  const Eigen::Vector3d axis = Eigen::Vector3d (1.0, 1.0, 0.0).normalized ();
  std::vector<std::vector<RigidMotion>> parts (2);
  for (int f = 0; f < 10; ++f)
  {
    parts[0].push_back (RigidMotion ());
    parts[1].push_back (rotationAbout (centre, Eigen::AngleAxisd (0.1 * f, axis).toRotationMatrix (), Eigen::Vector3d::Zero ()));
  }
  const Eigen::Vector3d prior = centre + 0.4 * axis + Eigen::Vector3d (0.0, 0.0, 0.2);
  const Eigen::Vector3d pivot = fitJointPivot (parts, prior);
  EXPECT_NEAR ((pivot - centre).dot (axis), 0.4, 1e-9);  // along the axis: the prior's
  const Eigen::Vector3d off_axis = (pivot - centre) - (pivot - centre).dot (axis) * axis;
  EXPECT_LT (off_axis.norm (), 1e-9);  // across it: the motion's

  // The fitted motions of a real hinge wobble a little about other axes, with a little
  // translation noise: the axis direction is then fixed by the noise alone and must still
  // take the prior, while the motion keeps fixing the other two.
  std::mt19937 random (11);
  std::normal_distribution<double> noise (0.0, 1.0);
  const Eigen::Vector3d across = axis.cross (Eigen::Vector3d::UnitZ ()).normalized ();
  std::vector<std::vector<RigidMotion>> noisy (2);
  for (int f = 0; f < 10; ++f)
  {
    noisy[0].push_back (RigidMotion ());
    const Eigen::Matrix3d turn = Eigen::AngleAxisd (0.1 * f, axis).toRotationMatrix () *
                                 Eigen::AngleAxisd (0.004 * noise (random), across).toRotationMatrix ();
    noisy[1].push_back (rotationAbout (centre, turn, 1e-3 * Eigen::Vector3d (noise (random), noise (random), noise (random))));
  }
  const Eigen::Vector3d noisy_pivot = fitJointPivot (noisy, prior);
  EXPECT_NEAR ((noisy_pivot - centre).dot (axis), 0.4, 0.02);
  const Eigen::Vector3d noisy_off_axis = (noisy_pivot - centre) - (noisy_pivot - centre).dot (axis) * axis;
  EXPECT_LT (noisy_off_axis.norm (), 0.02);
  // With every direction solved from the data, the noise moves it along the axis.
  const Eigen::Vector3d unguarded = fitJointPivot (noisy, prior, 0.0);
  EXPECT_GT (std::abs ((unguarded - centre).dot (axis) - 0.4), 0.05);

  std::vector<std::vector<RigidMotion>> still (2, std::vector<RigidMotion> (5));
  EXPECT_LT ((fitJointPivot (still, prior) - prior).norm (), 1e-9);
  EXPECT_EQ (fitJointPivot ({parts[1]}, prior), prior);  // one part: nothing to pivot on
}

TEST (KinematicCylinders, EveryVertexEndsInARigidOrNonRigidArea)
{
  const Scenario s = makeScenario ("human", 411, 0.0);
  KinematicConeEstimator cones = recommendedConeSettings ();
  cones.setInputInterval (s.interval);
  KinematicConeResult result;
  cones.estimate (result);
  const IntervalSegmentation segmentation = growKinematicCylinders (*s.interval, result.intervals[0], CylinderSettings ());
  const int n = s.interval->frames[0].vertexCount ();
  ASSERT_EQ (static_cast<int> (segmentation.labels.size ()), n);
  EXPECT_GE (segmentation.cylinder_count, 1);  // the trunk is in no cone
  std::vector<bool> covered (static_cast<std::size_t> (n), false);
  for (const SurfaceArea& area : segmentation.areas)
  {
    EXPECT_EQ (segmentation.areas[area.label].label, area.label);
    // Leftover crumbs join an area instead of becoming a cylinder of a few vertices, whose
    // motion would be fitted to noise.
    if (area.chain_kind == ChainKind::Cylinder)
    {
      EXPECT_GE (area.vertices.size (), 10u) << "area " << area.label;
    }
    for (int v : area.vertices)
      covered[v] = true;
  }
  for (int v = 0; v < n; ++v)
  {
    ASSERT_GE (segmentation.labels[v], 0) << "vertex " << v;
    ASSERT_TRUE (covered[v]) << "vertex " << v;
    const std::vector<int>& own = segmentation.areas[segmentation.labels[v]].vertices;
    ASSERT_TRUE (std::binary_search (own.begin (), own.end (), v)) << "vertex " << v;
  }
}

struct Body
{
  const char* preset;
  std::uint64_t seed;
  double recall;      // the bar: at least this recall
  double error;       // and at most this mean joint error, % of the diagonal
};

class ScoredStructure : public ::testing::TestWithParam<Body>
{};

// Step III alone on bodies whose Step II is exact (fixed connectivity): the structure must
// find the bending joints where they are. Seeds 421-423 were not used to choose any setting.
TEST_P (ScoredStructure, FindsTheBendingJointsWithFixedBoneLengths)
{
  const Body body = GetParam ();
  const Scenario s = makeScenario (body.preset, body.seed, 0.0, 32);
  const KinematicStructure structure = estimateStructure ({s.interval});
  ASSERT_NO_THROW (structure.skeleton.validate ());
  EXPECT_EQ (std::count (structure.is_tip.begin (), structure.is_tip.end (), true),
             static_cast<long> (s.interval->leaves.size ()));
  const evaluation::EvaluationResult score
      = evaluation::evaluateSkeleton (structure.skeleton, s.sequence.ground_truth, *s.sequence.ground_truth.bbox_diagonal);
  std::cout << "[ figures  ] " << body.preset << " seed " << body.seed << ": joint error mean "
            << score.joint_error_mean << "% max " << score.joint_error_max << "%, recall " << score.recall
            << ", precision " << score.precision << ", bone length cv " << score.bone_length_cv << "%\n";
  EXPECT_LE (score.bone_length_cv, 0.1);
  EXPECT_GE (score.recall, body.recall);
  EXPECT_GE (score.precision, 0.6);
  EXPECT_LE (score.joint_error_mean, body.error);
}

INSTANTIATE_TEST_SUITE_P (Bodies, ScoredStructure,
                          // Issue 6's recall bars with errors under 1%: on exact correspondence
                          // Step III itself is accurate; what it loses after Step II is measured
                          // in doc/kinematics.md.
                          ::testing::Values (Body{"human", 421, 0.9, 1.0}, Body{"quadruped", 422, 0.85, 1.0},
                                             Body{"octopus", 423, 0.85, 1.0}),
                          [] (const auto& info) { return std::string (info.param.preset); });

// A joint whose two sides hardly turn against each other is no joint: raising the minimum
// bend drops joints, and their areas become rigid instead of vanishing.
TEST (KinematicEstimator, JointsThatBendLessThanTheMinimumAreDropped)
{
  const Scenario s = makeScenario ("human", 441, 0.0);
  const auto structureWith = [&] (double min_bend) {
    // Without the splits of two-part and two-joint areas, which also depend on the minimum bend.
    return estimateStructure ({s.interval}, [&] (KinematicEstimator& e) {
      e.setMinimumBend (min_bend);
      e.setSplitTwoPartAreas (false);
      e.setSplitJointAreas (false);
    });
  };
  const auto nonRigidAreas = [] (const KinematicStructure& structure) {
    const auto& areas = structure.segmentations.front ().areas;
    return std::count_if (areas.begin (), areas.end (), [] (const SurfaceArea& a) { return a.kind == AreaKind::NonRigid; });
  };
  const KinematicStructure all = structureWith (0.0);
  const KinematicStructure stiff = structureWith (40.0);
  EXPECT_LT (interiorJointCount (stiff), interiorJointCount (all));
  EXPECT_LT (nonRigidAreas (stiff), nonRigidAreas (all));
  // Same areas, some of them relabelled rigid; every vertex still labelled.
  ASSERT_EQ (stiff.segmentations.front ().areas.size (), all.segmentations.front ().areas.size ());
  EXPECT_EQ (stiff.segmentations.front ().labels, all.segmentations.front ().labels);
  EXPECT_NO_THROW (stiff.skeleton.validate ());
  EXPECT_THROW (structureWith (-1.0), KinematicsException);
}

// Overlapping cones measure one joint twice: within the coincident distance the two are one
// joint, so there are fewer joints, the same tips, every area still naming a joint of the
// tree, and no lower precision. Seed 451 was not used to choose the distance.
TEST (KinematicEstimator, CoincidentJointsBecomeOne)
{
  const Scenario s = makeScenario ("human", 451, 0.0, 32);
  const auto structureWith = [&] (double distance) {
    return estimateStructure ({s.interval}, [&] (KinematicEstimator& e) { e.setCoincidentJointDistance (distance); });
  };
  const KinematicStructure apart = structureWith (0.0);
  const KinematicStructure merged = structureWith (0.035);
  EXPECT_EQ (std::count (merged.is_tip.begin (), merged.is_tip.end (), true),
             std::count (apart.is_tip.begin (), apart.is_tip.end (), true));
  expectUnitedJointsNoWorse (merged, apart, s);
  EXPECT_THROW (structureWith (-0.01), KinematicsException);
}

// A joint measured twice leaves a bone shorter than Step III can resolve: with the minimum bone
// length no bone between two joints (neither a tip) is that short, the structure says how many
// it united, every area still names a joint of the tree, and precision is no lower. Seed 452
// was not used to choose the length.
TEST (KinematicEstimator, ShortBonesJoinOneJointMeasuredTwice)
{
  const Scenario s = makeScenario ("human", 452, 0.0, 32);
  const auto structureWith = [&] (double length) {
    return estimateStructure ({s.interval}, [&] (KinematicEstimator& e) { e.setMinimumBoneLength (length); });
  };
  const KinematicStructure apart = structureWith (0.0);
  const KinematicStructure united = structureWith (0.03);
  EXPECT_EQ (apart.short_bones_united, 0);
  const double min_length = 0.03 * s.interval->referenceMesh ().boundingBoxDiagonal ();
  const auto shortBones = [&] (const KinematicStructure& structure) {
    int count = 0;
    for (const SkeletonBone& bone : structure.measured.bones)
      if (!structure.is_tip[bone.parent] && !structure.is_tip[bone.child]
          && meanJointDistance (structure.measured.positions, bone.parent, bone.child) < min_length)
        ++count;
    return count;
  };
  ASSERT_GT (shortBones (apart), 0) << "the scenario has no joint measured twice";
  EXPECT_EQ (shortBones (united), 0);
  EXPECT_GT (united.short_bones_united, 0);
  expectUnitedJointsNoWorse (united, apart, s);
  EXPECT_THROW (structureWith (-0.01), KinematicsException);
}

/** Frames [begin, end] of \a whole as an interval of their own, referenced at its middle. */
AlignedInterval::Ptr
subInterval (const AlignedInterval& whole, int begin, int end)
{
  auto part = std::make_shared<AlignedInterval> ();
  part->interval = Interval{begin, end};
  part->reference_frame = (begin + end) / 2;
  std::vector<TriangleMesh> frames;
  for (int f = begin; f <= end; ++f)
    frames.push_back (whole.frames[f]);
  part->frames = MeshSequence (std::move (frames));
  part->deformed = false;
  for (const Leaf& leaf : whole.leaves)
  {
    Leaf cut;
    cut.reference_vertex = leaf.track[part->reference_frame];
    cut.track.assign (leaf.track.begin () + begin, leaf.track.begin () + end + 1);
    part->leaves.push_back (cut);
  }
  return part;
}

// Over several intervals, a joint (not a tip) that only one interval measured is dropped:
// every interior joint left has measured positions in at least two intervals, and keeping
// every joint (minimum 1) gives at least as many.
TEST (KinematicEstimator, JointsMeasuredInOneIntervalOnlyAreDropped)
{
  const Scenario s = makeScenario ("human", 442, 0.0, 36);
  const std::vector<AlignedInterval::ConstPtr> thirds{subInterval (*s.interval, 0, 11), subInterval (*s.interval, 12, 23),
                                                      subInterval (*s.interval, 24, 35)};
  const auto structureWith = [&] (int min_seen) {
    return estimateStructure (thirds, [&] (KinematicEstimator& e) { e.setMinimumIntervalsSeen (min_seen); });
  };
  const KinematicStructure all = structureWith (1);
  const KinematicStructure kept = structureWith (2);
  EXPECT_GE (interiorJointCount (all), interiorJointCount (kept));
  EXPECT_GT (interiorJointCount (kept), 0);
  for (int j = 0; j < kept.measured.jointCount (); ++j)
  {
    if (kept.is_tip[j])
      continue;
    int intervals = 0;
    for (const AlignedInterval::ConstPtr& third : thirds)
    {
      bool measured = false;
      for (int f = third->interval.begin; f <= third->interval.end; ++f)
        measured = measured || kept.measured.positions[f][j].has_value ();
      intervals += measured ? 1 : 0;
    }
    EXPECT_GE (intervals, 2) << kept.measured.joints[j].name;
  }
  EXPECT_NO_THROW (kept.skeleton.validate ());
  EXPECT_THROW (structureWith (0), KinematicsException);
}

TEST (KinematicEstimator, RejectsBadInputSayingWhatIsWrong)
{
  KinematicEstimator estimator;
  KinematicStructure structure;
  EXPECT_THROW (estimator.estimate (structure), KinematicsException);  // no interval

  const Scenario s = makeScenario ("snake", 431, 0.0, 12);
  auto late = std::make_shared<AlignedInterval> (*s.interval);
  late->interval = Interval{3, 3 + s.interval->interval.size () - 1};
  late->reference_frame += 3;
  estimator.setInputIntervals (std::vector<AlignedInterval::ConstPtr>{late});
  try
  {
    estimator.estimate (structure);
    FAIL () << "an interval that does not start at frame 0 was accepted";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("expected it to start at frame 0"), std::string::npos) << e.what ();
  }

  // A body that never moves has no joint to find.
  auto still = std::make_shared<AlignedInterval> (*s.interval);
  std::vector<TriangleMesh> frames (static_cast<std::size_t> (still->frames.size ()), still->frames[still->reference_frame]);
  still->frames = MeshSequence (std::move (frames));
  estimator.setInputIntervals (std::vector<AlignedInterval::ConstPtr>{still});
  try
  {
    estimator.estimate (structure);
    FAIL () << "a motionless body gave a structure";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("no joint found"), std::string::npos) << e.what ();
  }
}

}  // namespace
