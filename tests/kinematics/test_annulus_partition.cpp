#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/kinematics/annulus_partition.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace pcl::kinematics;

namespace {

constexpr int kAround = 24;
constexpr int kRings = 60;
constexpr double kRadius = 0.1;
constexpr double kLength = 2.0;

/** A closed, capped tube along z: bottom centre (vertex 0), rings of kAround vertices, top
  * centre (last vertex). A limb as the cone partition sees it.
  */
TriangleMesh
cappedTube ()
{
  const int count = 2 + kRings * kAround;
  Vertices vertices (count, 3);
  vertices.row (0) << 0.0, 0.0, 0.0;
  for (int r = 0; r < kRings; ++r)
    for (int a = 0; a < kAround; ++a)
    {
      // Offset every other ring by half a step: better triangles, no preferred direction.
      const double angle = 2.0 * M_PI * (a + 0.5 * (r % 2)) / kAround;
      vertices.row (1 + r * kAround + a) << kRadius * std::cos (angle), kRadius * std::sin (angle),
          kLength * r / (kRings - 1);
    }
  vertices.row (count - 1) << 0.0, 0.0, kLength;
  std::vector<Eigen::Vector3i> faces;
  auto at = [] (int r, int a) { return 1 + r * kAround + (a % kAround); };
  for (int a = 0; a < kAround; ++a)
    faces.emplace_back (0, at (0, a + 1), at (0, a));
  for (int r = 0; r + 1 < kRings; ++r)
    for (int a = 0; a < kAround; ++a)
    {
      faces.emplace_back (at (r, a), at (r, a + 1), at (r + 1, a));
      faces.emplace_back (at (r, a + 1), at (r + 1, a + 1), at (r + 1, a));
    }
  for (int a = 0; a < kAround; ++a)
    faces.emplace_back (count - 1, at (kRings - 1, a), at (kRings - 1, a + 1));
  Faces f (static_cast<Eigen::Index> (faces.size ()), 3);
  for (std::size_t i = 0; i < faces.size (); ++i)
    f.row (static_cast<Eigen::Index> (i)) = faces[i].transpose ();
  return TriangleMesh (vertices, f);
}

}  // namespace

TEST (AnnulusPartition, AnnuliOfACylinderAreRings)
{
  const TriangleMesh tube = cappedTube ();
  GeodesicDistance geodesic (tube, GeodesicMethod::FastMarching);
  Eigen::VectorXd distances;
  geodesic.compute (0, distances);
  const double width = distances.maxCoeff () / 25.0;
  const Cone cone = partitionCone (tube, distances, 0, width, 3);

  // The tube never branches: the cone takes (nearly) all of it, 24-26 annuli. The flat far cap
  // is parallel to the last rings, so its last ring can be slivers that end the cone early.
  EXPECT_FALSE (cone.ends_at_branch);
  EXPECT_GE (cone.annulusCount (), 24);
  EXPECT_LE (cone.annulusCount (), 26);
  std::set<int> covered;
  for (const std::vector<int>& annulus : cone.annuli)
    covered.insert (annulus.begin (), annulus.end ());
  EXPECT_GE (static_cast<double> (covered.size ()), 0.95 * tube.vertexCount ());

  int side_annuli = 0;
  for (int k = 0; k < cone.annulusCount (); ++k)
  {
    const std::vector<int>& annulus = cone.annuli[k];
    ASSERT_FALSE (annulus.empty ()) << k;
    EXPECT_EQ (connectedPieces (tube, annulus).size (), 1u) << k;
    for (int v : annulus)
      EXPECT_GE (distances[v], width * k - 1e-12);
    // An annulus wholly on the side: a ring that goes all the way round, as high as the width.
    double lowest = kLength, highest = 0.0;
    std::set<int> sectors;
    bool on_side = true;
    for (int v : annulus)
    {
      const Eigen::Vector3d p = tube.vertex (v);
      on_side
          = on_side && v != 0 && v != tube.vertexCount () - 1 && p.z () > 0.0 && p.z () < kLength;
      lowest = std::min (lowest, p.z ());
      highest = std::max (highest, p.z ());
      sectors.insert (
          static_cast<int> (std::floor ((std::atan2 (p.y (), p.x ()) + M_PI) / (2.0 * M_PI) * 12.0))
          % 12);
    }
    if (!on_side)
      continue;
    ++side_annuli;
    EXPECT_EQ (sectors.size (), 12u) << "annulus " << k << " does not go round";
    EXPECT_LT (highest - lowest, width + 2.0 * kLength / (kRings - 1)) << k;
  }
  EXPECT_GE (side_annuli, 20);
}

TEST (AnnulusPartition, GrowthStopsAtTheFirstDisjointRing)
{
  // Two tubes joined at their bottom centres: from the top of one, the rings stay single until
  // the far tube, so the cone is the first tube. From the shared vertex, the first ring is
  // already disjoint (two tubes), so the cone is B^0 alone and ends at a branch.
  const TriangleMesh tube = cappedTube ();
  const int n = tube.vertexCount ();
  Vertices vertices (2 * n - 1, 3);
  vertices.topRows (n) = tube.vertices ();
  for (int v = 1; v < n; ++v)
    vertices.row (n - 1 + v) = Eigen::RowVector3d (tube.vertices () (v, 0), tube.vertices () (v, 1),
                                                   -tube.vertices () (v, 2));
  Faces faces (2 * tube.faceCount (), 3);
  faces.topRows (tube.faceCount ()) = tube.faces ();
  for (int f = 0; f < tube.faceCount (); ++f)
    for (int c = 0; c < 3; ++c)
    {
      const int v = tube.faces () (f, 2 - c);  // mirrored: flip the orientation
      faces (tube.faceCount () + f, c) = v == 0 ? 0 : n - 1 + v;
    }
  const TriangleMesh pair (vertices, faces);
  GeodesicDistance geodesic (pair, GeodesicMethod::FastMarching);
  Eigen::VectorXd distances;
  geodesic.compute (0, distances);
  const Cone middle = partitionCone (pair, distances, 0, distances.maxCoeff () / 25.0);
  EXPECT_TRUE (middle.ends_at_branch);
  EXPECT_EQ (middle.annulusCount (), 1);

  geodesic.compute (n - 1, distances);  // the top of the first tube
  const Cone end = partitionCone (pair, distances, n - 1, distances.maxCoeff () / 25.0);
  EXPECT_FALSE (end.ends_at_branch);  // a tube of two tubes is still one tube from its end
  EXPECT_GE (end.annulusCount (), 25);
}

TEST (AnnulusPartition, RejectsBadInput)
{
  const TriangleMesh tube = cappedTube ();
  Eigen::VectorXd distances = Eigen::VectorXd::Zero (tube.vertexCount ());
  EXPECT_THROW (partitionCone (tube, distances, -1, 0.1), KinematicsException);
  EXPECT_THROW (partitionCone (tube, distances, 0, 0.0), KinematicsException);
  EXPECT_THROW (partitionCone (tube, Eigen::VectorXd::Zero (3), 0, 0.1), KinematicsException);
}
