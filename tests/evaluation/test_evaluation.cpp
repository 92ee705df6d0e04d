#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/evaluation/hungarian.h>
#include <pcl/kinematics/evaluation/skeleton_evaluator.h>
#include <pcl/kinematics/evaluation/skeleton_metrics.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

using namespace pcl::kinematics;
using namespace pcl::kinematics::evaluation;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kScale = 2.0;  // s of every body below, in its units
constexpr int kFrames = 21;

/** A skeleton of \a parents with \a positions; bones follow the parents, lengths from frame 0. */
Skeleton
makeSkeleton (const std::vector<int>& parents,
              std::vector<std::vector<Skeleton::Position>> positions)
{
  Skeleton skeleton;
  skeleton.source = "test";
  for (int j = 0; j < static_cast<int> (parents.size ()); ++j)
  {
    skeleton.joints.push_back (SkeletonJoint{j, "joint_" + std::to_string (j), parents[j]});
    if (parents[j] >= 0)
    {
      double length = 0.0;
      if (!positions.empty () && positions[0][j] && positions[0][parents[j]])
        length = (*positions[0][j] - *positions[0][parents[j]]).norm ();
      skeleton.bones.push_back (SkeletonBone{parents[j], j, length});
    }
  }
  skeleton.positions = std::move (positions);
  skeleton.intervals = {Interval{0, skeleton.frameCount () - 1}};
  return skeleton;
}

/** A planar body whose root (0) is the head tip:
  *
  *   0 head tip - 1 neck - 2 chest - 3 elbow - 4 wrist - 5 hand tip
  *                                \- 6 pelvis - 7 knee - 8 foot tip
  *
  * Every joint j sits at its parent plus a fixed length along a direction turned by
  * bend_base[j] + bend_range[j] * f / (F - 1) degrees from the parent's direction. The angle
  * parent-j-child at j is then 180 degrees minus the child's turn, so it varies by exactly the
  * child's bend_range: a joint bends as much as its children's ranges say.
  */
struct Body
{
  std::vector<int> parents{-1, 0, 1, 2, 3, 4, 2, 6, 7};
  std::vector<double> lengths{0.0, 0.25, 0.35, 0.3, 0.28, 0.12, 0.4, 0.45, 0.42};
  std::vector<double> bend_base{0.0, -90.0, 10.0, 60.0, -35.0, 25.0, -40.0, 30.0, -50.0};
  std::vector<double> bend_range{0.0, 15.0, 20.0, 45.0, 30.0, 25.0, 35.0, 50.0, 40.0};

  Skeleton
  skeleton (int frames = kFrames) const
  {
    std::vector<std::vector<Skeleton::Position>> positions (frames);
    for (int f = 0; f < frames; ++f)
    {
      const double t = frames > 1 ? static_cast<double> (f) / (frames - 1) : 0.0;
      std::vector<double> heading (parents.size (), 0.0);
      positions[f].resize (parents.size ());
      positions[f][0] = Eigen::Vector3d (0.1, 1.9, 0.0);
      for (std::size_t j = 1; j < parents.size (); ++j)
      {
        const int p = parents[j];
        heading[j] = heading[p] + (bend_base[j] + bend_range[j] * t) * kPi / 180.0;
        const Eigen::Vector3d direction (std::cos (heading[j]), std::sin (heading[j]), 0.0);
        positions[f][j] = *positions[f][p] + lengths[j] * direction;
      }
    }
    return makeSkeleton (parents, std::move (positions));
  }
};

/** \a skeleton without joint \a k: k's children hang from k's parent, ids renumbered. */
Skeleton
removeJoint (const Skeleton& skeleton, int k)
{
  std::vector<int> new_id (skeleton.jointCount (), -1);
  for (int j = 0, next = 0; j < skeleton.jointCount (); ++j)
    if (j != k)
      new_id[j] = next++;
  std::vector<int> parents;
  for (int j = 0; j < skeleton.jointCount (); ++j)
  {
    if (j == k)
      continue;
    int parent = skeleton.joints[j].parent;
    if (parent == k)
      parent = skeleton.joints[k].parent;
    parents.push_back (parent < 0 ? -1 : new_id[parent]);
  }
  std::vector<std::vector<Skeleton::Position>> positions;
  for (const auto& frame : skeleton.positions)
  {
    positions.emplace_back ();
    for (int j = 0; j < skeleton.jointCount (); ++j)
      if (j != k)
        positions.back ().push_back (frame[j]);
  }
  return makeSkeleton (parents, std::move (positions));
}

/** \a skeleton with every known position moved by \a distance in a random direction. */
Skeleton
displaced (Skeleton skeleton, double distance, unsigned seed)
{
  std::mt19937 random (seed);
  std::normal_distribution<double> normal;
  for (auto& frame : skeleton.positions)
    for (auto& position : frame)
      if (position)
      {
        const Eigen::Vector3d direction =
            Eigen::Vector3d (normal (random), normal (random), normal (random)).normalized ();
        *position += distance * direction;
      }
  return skeleton;
}

double
bruteForceAssignment (const Eigen::MatrixXd& cost)
{
  if (cost.rows () > cost.cols ())
    return bruteForceAssignment (cost.transpose ());
  std::vector<int> columns (cost.cols ());
  std::iota (columns.begin (), columns.end (), 0);
  double best = std::numeric_limits<double>::infinity ();
  do
  {
    double total = 0.0;
    for (int r = 0; r < cost.rows (); ++r)
      total += cost (r, columns[r]);
    best = std::min (best, total);
  } while (std::next_permutation (columns.begin (), columns.end ()));
  return best;
}

/** Total of the greedy matching: take the cheapest remaining pair until a side runs out. */
double
greedyAssignment (Eigen::MatrixXd cost)
{
  double total = 0.0;
  const double taken = std::numeric_limits<double>::infinity ();
  for (Eigen::Index k = 0; k < std::min (cost.rows (), cost.cols ()); ++k)
  {
    Eigen::Index r, c;
    total += cost.minCoeff (&r, &c);
    cost.row (r).setConstant (taken);
    cost.col (c).setConstant (taken);
  }
  return total;
}

void
expectOneToOne (const std::vector<int>& assignment, Eigen::Index rows, Eigen::Index cols)
{
  ASSERT_EQ (static_cast<Eigen::Index> (assignment.size ()), rows);
  std::vector<int> used;
  for (const int c : assignment)
    if (c != kUnassigned)
    {
      EXPECT_GE (c, 0);
      EXPECT_LT (c, cols);
      used.push_back (c);
    }
  EXPECT_EQ (static_cast<Eigen::Index> (used.size ()), std::min (rows, cols));
  std::sort (used.begin (), used.end ());
  EXPECT_EQ (std::adjacent_find (used.begin (), used.end ()), used.end ());
}

}  // namespace

// --- Hungarian method -------------------------------------------------------------------------

TEST (Hungarian, FindsTheOptimumWhereGreedyFails)
{
  Eigen::MatrixXd cost (3, 3);
  cost << 1, 2, 9,
          2, 9, 9,
          9, 9, 3;
  // Greedy takes (0,0) = 1, then is left with 9 + 3; the optimum is 2 + 2 + 3.
  ASSERT_GT (greedyAssignment (cost), 7.0 + 1e-9);
  const std::vector<int> assignment = solveAssignment (cost);
  EXPECT_THAT (assignment, ElementsAre (1, 0, 2));
  EXPECT_DOUBLE_EQ (assignmentCost (cost, assignment), 7.0);
}

TEST (Hungarian, MatchesBruteForceOnRandomRectangularMatrices)
{
  std::mt19937 random (12345);
  std::uniform_int_distribution<int> size (1, 6);
  std::uniform_real_distribution<double> value (0.0, 10.0);
  std::uniform_int_distribution<int> small_integer (0, 3);  // many ties
  for (int trial = 0; trial < 300; ++trial)
  {
    Eigen::MatrixXd cost (size (random), size (random));
    for (Eigen::Index i = 0; i < cost.size (); ++i)
      cost.data ()[i] = trial % 3 == 0 ? small_integer (random) : value (random);
    const std::vector<int> assignment = solveAssignment (cost);
    expectOneToOne (assignment, cost.rows (), cost.cols ());
    EXPECT_NEAR (assignmentCost (cost, assignment), bruteForceAssignment (cost), 1e-9)
        << "trial " << trial << ":\n" << cost;
  }
}

TEST (Hungarian, HandlesEmptyAndNegativeAndRejectsNonFinite)
{
  EXPECT_TRUE (solveAssignment (Eigen::MatrixXd (0, 3)).empty ());
  EXPECT_THAT (solveAssignment (Eigen::MatrixXd (2, 0)), ElementsAre (kUnassigned, kUnassigned));
  Eigen::MatrixXd negative (2, 3);
  negative << -1, -5, 0,
              -4, -6, -2;
  EXPECT_DOUBLE_EQ (assignmentCost (negative, solveAssignment (negative)), -9.0);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero (2, 2);
  bad (1, 0) = std::numeric_limits<double>::infinity ();
  EXPECT_THROW (solveAssignment (bad), KinematicsException);
  bad (1, 0) = std::numeric_limits<double>::quiet_NaN ();
  EXPECT_THROW (solveAssignment (bad), KinematicsException);
}

// --- Which joints count -----------------------------------------------------------------------

TEST (CountedJoints, InteriorBendingTruthJointsAndDegreeTwoEstimatedJoints)
{
  const Skeleton body = Body ().skeleton ();
  EXPECT_THAT (countedTruthJoints (body), ElementsAre (1, 2, 3, 4, 6, 7));
  EXPECT_THAT (countedEstimateJoints (body), ElementsAre (1, 2, 3, 4, 6, 7));
  EXPECT_NEAR (bendAngleRange (body, 3, 4), 30.0, 1e-9);
  EXPECT_NEAR (bendAngleRange (body, 2, 6), 35.0, 1e-9);
}

TEST (CountedJoints, ANonBendingJointIsNotCounted)
{
  Body spec;
  spec.bend_range[5] = 0.0;  // the wrist (4) keeps its angle to the hand
  const Skeleton body = spec.skeleton ();
  EXPECT_NEAR (bendAngleRange (body, 4, 5), 0.0, 1e-9);
  EXPECT_THAT (countedTruthJoints (body), ElementsAre (1, 2, 3, 6, 7));
  // The estimate's wrist still has two bones, so it counts there and costs precision.
  const EvaluationResult result = evaluateSkeleton (body, body, kScale);
  EXPECT_THAT (result.counted_truth, ElementsAre (1, 2, 3, 6, 7));
  EXPECT_DOUBLE_EQ (result.recall, 1.0);
  EXPECT_DOUBLE_EQ (result.precision, 5.0 / 6.0);
  EXPECT_NEAR (result.joint_error_mean, 0.0, 1e-12);
}

TEST (CountedJoints, TheBendThresholdIsTenDegrees)
{
  Body spec;
  spec.bend_range[5] = 9.0;
  EXPECT_THAT (countedTruthJoints (spec.skeleton ()), ElementsAre (1, 2, 3, 6, 7));
  spec.bend_range[5] = 11.0;
  EXPECT_THAT (countedTruthJoints (spec.skeleton ()), ElementsAre (1, 2, 3, 4, 6, 7));
}

TEST (CountedJoints, ABranchingJointCountsWhenAnyChildBends)
{
  Body spec;
  spec.bend_range[3] = 0.0;  // chest-elbow fixed, chest-pelvis still bends
  EXPECT_THAT (countedTruthJoints (spec.skeleton ()), ElementsAre (1, 2, 3, 4, 6, 7));
  spec.bend_range[6] = 0.0;
  EXPECT_THAT (countedTruthJoints (spec.skeleton ()), ElementsAre (1, 3, 4, 6, 7));
}

TEST (CountedJoints, ArticulatedFlagsReplaceTheAngleTestButTipsAndRootNeverCount)
{
  Body spec;
  spec.bend_range[5] = 0.0;
  Skeleton truth = spec.skeleton ();
  truth.articulated.assign (truth.jointCount (), true);
  truth.articulated[3] = false;  // bends, but the flags say otherwise
  EXPECT_THAT (countedTruthJoints (truth), ElementsAre (1, 2, 4, 6, 7));
}

TEST (CountedJoints, BendAngleSkipsUnknownFrames)
{
  Body spec;
  spec.bend_range[5] = 0.0;
  Skeleton body = spec.skeleton ();
  // Only the frames where all three joints are known matter: a wild hand in a frame where the
  // wrist is unknown must not make the wrist bend.
  body.positions[7][4].reset ();
  body.positions[7][5] = Eigen::Vector3d (5.0, -3.0, 2.0);
  EXPECT_NEAR (bendAngleRange (body, 4, 5), 0.0, 1e-9);
  EXPECT_THAT (countedTruthJoints (body), ElementsAre (1, 2, 3, 6, 7));
}

// --- Figures ----------------------------------------------------------------------------------

TEST (Evaluation, IdenticalSkeletonsScorePerfectly)
{
  const Skeleton body = Body ().skeleton ();
  const EvaluationResult result = evaluateSkeleton (body, body, kScale);
  EXPECT_NEAR (result.joint_error_mean, 0.0, 1e-12);
  EXPECT_NEAR (result.joint_error_max, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ (result.recall, 1.0);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  EXPECT_NEAR (result.bone_length_cv, 0.0, 1e-9);
  EXPECT_TRUE (std::isnan (result.interval_hits));  // no topology changes
  EXPECT_EQ (result.interval_false, 0);
  ASSERT_EQ (result.matches.size (), 6u);
  for (const JointMatch& match : result.matches)
    EXPECT_EQ (match.estimate, match.truth);
  EXPECT_TRUE (result.dropped.empty ());
  EXPECT_DOUBLE_EQ (result.scale, kScale);
}

TEST (Evaluation, EveryJointMovedByDScoresD)
{
  const Skeleton truth = Body ().skeleton ();
  for (const double percent : {0.5, 1.0, 3.0})
  {
    const Skeleton estimate = displaced (truth, percent / 100.0 * kScale, 7);
    const EvaluationResult result = evaluateSkeleton (estimate, truth, kScale);
    EXPECT_NEAR (result.joint_error_mean, percent, 1e-9);
    EXPECT_NEAR (result.joint_error_max, percent, 1e-9);
    EXPECT_DOUBLE_EQ (result.recall, 1.0);
    EXPECT_DOUBLE_EQ (result.precision, 1.0);
    for (const JointMatch& match : result.matches)
    {
      EXPECT_EQ (match.estimate, match.truth);
      EXPECT_NEAR (match.error, percent, 1e-9);
    }
  }
}

TEST (Evaluation, DistancesAreInPercentOfTheScale)
{
  const Skeleton truth = Body ().skeleton ();
  const Skeleton estimate = displaced (truth, 0.02, 3);
  EXPECT_NEAR (evaluateSkeleton (estimate, truth, 2.0).joint_error_mean, 1.0, 1e-9);
  EXPECT_NEAR (evaluateSkeleton (estimate, truth, 1.0).joint_error_mean, 2.0, 1e-9);
}

TEST (Evaluation, AMissingEstimatedJointLowersRecallByOneOverN)
{
  const Skeleton truth = Body ().skeleton ();
  const EvaluationResult full = evaluateSkeleton (truth, truth, kScale);
  const std::size_t n = full.counted_truth.size ();
  ASSERT_EQ (n, 6u);
  for (const int missing : {1, 3, 7})
  {
    const EvaluationResult result = evaluateSkeleton (removeJoint (truth, missing), truth, kScale);
    EXPECT_DOUBLE_EQ (result.recall, full.recall - 1.0 / n) << "without joint " << missing;
    EXPECT_DOUBLE_EQ (result.precision, 1.0);
    EXPECT_NEAR (result.joint_error_mean, 0.0, 1e-12);
    for (const JointMatch& match : result.matches)
      EXPECT_NE (match.truth, missing);
  }
}

TEST (Evaluation, PairsAboveFivePercentAreDropped)
{
  const Skeleton truth = Body ().skeleton ();
  for (const double elbow_percent : {4.9, 5.1, 6.0})
  {
    Skeleton estimate = displaced (truth, 0.01 * kScale, 11);
    for (int f = 0; f < estimate.frameCount (); ++f)
      estimate.positions[f][3] = *truth.positions[f][3] +
                                 elbow_percent / 100.0 * kScale * Eigen::Vector3d (0.0, 0.6, 0.8);
    const EvaluationResult result = evaluateSkeleton (estimate, truth, kScale);
    if (elbow_percent < 5.0)
    {
      EXPECT_DOUBLE_EQ (result.recall, 1.0);
      EXPECT_NEAR (result.joint_error_max, elbow_percent, 1e-9);
      EXPECT_NEAR (result.joint_error_mean, (5.0 + elbow_percent) / 6.0, 1e-9);
      EXPECT_TRUE (result.dropped.empty ());
    }
    else
    {
      EXPECT_DOUBLE_EQ (result.recall, 5.0 / 6.0);
      EXPECT_DOUBLE_EQ (result.precision, 5.0 / 6.0);
      EXPECT_NEAR (result.joint_error_mean, 1.0, 1e-9);
      EXPECT_NEAR (result.joint_error_max, 1.0, 1e-9);
      ASSERT_EQ (result.dropped.size (), 1u);
      EXPECT_EQ (result.dropped[0].estimate, 3);
      EXPECT_EQ (result.dropped[0].truth, 3);
      EXPECT_NEAR (result.dropped[0].error, elbow_percent, 1e-9);
    }
  }
}

TEST (Evaluation, TheMatchDistanceIsASetting)
{
  const Skeleton truth = Body ().skeleton ();
  const Skeleton estimate = displaced (truth, 0.06 * kScale, 5);
  SkeletonEvaluator evaluator;
  evaluator.setInputEstimate (std::make_shared<Skeleton> (estimate));
  evaluator.setInputTruth (std::make_shared<Skeleton> (truth));
  evaluator.setScale (kScale);
  EXPECT_DOUBLE_EQ (evaluator.getMaxMatchDistance (), 0.05);
  EXPECT_DOUBLE_EQ (evaluator.getBendAngleThreshold (), 10.0);
  EXPECT_EQ (evaluator.getIntervalTolerance (), 2);
  EvaluationResult result;
  evaluator.evaluate (result);
  EXPECT_DOUBLE_EQ (result.recall, 0.0);
  EXPECT_TRUE (std::isnan (result.joint_error_mean));
  EXPECT_EQ (result.dropped.size (), 6u);
  evaluator.setMaxMatchDistance (0.07);
  evaluator.evaluate (result);
  EXPECT_DOUBLE_EQ (result.recall, 1.0);
  EXPECT_NEAR (result.joint_error_mean, 6.0, 1e-9);
}

TEST (Evaluation, TheOptimalAssignmentBeatsNearestNeighbours)
{
  // In percent of s = 100: truth joints g1 = 0 and g2 = 3.5, estimated e1 = 1 and e2 = -2.5 on
  // a line. Greedy pairs the closest e1-g1 (1) and is left with e2-g2 (6, dropped); the optimum
  // e1-g2 + e2-g1 = 2.5 + 2.5 keeps both.
  const double scale = 100.0;
  auto at = [] (double x, double y) { return Skeleton::Position (Eigen::Vector3d (x, y, 0.0)); };
  Skeleton truth =
      makeSkeleton ({-1, 0, 1, 2}, {{at (0, 10), at (0, 0), at (3.5, 0), at (3.5, 10)}});
  truth.articulated = {false, true, true, false};
  const Skeleton estimate =
      makeSkeleton ({-1, 0, 1, 2}, {{at (1, -10), at (1, 0), at (-2.5, 0), at (-2.5, -10)}});
  const EvaluationResult result = evaluateSkeleton (estimate, truth, scale);
  ASSERT_EQ (result.matches.size (), 2u);
  EXPECT_EQ (result.matches[0].truth, 1);
  EXPECT_EQ (result.matches[0].estimate, 2);
  EXPECT_EQ (result.matches[1].truth, 2);
  EXPECT_EQ (result.matches[1].estimate, 1);
  EXPECT_NEAR (result.joint_error_mean, 2.5, 1e-9);
  EXPECT_DOUBLE_EQ (result.recall, 1.0);
}

TEST (Evaluation, FramesWithUnknownPositionsAreSkippedInCosts)
{
  const Skeleton truth_full = Body ().skeleton ();
  const double d = 0.015 * kScale;
  Skeleton estimate = displaced (truth_full, d, 21);
  Skeleton truth = truth_full;
  for (int f = 0; f < 5; ++f)
    estimate.positions[f][3].reset ();
  for (int f = 10; f < 13; ++f)
    truth.positions[f][6].reset ();
  const EvaluationResult result = evaluateSkeleton (estimate, truth, kScale);
  EXPECT_DOUBLE_EQ (result.recall, 1.0);
  ASSERT_EQ (result.matches.size (), 6u);
  for (const JointMatch& match : result.matches)
    EXPECT_NEAR (match.error, 1.5, 1e-9) << "joint " << match.truth;
  EXPECT_NEAR (meanJointDistance (estimate, 3, truth, 3), d, 1e-12);
  EXPECT_NEAR (meanJointDistance (estimate, 6, truth, 6), d, 1e-12);
}

TEST (Evaluation, AJointNeverKnownCannotBeMatched)
{
  const Skeleton truth = Body ().skeleton ();
  Skeleton estimate = truth;
  for (auto& frame : estimate.positions)
    frame[7].reset ();
  EXPECT_TRUE (std::isinf (meanJointDistance (estimate, 7, truth, 7)));
  const EvaluationResult result = evaluateSkeleton (estimate, truth, kScale);
  EXPECT_DOUBLE_EQ (result.recall, 5.0 / 6.0);
  EXPECT_NEAR (result.joint_error_max, 0.0, 1e-12);
  ASSERT_EQ (result.dropped.size (), 1u);
  EXPECT_EQ (result.dropped[0].estimate, 7);
  EXPECT_TRUE (std::isinf (result.dropped[0].error));
}

TEST (Evaluation, WithoutCountedTruthJointsRecallIsUndefined)
{
  Skeleton truth = Body ().skeleton ();
  truth.articulated.assign (truth.jointCount (), false);
  const EvaluationResult result = evaluateSkeleton (truth, truth, kScale);
  EXPECT_TRUE (result.counted_truth.empty ());
  EXPECT_TRUE (std::isnan (result.recall));
  EXPECT_DOUBLE_EQ (result.precision, 0.0);
  EXPECT_TRUE (std::isnan (result.joint_error_mean));
  EXPECT_TRUE (std::isnan (result.joint_error_max));
  EXPECT_TRUE (result.matches.empty ());
}

TEST (Evaluation, BadInputThrows)
{
  const Skeleton truth = Body ().skeleton ();
  const Skeleton shorter = Body ().skeleton (kFrames - 1);
  try
  {
    evaluateSkeleton (shorter, truth, kScale);
    FAIL () << "differing frame counts were accepted";
  }
  catch (const KinematicsException& error)
  {
    EXPECT_THAT (error.what (), HasSubstr ("20 frames"));
    EXPECT_THAT (error.what (), HasSubstr ("21"));
  }
  EXPECT_THROW (evaluateSkeleton (truth, truth, 0.0), KinematicsException);
  EXPECT_THROW (evaluateSkeleton (truth, truth, std::nan ("")), KinematicsException);
  Skeleton broken = truth;
  broken.joints[2].parent = 5;  // a cycle 2 -> 5 -> 4 -> 3 -> 2
  try
  {
    evaluateSkeleton (broken, truth, kScale);
    FAIL () << "an invalid estimate was accepted";
  }
  catch (const KinematicsException& error)
  {
    EXPECT_THAT (error.what (), HasSubstr ("estimate"));
  }
  SkeletonEvaluator evaluator;
  EvaluationResult result;
  EXPECT_THROW (evaluator.evaluate (result), KinematicsException);
}

TEST (BoneLengthCv, ZeroForFixedLengths)
{
  EXPECT_NEAR (boneLengthCv (Body ().skeleton ()), 0.0, 1e-9);
}

TEST (BoneLengthCv, KnownVariationSkippingUnknownFrames)
{
  // Bone 0-1 alternates 1.1 and 0.9 (mean 1, population std 0.1: 10%); bone 1-2 stays 1 (0%).
  auto at = [] (double x, double y) { return Skeleton::Position (Eigen::Vector3d (x, y, 0.0)); };
  std::vector<std::vector<Skeleton::Position>> positions;
  for (int f = 0; f < 6; ++f)
  {
    const double x = f % 2 == 0 ? 1.1 : 0.9;
    positions.push_back ({at (0, 0), at (x, 0), at (x, 1)});
  }
  // Unknown joints: frames where a bone end is missing do not enter that bone's figure.
  positions.push_back ({at (0, 0), Skeleton::Position (), at (7, 7)});
  positions.push_back ({Skeleton::Position (), at (5.0, 0), at (5.0, 1)});
  const Skeleton skeleton = makeSkeleton ({-1, 0, 1}, positions);
  const std::vector<double> variations = boneLengthVariations (skeleton);
  ASSERT_EQ (variations.size (), 2u);
  EXPECT_NEAR (variations[0], 0.1, 1e-12);
  EXPECT_NEAR (variations[1], 0.0, 1e-12);
  EXPECT_NEAR (boneLengthCv (skeleton), 5.0, 1e-10);
  EXPECT_NEAR (evaluateSkeleton (skeleton, skeleton, 1.0).bone_length_cv, 5.0, 1e-10);
}

TEST (BoneLengthCv, BonesKnownInOneFrameAreLeftOut)
{
  auto at = [] (double x) { return Skeleton::Position (Eigen::Vector3d (x, 0.0, 0.0)); };
  const Skeleton skeleton = makeSkeleton (
      {-1, 0, 1}, {{at (0), at (1.1), at (3)}, {at (0), at (0.9), Skeleton::Position ()}});
  const std::vector<double> variations = boneLengthVariations (skeleton);
  EXPECT_NEAR (variations[0], 0.1, 1e-12);
  EXPECT_TRUE (std::isnan (variations[1]));
  EXPECT_NEAR (boneLengthCv (skeleton), 10.0, 1e-10);
  const Skeleton single = makeSkeleton ({-1, 0}, {{at (0), at (1)}});
  EXPECT_TRUE (std::isnan (boneLengthCv (single)));
}

// --- Intervals --------------------------------------------------------------------------------

TEST (Intervals, HitsAndFalseStarts)
{
  const std::vector<int> changes{10, 30};
  IntervalScore score = scoreIntervals ({{0, 11}, {12, 28}, {29, 49}, {50, 59}}, changes);
  EXPECT_DOUBLE_EQ (score.hits, 1.0);
  EXPECT_THAT (score.hit_changes, ElementsAre (10, 30));
  EXPECT_THAT (score.false_starts, ElementsAre (50));

  score = scoreIntervals ({{0, 12}, {13, 59}}, changes);  // 3 frames off: neither hit nor near
  EXPECT_DOUBLE_EQ (score.hits, 0.0);
  EXPECT_THAT (score.false_starts, ElementsAre (13));

  score = scoreIntervals ({{0, 7}, {8, 31}, {32, 59}}, changes);  // exactly 2 frames off
  EXPECT_DOUBLE_EQ (score.hits, 1.0);
  EXPECT_TRUE (score.false_starts.empty ());

  score = scoreIntervals ({{0, 59}}, changes);
  EXPECT_DOUBLE_EQ (score.hits, 0.0);
  EXPECT_TRUE (score.false_starts.empty ());
}

TEST (Intervals, FrameZeroIsNotADetectedChange)
{
  // The first interval's start is the start of the sequence: it neither hits a change at
  // frame 1 nor counts as a false start.
  IntervalScore score = scoreIntervals ({{0, 20}, {21, 40}}, {1});
  EXPECT_DOUBLE_EQ (score.hits, 0.0);
  EXPECT_THAT (score.false_starts, ElementsAre (21));
  score = scoreIntervals ({{0, 1}, {2, 40}}, {1});
  EXPECT_DOUBLE_EQ (score.hits, 1.0);
}

TEST (Intervals, WithoutChangesHitsAreUndefinedAndEveryStartIsFalse)
{
  const IntervalScore score = scoreIntervals ({{0, 9}, {10, 19}, {20, 29}}, {});
  EXPECT_TRUE (std::isnan (score.hits));
  EXPECT_THAT (score.false_starts, ElementsAre (10, 20));
}

TEST (Intervals, EvaluatorReportsTheTruthsChanges)
{
  Skeleton truth = Body ().skeleton ();
  truth.topology_changes = {5, 15};
  Skeleton estimate = truth;
  estimate.intervals = {{0, 5}, {6, 9}, {10, 20}};
  const EvaluationResult result = evaluateSkeleton (estimate, truth, kScale);
  EXPECT_DOUBLE_EQ (result.interval_hits, 0.5);
  EXPECT_EQ (result.interval_false, 1);
  EXPECT_THAT (result.hit_changes, ElementsAre (5));
  EXPECT_THAT (result.false_starts, ElementsAre (10));
  EXPECT_THAT (result.topology_changes, ElementsAre (5, 15));
}
