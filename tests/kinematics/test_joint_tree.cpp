// Section 6.3.2: redundant bones at a branch point removed by the minimum spanning tree
// weighted by bone-length variation.
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/joint_tree.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <utility>

using namespace pcl::kinematics;

TEST (JointTree, LengthVariationIsZeroForARigidLinkAndSkipsUnknownFrames)
{
  JointTracks tracks (4, std::vector<Skeleton::Position> (2));
  for (int f = 0; f < 4; ++f)
  {
    tracks[f][0] = Eigen::Vector3d::Zero ();
    tracks[f][1] = Eigen::Vector3d (std::cos (f), std::sin (f), 0.0);
  }
  EXPECT_NEAR (lengthVariation (tracks, 0, 1), 0.0, 1e-12);
  tracks[2][1] = Eigen::Vector3d (3.0, 0.0, 0.0);  // lengths 1, 1, 3, 1: std sqrt(0.75)
  EXPECT_NEAR (lengthVariation (tracks, 0, 1), std::sqrt (0.75), 1e-12);
  tracks[2][1].reset ();
  EXPECT_NEAR (lengthVariation (tracks, 0, 1), 0.0, 1e-12);
  for (int f = 1; f < 4; ++f)
    tracks[f][1].reset ();
  EXPECT_TRUE (std::isinf (lengthVariation (tracks, 0, 1)));
}

// Joints of one rigid part, measured with the same error: the link between neighbours weighs
// what the link across the whole part does, so the tree has no reason to prefer the long one.
TEST (JointTree, LengthVariationDoesNotFavourLongLinks)
{
  std::mt19937 random (91);
  std::normal_distribution<double> error (0.0, 0.01);
  // Joints 0, 1, 2 along a bar at x = 0, 0.2 and 1, each measured with its own error along x.
  const std::array<double, 3> along{0.0, 0.2, 1.0};
  JointTracks tracks (2000, std::vector<Skeleton::Position> (3));
  for (auto& frame : tracks)
    for (int j = 0; j < 3; ++j)
      frame[j] = Eigen::Vector3d (along[j] + error (random), 0.0, 0.0);
  // Each link's length varies by the two ends' errors: 0.01 * sqrt (2), within 5% over 2,000 frames.
  for (const auto& [a, b] : {std::pair<int, int>{0, 1}, {1, 2}, {0, 2}})
    EXPECT_NEAR (lengthVariation (tracks, a, b), 0.01 * std::sqrt (2.0), 0.05 * 0.01 * std::sqrt (2.0)) << a << "-" << b;
}

TEST (JointTree, RecoversAGeneratedBodysTreeFromAllPairsOfNeighbours)
{
  // Candidates: every true bone, plus every "shortcut" between two children of one joint
  // and between a joint and its grandchildren — what a branch point offers (Fig. 15).
  for (const char* preset : {"human", "quadruped", "octopus"})
  {
    synthetic::ArticulatedBodyGenerator generator;
    generator.setPreset (preset);
    generator.setFrameCount (25);
    generator.setSeed (7373);
    generator.setFixedConnectivity (true);
    synthetic::SyntheticSequence sequence;
    generator.generate (sequence);
    const Skeleton& truth = sequence.ground_truth;
    std::vector<std::pair<int, int>> candidates;
    for (int j = 0; j < truth.jointCount (); ++j)
    {
      const std::vector<int> children = truth.children (j);
      for (std::size_t a = 0; a < children.size (); ++a)
      {
        candidates.emplace_back (j, children[a]);
        for (std::size_t b = a + 1; b < children.size (); ++b)
          candidates.emplace_back (children[a], children[b]);
        for (int grandchild : truth.children (children[a]))
          candidates.emplace_back (j, grandchild);
      }
    }
    std::reverse (candidates.begin (), candidates.end ());  // order must not matter
    const std::vector<int> parents =
        spanningTreeByLengthVariation (truth.jointCount (), candidates, truth.positions, truth.root ());
    // Every link kept is rigid (a true bone, or two children of one rigid segment, which are
    // as rigid as a bone: Fig. 15 leaves that tie open); no kept link spans a joint that bends.
    int exact = 0;
    for (int j = 0; j < truth.jointCount (); ++j)
    {
      if (parents[j] < 0)
        continue;
      exact += parents[j] == truth.joints[j].parent;
      EXPECT_LT (lengthVariation (truth.positions, j, parents[j]), 1e-9)
          << preset << ": " << truth.joints[j].name << " - " << truth.joints[parents[j]].name;
    }
    EXPECT_EQ (parents[truth.root ()], -1);
    EXPECT_GE (exact, truth.jointCount () / 2) << preset;
  }
}

TEST (JointTree, ATipWithTwoCandidateBonesHangsFromTheSteadierOne)
{
  // Joints 0 (root), 1 and 2, and tip 3, which keeps its distance to 0 exactly and to 2 almost
  // (as a hand touching the body in one interval gathers a second leaf bone). A plain minimum
  // spanning tree links 0 - 3 - 2 through the tip; with the tip flagged, the joints are spanned
  // first (0 - 1 - 2) and the tip hangs from joint 0.
  JointTracks tracks;
  for (int f = 0; f < 10; ++f)
  {
    const double s = f % 2 == 0 ? 1.0 : -1.0;
    tracks.push_back ({Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (0, 0.5 + 0.1 * s, 0),
                       Eigen::Vector3d (1, 0.2 + 0.01 * s, 0), Eigen::Vector3d (1, 0, 0)});
  }
  const std::vector<std::pair<int, int>> candidates{{0, 1}, {1, 2}, {0, 3}, {2, 3}};
  const std::vector<int> plain = spanningTreeByLengthVariation (4, candidates, tracks, 0);
  EXPECT_EQ (plain, (std::vector<int>{-1, 2, 3, 0}));
  const std::vector<int> with_tip = spanningTreeByLengthVariation (4, candidates, tracks, 0, {false, false, false, true});
  EXPECT_EQ (with_tip, (std::vector<int>{-1, 0, 1, 0}));
  // A tip whose only candidate is another tip still joins the tree.
  const std::vector<int> chained = spanningTreeByLengthVariation (4, {{0, 1}, {1, 2}, {2, 3}}, tracks, 0, {false, false, true, true});
  EXPECT_EQ (chained, (std::vector<int>{-1, 0, 1, 2}));
  EXPECT_THROW (spanningTreeByLengthVariation (4, candidates, tracks, 0, {false, true}), KinematicsException);
}

TEST (JointTree, ATipHangsFromTheLastJointOfItsLimbRatherThanFromOneInside)
{
  // Shoulder 0 (root), elbow 1, wrist 2 and hand tip 3. The hand keeps its distance to the
  // elbow exactly and to the wrist only roughly (the wrist measured with noise), so the
  // steadiest of its two candidates is the elbow; but the wrist ends the tree of joints and is
  // nearer the hand, and a joint between two rigid parts is no end: the hand hangs from it.
  JointTracks tracks;
  for (int f = 0; f < 10; ++f)
  {
    const double bend = 0.1 * f, wrist_noise = f % 2 == 0 ? 0.02 : -0.02;
    const Eigen::Vector3d elbow (1, 0, 0), forearm (std::cos (bend), std::sin (bend), 0);
    tracks.push_back ({Eigen::Vector3d::Zero (), elbow, elbow + (0.5 + wrist_noise) * forearm, elbow + 0.8 * forearm});
  }
  const std::vector<bool> is_tip{false, false, false, true};
  ASSERT_LT (lengthVariation (tracks, 1, 3), lengthVariation (tracks, 2, 3));
  EXPECT_EQ (spanningTreeByLengthVariation (4, {{0, 1}, {1, 2}, {1, 3}, {2, 3}}, tracks, 0, is_tip),
             (std::vector<int>{-1, 0, 1, 2}));
  // Without a candidate to the wrist the hand still hangs from the elbow; and an end of the
  // tree farther from the hand than the elbow (the shoulder, as a contact's leaf bone could
  // give it) does not take it.
  EXPECT_EQ (spanningTreeByLengthVariation (4, {{0, 1}, {1, 2}, {1, 3}}, tracks, 0, is_tip), (std::vector<int>{-1, 0, 1, 1}));
  EXPECT_EQ (spanningTreeByLengthVariation (4, {{0, 1}, {1, 2}, {0, 3}, {1, 3}}, tracks, 0, is_tip),
             (std::vector<int>{-1, 0, 1, 1}));
}

TEST (JointTree, GroupsAreBridgedByTheirNearestJointsEvenWhenNoFrameMeasuresBoth)
{
  // Joints 0-1 and 2-3 are two groups. 4 joins no candidate bone and is measured only in
  // frames 6-9, while 0-3 are known in frames 0-5: no frame has 4 with any other joint. Tip 5,
  // known in every frame, is never bridged.
  JointTracks tracks (10, std::vector<Skeleton::Position> (6));
  for (int f = 0; f < 10; ++f)
  {
    const double x = 0.1 * f;  // the body walks along x
    if (f < 6)
    {
      tracks[f][0] = Eigen::Vector3d (x, 0, 0);
      tracks[f][1] = Eigen::Vector3d (x, 1, 0);
      tracks[f][2] = Eigen::Vector3d (x, 1.5, 0);
      tracks[f][3] = Eigen::Vector3d (x, 2.5, 0);
    }
    else
      tracks[f][4] = Eigen::Vector3d (x, 3.0, 0);
    tracks[f][5] = Eigen::Vector3d (x, -0.2, 0);
  }
  std::vector<std::pair<int, int>> bones{{0, 1}, {2, 3}, {0, 5}};
  bridgeJointGroups (tracks, {false, false, false, false, false, true}, bones);
  // 1-2 (0.5 apart in the same frames) first; then 4, which no frame measures with another
  // joint, to 3: 4 in frame 6 is 0.51 from 3 in frame 5, the nearest frames in time.
  EXPECT_EQ (bones, (std::vector<std::pair<int, int>>{{0, 1}, {2, 3}, {0, 5}, {1, 2}, {3, 4}}));
  EXPECT_NO_THROW (spanningTreeByLengthVariation (6, bones, tracks, 0, {false, false, false, false, false, true}));
}

TEST (JointTree, ACutOffJointIsReported)
{
  JointTracks tracks (3, std::vector<Skeleton::Position> (3, Eigen::Vector3d::Zero ()));
  EXPECT_THROW (spanningTreeByLengthVariation (3, {{0, 1}}, tracks, 0), KinematicsException);
  EXPECT_THROW (spanningTreeByLengthVariation (3, {{0, 5}}, tracks, 0), KinematicsException);
  EXPECT_THROW (spanningTreeByLengthVariation (3, {{0, 1}, {1, 2}}, tracks, 3), KinematicsException);
}

namespace {

/** A leg in the plane z = 0: hip (0, the root) - knee (1) - a point 1/3 down the shin (2) -
  * ankle (3) - toe (4, a tip), the knee bending by knee_degrees (f) and the ankle by
  * ankle_degrees (f). Joint 2 moves with the shin, so it never articulates. */
JointTracks
bendingLeg (int frames, double knee_degrees, double ankle_degrees)
{
  JointTracks tracks (static_cast<std::size_t> (frames), std::vector<Skeleton::Position> (5));
  for (int f = 0; f < frames; ++f)
  {
    const double phase = static_cast<double> (f) / (frames - 1);
    const double knee = knee_degrees * phase * M_PI / 180.0;
    const double ankle = ankle_degrees * (1.0 - phase) * M_PI / 180.0;
    const Eigen::Vector3d hip (0.0, 1.0, 0.0), knee_at (0.0, 0.55, 0.0);
    const Eigen::Vector3d shin (std::sin (knee), -std::cos (knee), 0.0);
    const Eigen::Vector3d ankle_at = knee_at + 0.45 * shin;
    const Eigen::Vector3d foot (std::sin (knee + ankle + M_PI / 2), -std::cos (knee + ankle + M_PI / 2), 0.0);
    tracks[f] = {hip, knee_at, Eigen::Vector3d (knee_at + 0.15 * shin), ankle_at, Eigen::Vector3d (ankle_at + 0.2 * foot)};
  }
  return tracks;
}

}  // namespace

TEST (JointTree, BoneAngleRangeIsThePercentileRangeOfTheAngleAtTheJoint)
{
  const JointTracks tracks = bendingLeg (41, 40.0, 30.0);
  // The knee's angle between hip and ankle goes from 180 to 140 degrees evenly: the 5th to
  // 95th percentile is 90% of the range.
  EXPECT_NEAR (boneAngleRange (tracks, 1, 0, 3), 0.9 * 40.0, 1e-9);
  EXPECT_NEAR (boneAngleRange (tracks, 1, 0, 3, 0.0), 40.0, 1e-9);  // untrimmed: the whole range
  EXPECT_THROW (boneAngleRange (tracks, 1, 0, 3, 0.5), KinematicsException);
  EXPECT_NEAR (boneAngleRange (tracks, 2, 1, 3), 0.0, 1e-6);
  JointTracks unknown = tracks;
  for (std::size_t f = 1; f < unknown.size (); ++f)
    unknown[f][2].reset ();
  EXPECT_TRUE (std::isinf (boneAngleRange (unknown, 2, 1, 3)));
}

TEST (JointTree, RemovesTheJointInTheMiddleOfARigidSegmentAndKeepsTheBendingOnes)
{
  JointTracks tracks = bendingLeg (41, 40.0, 30.0);
  // Measurement noise on the mid-shin joint, and one frame where it is far off the line: a few
  // degrees of jitter and a single outlier do not make it a joint.
  for (std::size_t f = 0; f < tracks.size (); ++f)
    *tracks[f][2] += Eigen::Vector3d (0.004 * std::sin (3.0 * f), 0.0, 0.004 * std::cos (5.0 * f));
  *tracks[7][2] += Eigen::Vector3d (0.05, 0.0, 0.0);
  const std::vector<int> limb{0, 0, 0, 0, 0};
  const std::vector<bool> is_tip{false, false, false, false, true};
  std::vector<int> parent{-1, 0, 1, 2, 3};
  EXPECT_EQ (removeStraightJoints (tracks, limb, is_tip, parent, 8.0), 1);
  EXPECT_EQ (parent, (std::vector<int>{-1, 0, -2, 1, 3}));

  // A knee that bends by less than the minimum goes too; the ankle (bending 30) stays.
  JointTracks stiff_knee = bendingLeg (41, 6.0, 30.0);
  parent = {-1, 0, 1, 2, 3};
  EXPECT_EQ (removeStraightJoints (stiff_knee, limb, is_tip, parent, 8.0), 2);
  EXPECT_EQ (parent, (std::vector<int>{-1, -2, -2, 0, 3}));

  // A neighbour on the trunk (no limb; the knee here, as a hip is) does not protect it: a cut
  // between a limb's first joint and the trunk is inside one segment all the same.
  parent = {-1, 0, 1, 2, 3};
  EXPECT_EQ (removeStraightJoints (tracks, {0, -1, 0, 0, 0}, is_tip, parent, 8.0), 1);
  EXPECT_EQ (parent, (std::vector<int>{-1, 0, -2, 1, 3}));

  // 0 removes nothing.
  parent = {-1, 0, 1, 2, 3};
  EXPECT_EQ (removeStraightJoints (tracks, limb, is_tip, parent, 0.0), 0);
  EXPECT_EQ (parent, (std::vector<int>{-1, 0, 1, 2, 3}));
}

TEST (JointTree, PerFrameJitterDoesNotMakeAStraightJointBend)
{
  // Every joint of the leg jitters from frame to frame (a noisy capture), enough that the
  // mid-shin joint's angle spans more than 8 degrees; its bend, read through a running median
  // over 5 frames, does not. A knee bending by 16 degrees over the sequence still does.
  std::mt19937 random (17);
  std::normal_distribution<double> jitter (0.0, 0.005);
  JointTracks tracks = bendingLeg (60, 16.0, 30.0);
  for (auto& frame : tracks)
    for (auto& joint : frame)
      *joint += Eigen::Vector3d (jitter (random), jitter (random), jitter (random));
  ASSERT_GT (boneAngleRange (tracks, 2, 1, 3), 8.0);  // what the angles alone would read
  const std::vector<int> limb{0, 0, 0, 0, 0};
  const std::vector<bool> is_tip{false, false, false, false, true};
  std::vector<int> parent{-1, 0, 1, 2, 3};
  EXPECT_EQ (removeStraightJoints (tracks, limb, is_tip, parent, 8.0), 1);
  EXPECT_EQ (parent, (std::vector<int>{-1, 0, -2, 1, 3}));
  // Read frame by frame (exact measurements, where a bend in one frame is a bend), it stays.
  parent = {-1, 0, 1, 2, 3};
  EXPECT_EQ (removeStraightJoints (tracks, limb, is_tip, parent, 8.0, 0.05, kDefaultStraightMeanAngle, 1), 0);
  EXPECT_THROW (removeStraightJoints (tracks, limb, is_tip, parent, 8.0, 0.05, kDefaultStraightMeanAngle, 0),
                KinematicsException);
}

TEST (JointTree, OffTheLimbsAStraightJointGoesWhenInLineAndStaysAtACorner)
{
  const JointTracks tracks = bendingLeg (41, 40.0, 30.0);
  const std::vector<bool> is_tip{false, false, false, false, true};
  // The mid-shin joint, in line with the knee and the ankle, goes wherever it lies: its
  // neighbour on another limb (a joint where two cones meet), or on no limb at all (a leg
  // whose leaf Step II lost).
  for (const std::vector<int>& limb : {std::vector<int>{0, 0, 0, 1, 1}, std::vector<int>{0, 0, -1, 0, 0},
                                       std::vector<int>{-1, -1, -1, -1, -1}})
  {
    std::vector<int> parent{-1, 0, 1, 2, 3};
    EXPECT_EQ (removeStraightJoints (tracks, limb, is_tip, parent, 8.0), 1);
    EXPECT_EQ (parent, (std::vector<int>{-1, 0, -2, 1, 3}));
  }
  // With min_mean_angle above 180, only joints inside one limb go.
  std::vector<int> parent{-1, 0, 1, 2, 3};
  EXPECT_EQ (removeStraightJoints (tracks, {0, 0, -1, 0, 0}, is_tip, parent, 8.0, 0.05, 181.0), 0);

  // A corner that does not bend: a hip 0.15 to the side of the pelvis, the thigh hanging
  // straight down from it and swinging by 3 degrees (the bone angle stays near 90). On no limb
  // it is kept, where two parts meet; inside one limb it would go.
  JointTracks corner (41);
  for (std::size_t f = 0; f < corner.size (); ++f)
  {
    const double swing = 3.0 * M_PI / 180.0 * std::sin (0.3 * static_cast<double> (f));
    const Eigen::Vector3d pelvis (0.0, 1.0, 0.0), hip (0.15, 1.0, 0.0);
    corner[f] = {pelvis, hip, Eigen::Vector3d (hip + 0.45 * Eigen::Vector3d (0.0, -std::cos (swing), std::sin (swing)))};
  }
  EXPECT_NEAR (meanBoneAngle (corner, 1, 0, 2), 90.0, 0.1);
  const std::vector<bool> leaf_tip{false, false, true};
  std::vector<int> tree{-1, 0, 1};
  EXPECT_EQ (removeStraightJoints (corner, {-1, -1, -1}, leaf_tip, tree, 8.0), 0);
  EXPECT_EQ (removeStraightJoints (corner, {0, 0, 0}, leaf_tip, tree, 8.0), 1);

  // The root, however straight, stays: rooted at the mid-shin joint, nothing goes but the
  // knee if it is straight, and it is not.
  std::vector<int> rooted{1, 2, -1, 2, 3};
  EXPECT_EQ (removeStraightJoints (tracks, {0, 0, 0, 0, 0}, is_tip, rooted, 8.0), 0);
  EXPECT_THROW (removeStraightJoints (tracks, {0, 0}, is_tip, parent, 8.0), KinematicsException);
}

TEST (JointTree, CoincidentJointsPairTheNearestFirstAndEachJointOnce)
{
  // Along a swinging arm (metres): a shoulder, an elbow measured twice (1 cm apart, and 1.2 cm
  // where one is off to the side), and a wrist 3 cm past the second elbow, measured twice
  // 0.9 cm apart.
  JointTracks tracks (30);
  for (std::size_t f = 0; f < tracks.size (); ++f)
  {
    const double swing = 0.5 * std::sin (0.2 * static_cast<double> (f));
    const Eigen::Vector3d along (std::cos (swing), std::sin (swing), 0.0);
    const Eigen::Vector3d shoulder (0.0, 1.4, 0.0);
    tracks[f] = {shoulder, shoulder + 0.30 * along, shoulder + 0.31 * along, shoulder + 0.34 * along,
                 shoulder + 0.349 * along};
    if (f % 3 == 0)
      tracks[f][1].reset ();  // unknown frames do not count
    if (f % 3 == 1)
      tracks[f][2] = *tracks[f][2] + Eigen::Vector3d (0.0, 0.0, 0.006);
  }
  EXPECT_NEAR (meanJointDistance (tracks, 0, 3), 0.34, 1e-12);
  EXPECT_NEAR (meanJointDistance (tracks, 1, 2), 0.5 * (0.01 + std::hypot (0.01, 0.006)), 1e-12);

  // Within 3.5 cm: the two wrists (0.9 cm), then the two elbows (1.1 cm). The second elbow is
  // within 3 cm of the first wrist too, but each joint pairs once, with its nearest.
  using Pairs = std::vector<std::pair<int, int>>;
  EXPECT_EQ (coincidentJoints (tracks, 0.035), (Pairs{{3, 4}, {1, 2}}));
  EXPECT_EQ (coincidentJoints (tracks, 0.0105), (Pairs{{3, 4}}));
  EXPECT_TRUE (coincidentJoints (tracks, 0.008).empty ());

  // Joints never known together (two intervals' joints) pair with nothing.
  JointTracks apart (4, std::vector<Skeleton::Position> (2));
  apart[0][0] = apart[1][0] = Eigen::Vector3d::Zero ();
  apart[2][1] = apart[3][1] = Eigen::Vector3d::Zero ();
  EXPECT_TRUE (std::isinf (meanJointDistance (apart, 0, 1)));
  EXPECT_TRUE (coincidentJoints (apart, 1.0).empty ());
}

TEST (JointTree, AShortBoneJoinsOneJointMeasuredTwice)
{
  // The knee measured twice, the copy (2) 1 cm down the shin, between the knee (1) and the
  // ankle (3); the toe (4, a tip) 1 cm past the ankle. The copy is unknown in frame 3 and the
  // knee in frame 5.
  JointTracks tracks = bendingLeg (41, 40.0, 30.0);
  for (std::size_t f = 0; f < tracks.size (); ++f)
  {
    const Eigen::Vector3d knee = *tracks[f][1], ankle = *tracks[f][3];
    tracks[f][2] = Eigen::Vector3d (knee + 0.01 * (ankle - knee).normalized ());
    tracks[f][4] = Eigen::Vector3d (ankle + 0.01 * (ankle - knee).normalized ());
  }
  tracks[3][2].reset ();
  tracks[5][1].reset ();
  const JointTracks measured = tracks;
  const std::vector<bool> is_tip{false, false, false, false, true};
  std::vector<int> parent{-1, 0, 1, 2, 3};

  // 0 unites nothing.
  EXPECT_TRUE (uniteShortBones (tracks, is_tip, parent, 0.0).empty ());
  EXPECT_EQ (parent, (std::vector<int>{-1, 0, 1, 2, 3}));

  // Below 3 cm the copy goes into its parent, the knee, which moves half way to it (to the copy
  // where the knee is unknown, and stays where the copy is); the ankle takes the knee as its
  // parent. The toe is as near the ankle, but a tip is where a limb ends, not a second joint.
  const std::vector<std::pair<int, int>> united = uniteShortBones (tracks, is_tip, parent, 0.03);
  EXPECT_EQ (united, (std::vector<std::pair<int, int>>{{2, 1}}));
  EXPECT_EQ (parent, (std::vector<int>{-1, 0, -2, 1, 3}));
  for (std::size_t f = 0; f < tracks.size (); ++f)
  {
    SCOPED_TRACE (f);
    ASSERT_TRUE (tracks[f][1]);
    const Eigen::Vector3d expected = f == 3 ? *measured[f][1] : f == 5 ? *measured[f][2]
                                                                       : 0.5 * (*measured[f][1] + *measured[f][2]);
    EXPECT_LT ((*tracks[f][1] - expected).norm (), 1e-12);
    EXPECT_EQ (tracks[f][0], measured[f][0]);
    EXPECT_EQ (tracks[f][3], measured[f][3]);
  }

  // The shortest bone goes first and a united joint is measured again: below 0.5 the copy goes
  // (0.01), then the ankle (0.445 from the united knee), and the knee, now half way down the
  // shin, is too far from the hip (0.68 when straight) to go.
  parent = {-1, 0, 1, 2, 3};
  tracks = measured;
  EXPECT_EQ (uniteShortBones (tracks, is_tip, parent, 0.5), (std::vector<std::pair<int, int>>{{2, 1}, {3, 1}}));
  EXPECT_EQ (parent, (std::vector<int>{-1, 0, -2, -2, 1}));
  EXPECT_THROW (uniteShortBones (tracks, {false}, parent, 0.03), KinematicsException);
}
