#include <pcl/kinematics/alignment/geodesic_correspondence.h>
#include <pcl/kinematics/common/exceptions.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

using namespace pcl::kinematics;

namespace {

GeodesicCoordinates
randomCoordinates (int rows, int cols, std::mt19937& rng)
{
  // Geodesic coordinates are non-negative distances; spread them like a mesh's would be.
  std::uniform_real_distribution<double> uniform (0.0, 2.0);
  GeodesicCoordinates c (rows, cols);
  for (Eigen::Index i = 0; i < c.size (); ++i)
    c.data ()[i] = uniform (rng);
  return c;
}

/** Brute force nearest row: index and distance. */
std::pair<int, double>
bruteNearest (const GeodesicCoordinates& rows, const Eigen::RowVectorXd& query)
{
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity ();
  for (Eigen::Index r = 0; r < rows.rows (); ++r)
  {
    const double d = (rows.row (r) - query).norm ();
    if (d < best_distance)
    {
      best_distance = d;
      best = static_cast<int> (r);
    }
  }
  return {best, best_distance};
}

}  // namespace

class CorrespondenceByLeafCount : public ::testing::TestWithParam<int>
{};

TEST_P (CorrespondenceByLeafCount, AgreesWithBruteForce)
{
  const int leaves = GetParam ();
  std::mt19937 rng (1000 + leaves);
  const GeodesicCoordinates source = randomCoordinates (600, leaves, rng);
  const GeodesicCoordinates target = randomCoordinates (900, leaves, rng);
  GeodesicCorrespondence correspondence;
  correspondence.setInputSource (source);
  correspondence.setInputTarget (target);
  Eigen::VectorXi indices;
  Eigen::VectorXd distances;
  correspondence.determineCorrespondences (indices, distances);
  ASSERT_EQ (indices.size (), 600);
  ASSERT_EQ (distances.size (), 600);
  for (Eigen::Index s = 0; s < source.rows (); ++s)
  {
    const auto [best, best_distance] = bruteNearest (target, source.row (s));
    ASSERT_GE (indices[s], 0);
    EXPECT_NEAR (distances[s], best_distance, 1e-12) << "row " << s;
    // Ties are measure-zero with random doubles, so the index must agree too.
    EXPECT_EQ (indices[s], best) << "row " << s;
    EXPECT_NEAR ((target.row (indices[s]) - source.row (s)).norm (), distances[s], 1e-12);
  }
}

TEST_P (CorrespondenceByLeafCount, MatchNearGuessMinimisesItsCostOverEveryRow)
{
  const int leaves = GetParam ();
  std::mt19937 rng (3000 + leaves);
  const GeodesicCoordinates reference = randomCoordinates (300, leaves, rng);
  const GeodesicCoordinates frame = randomCoordinates (700, leaves, rng);
  const GeodesicCoordinates guess_rows = randomCoordinates (300, 3, rng);
  const GeodesicCoordinates position_rows = randomCoordinates (700, 3, rng);
  const Vertices guess = guess_rows;
  const Vertices positions = position_rows;
  for (const double weight : {0.0, 0.3, 4.0})
  {
    Eigen::VectorXi match;
    Eigen::VectorXd distance;
    matchNearGuess (reference, frame, positions, guess, weight, match, distance);
    ASSERT_EQ (match.size (), 300);
    for (Eigen::Index v = 0; v < reference.rows (); ++v)
    {
      const auto cost = [&] (Eigen::Index t) {
        return (reference.row (v) - frame.row (t)).squaredNorm () / leaves +
               weight * (positions.row (t) - guess.row (v)).squaredNorm ();
      };
      Eigen::Index best = 0;
      for (Eigen::Index t = 1; t < frame.rows (); ++t)
        if (cost (t) < cost (best))
          best = t;
      EXPECT_EQ (match[v], best) << "weight " << weight << " row " << v;
      EXPECT_NEAR (distance[v], (reference.row (v) - frame.row (match[v])).norm (), 1e-12);
    }
  }
}

TEST_P (CorrespondenceByLeafCount, ReciprocalMatchesAreMutualNearestNeighbours)
{
  const int leaves = GetParam ();
  std::mt19937 rng (2000 + leaves);
  const GeodesicCoordinates source = randomCoordinates (300, leaves, rng);
  const GeodesicCoordinates target = randomCoordinates (400, leaves, rng);
  GeodesicCorrespondence correspondence;
  correspondence.setInputSource (source);
  correspondence.setInputTarget (target);
  Eigen::VectorXi forward, mutual;
  Eigen::VectorXd forward_distances, mutual_distances;
  correspondence.determineCorrespondences (forward, forward_distances);
  correspondence.determineReciprocalCorrespondences (mutual, mutual_distances);
  int kept = 0;
  for (Eigen::Index s = 0; s < source.rows (); ++s)
  {
    EXPECT_DOUBLE_EQ (mutual_distances[s], forward_distances[s]);
    const int back = bruteNearest (source, target.row (forward[s])).first;
    if (back == s)
    {
      EXPECT_EQ (mutual[s], forward[s]) << "row " << s;
      ++kept;
    }
    else
      EXPECT_EQ (mutual[s], -1) << "row " << s;
  }
  EXPECT_GT (kept, 0);
  EXPECT_LT (kept, source.rows ());
}

INSTANTIATE_TEST_SUITE_P (Leaves, CorrespondenceByLeafCount, ::testing::Values (1, 3, 8));

TEST (GeodesicCorrespondence, FindsThePermutationOfItsOwnRows)
{
  std::mt19937 rng (5);
  for (const int leaves : {1, 5})
  {
    const GeodesicCoordinates source = randomCoordinates (2000, leaves, rng);
    std::vector<int> permutation (2000);
    std::iota (permutation.begin (), permutation.end (), 0);
    std::shuffle (permutation.begin (), permutation.end (), rng);
    GeodesicCoordinates target (2000, leaves);
    for (int t = 0; t < 2000; ++t)
      target.row (t) = source.row (permutation[t]);  // target t is source permutation[t]
    GeodesicCorrespondence correspondence;
    correspondence.setInputSource (source);
    correspondence.setInputTarget (target);
    Eigen::VectorXi indices;
    Eigen::VectorXd distances;
    correspondence.determineReciprocalCorrespondences (indices, distances);
    for (int t = 0; t < 2000; ++t)
    {
      EXPECT_EQ (indices[permutation[t]], t);
      EXPECT_EQ (distances[permutation[t]], 0.0);
    }
  }
}

TEST (GeodesicCorrespondence, RejectsMatchesBeyondTheMaximumDistance)
{
  GeodesicCoordinates source (3, 2), target (2, 2);
  source << 0, 0, 1, 1, 5, 5;
  target << 0, 0.1, 1, 1.5;
  GeodesicCorrespondence correspondence;
  correspondence.setInputSource (source);
  correspondence.setInputTarget (target);
  Eigen::VectorXi indices;
  Eigen::VectorXd distances;
  correspondence.determineCorrespondences (indices, distances, 0.6);
  EXPECT_EQ (indices, Eigen::Vector3i (0, 1, -1));
  EXPECT_NEAR (distances[0], 0.1, 1e-15);
  EXPECT_NEAR (distances[1], 0.5, 1e-15);
  EXPECT_NEAR (distances[2], std::hypot (4.0, 3.5), 1e-12);
  // Both source rows 1 and 2 are nearest to target 1, but source 1 is nearer to it.
  correspondence.determineReciprocalCorrespondences (indices, distances);
  EXPECT_EQ (indices, Eigen::Vector3i (0, 1, -1));
}

TEST (GeodesicCorrespondence, BuildsOneTreePerTarget)
{
  std::mt19937 rng (9);
  GeodesicCorrespondence correspondence;
  correspondence.setInputTarget (randomCoordinates (500, 4, rng));
  Eigen::VectorXi indices;
  Eigen::VectorXd distances;
  for (int frame = 0; frame < 3; ++frame)
  {
    correspondence.setInputSource (randomCoordinates (100, 4, rng));
    correspondence.determineCorrespondences (indices, distances);
  }
  EXPECT_EQ (correspondence.getTargetTreeBuildCount (), 1);
  correspondence.setInputTarget (randomCoordinates (50, 4, rng));
  correspondence.determineCorrespondences (indices, distances);
  EXPECT_EQ (correspondence.getTargetTreeBuildCount (), 2);
  for (Eigen::Index s = 0; s < indices.size (); ++s)
    EXPECT_LT (indices[s], 50);
}

TEST (GeodesicCorrespondence, LeafSizeChangesNothingButSpeed)
{
  std::mt19937 rng (13);
  const GeodesicCoordinates source = randomCoordinates (400, 6, rng);
  const GeodesicCoordinates target = randomCoordinates (700, 6, rng);
  Eigen::VectorXi reference_indices;
  Eigen::VectorXd reference_distances;
  for (const int leaf : {1, 4, 10, 64, 1000})
  {
    GeodesicCorrespondence correspondence;
    correspondence.setMaxLeafSize (leaf);
    correspondence.setInputSource (source);
    correspondence.setInputTarget (target);
    Eigen::VectorXi indices;
    Eigen::VectorXd distances;
    correspondence.determineCorrespondences (indices, distances);
    if (reference_indices.size () == 0)
    {
      reference_indices = indices;
      reference_distances = distances;
    }
    EXPECT_EQ (indices, reference_indices) << "leaf size " << leaf;
    EXPECT_EQ (distances, reference_distances) << "leaf size " << leaf;
  }
}

TEST (GeodesicCorrespondence, TheGuessTellsApartPointsOfEqualCoordinates)
{
  // The front and back of a torso: two target points at the same distances from every leaf.
  // Nearest coordinates cannot choose; the guess (the vertex's last position) can.
  const GeodesicCoordinates reference = (GeodesicCoordinates (1, 2) << 1.0, 1.0).finished ();
  const GeodesicCoordinates frame = (GeodesicCoordinates (2, 2) << 1.0, 1.0, 1.0, 1.0).finished ();
  const Vertices positions = (Vertices (2, 3) << 0.0, 0.0, 0.1, 0.0, 0.0, -0.1).finished ();
  for (const double z : {0.08, -0.08})
  {
    const Vertices guess = (Vertices (1, 3) << 0.0, 0.0, z).finished ();
    Eigen::VectorXi match;
    Eigen::VectorXd distance;
    matchNearGuess (reference, frame, positions, guess, 1.0, match, distance);
    EXPECT_EQ (match[0], z > 0.0 ? 0 : 1);
    EXPECT_DOUBLE_EQ (distance[0], 0.0);
  }
  Eigen::VectorXi match;
  Eigen::VectorXd distance;
  const Vertices one = Vertices::Zero (1, 3);
  EXPECT_THROW (matchNearGuess (reference, frame, positions, one, -1.0, match, distance), KinematicsException);
  EXPECT_THROW (matchNearGuess (reference, frame, one, one, 1.0, match, distance), KinematicsException);
  EXPECT_THROW (matchNearGuess (reference, frame.leftCols (1), positions, one, 1.0, match, distance),
                KinematicsException);
}

TEST (GeodesicCorrespondence, RejectsBadInput)
{
  GeodesicCorrespondence correspondence;
  Eigen::VectorXi indices;
  Eigen::VectorXd distances;
  EXPECT_THROW (correspondence.determineCorrespondences (indices, distances), KinematicsException);
  EXPECT_THROW (correspondence.setInputTarget (GeodesicCoordinates (0, 3)), KinematicsException);
  EXPECT_THROW (correspondence.setInputTarget (GeodesicCoordinates (4, 0)), KinematicsException);
  GeodesicCoordinates bad = GeodesicCoordinates::Zero (4, 3);
  bad (2, 1) = std::numeric_limits<double>::infinity ();
  EXPECT_THROW (correspondence.setInputSource (bad), KinematicsException);
  EXPECT_THROW (correspondence.setMaxLeafSize (0), KinematicsException);
  // No source rows: nothing to match, and no tree over nothing.
  correspondence.setInputSource (GeodesicCoordinates (0, 2));
  correspondence.setInputTarget (GeodesicCoordinates::Zero (4, 2));
  correspondence.determineReciprocalCorrespondences (indices, distances);
  EXPECT_EQ (indices.size (), 0);
  correspondence.setInputSource (GeodesicCoordinates::Zero (4, 3));
  EXPECT_THROW (correspondence.determineCorrespondences (indices, distances), KinematicsException);
}
