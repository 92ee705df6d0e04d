// Section 6.3.2: redundant bones at a branch point removed by the minimum spanning tree
// weighted by bone-length variation.
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/joint_tree.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
  tracks[2][1] = Eigen::Vector3d (3.0, 0.0, 0.0);  // lengths 1, 1, 3, 1: std sqrt(0.75), mean 1.5
  EXPECT_NEAR (lengthVariation (tracks, 0, 1), std::sqrt (0.75) / 1.5, 1e-12);
  tracks[2][1].reset ();
  EXPECT_NEAR (lengthVariation (tracks, 0, 1), 0.0, 1e-12);
  for (int f = 1; f < 4; ++f)
    tracks[f][1].reset ();
  EXPECT_TRUE (std::isinf (lengthVariation (tracks, 0, 1)));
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

TEST (JointTree, ACutOffJointIsReported)
{
  JointTracks tracks (3, std::vector<Skeleton::Position> (3, Eigen::Vector3d::Zero ()));
  EXPECT_THROW (spanningTreeByLengthVariation (3, {{0, 1}}, tracks, 0), KinematicsException);
  EXPECT_THROW (spanningTreeByLengthVariation (3, {{0, 5}}, tracks, 0), KinematicsException);
  EXPECT_THROW (spanningTreeByLengthVariation (3, {{0, 1}, {1, 2}}, tracks, 3), KinematicsException);
}
