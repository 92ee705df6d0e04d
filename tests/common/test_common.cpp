#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/common/triangle_mesh.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pcl::kinematics;
using ::testing::HasSubstr;

namespace {

TriangleMesh
makeTetrahedron ()
{
  Vertices v (4, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Faces f (4, 3);
  f << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return TriangleMesh (v, f);
}

}  // namespace

TEST (TriangleMesh, TetrahedronHasClosedGenusZeroTopology)
{
  const TriangleMesh mesh = makeTetrahedron ();
  const MeshTopology& topology = mesh.topology ();
  EXPECT_EQ (topology.edges ().rows (), 6);
  EXPECT_EQ (topology.eulerCharacteristic (), 2);
  EXPECT_EQ (topology.componentCount (), 1);
  EXPECT_EQ (topology.componentGenus ()[0], 0);
  EXPECT_TRUE (topology.boundaryLoops ().empty ());
  EXPECT_TRUE (topology.diagnostics ().clean ());
  for (int v = 0; v < 4; ++v)
    EXPECT_EQ (topology.degree (v), 3);
}

TEST (TriangleMesh, AreasAndNormalsOfAUnitRightTriangle)
{
  Vertices v (3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Faces f (1, 3);
  f << 0, 1, 2;
  const TriangleMesh mesh (v, f);
  EXPECT_DOUBLE_EQ (mesh.area (), 0.5);
  EXPECT_DOUBLE_EQ (mesh.vertexAreas ().sum (), 0.5);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR ((mesh.vertexNormals ().row (i) - Eigen::RowVector3d (0, 0, 1)).norm (), 0.0, 1e-12);
  ASSERT_EQ (mesh.topology ().boundaryLoops ().size (), 1u);
  EXPECT_EQ (mesh.topology ().boundaryLoops ()[0].size (), 3u);
  EXPECT_NEAR (mesh.boundingBoxDiagonal (), std::sqrt (2.0), 1e-12);
}

TEST (TriangleMesh, SphereIsGenusZeroAndTorusGenusOne)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 3);
  EXPECT_EQ (sphere.vertexCount (), 642);
  EXPECT_EQ (sphere.topology ().eulerCharacteristic (), 2);
  EXPECT_EQ (sphere.topology ().componentGenus ()[0], 0);
  EXPECT_NEAR (sphere.area (), 4.0 * M_PI, 0.05 * 4.0 * M_PI);

  const TriangleMesh torus = synthetic::makeTorus (2.0, 0.5, 40, 16);
  EXPECT_EQ (torus.topology ().eulerCharacteristic (), 0);
  EXPECT_EQ (torus.topology ().componentCount (), 1);
  EXPECT_EQ (torus.topology ().componentGenus ()[0], 1);
  EXPECT_TRUE (torus.topology ().boundaryLoops ().empty ());
}

TEST (TriangleMesh, OpenCylinderHasTwoBoundaryLoops)
{
  const TriangleMesh cylinder = synthetic::makeOpenCylinder (1.0, 2.0, 24, 10);
  const auto& loops = cylinder.topology ().boundaryLoops ();
  ASSERT_EQ (loops.size (), 2u);
  EXPECT_EQ (loops[0].size (), 24u);
  EXPECT_EQ (loops[1].size (), 24u);
  EXPECT_EQ (cylinder.topology ().componentGenus ()[0], 0);
}

TEST (TriangleMesh, SeparateShellsAreSeparateComponents)
{
  const TriangleMesh a = synthetic::makeIcosphere (1.0, 1);
  Vertices v (2 * a.vertexCount (), 3);
  v << a.vertices (), a.vertices ().rowwise () + Eigen::RowVector3d (5, 0, 0);
  Faces f (2 * a.faceCount (), 3);
  f << a.faces (), a.faces ().array () + a.vertexCount ();
  const TriangleMesh two (v, f);
  EXPECT_EQ (two.topology ().componentCount (), 2);
  EXPECT_EQ (two.topology ().componentSizes ()[1], a.vertexCount ());
  EXPECT_EQ (two.topology ().componentOf ().back (), 1);
  EXPECT_EQ (two.topology ().eulerCharacteristic (), 4);
}

TEST (TriangleMesh, RejectsNonFiniteCoordinatesNamingTheVertex)
{
  Vertices v (3, 3);
  v << 0, 0, 0, 1, std::numeric_limits<double>::quiet_NaN (), 0, 0, 1, 0;
  Faces f (1, 3);
  f << 0, 1, 2;
  try
  {
    TriangleMesh mesh (v, f);
    FAIL () << "expected an exception";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_THAT (e.what (), HasSubstr ("vertex 1"));
  }
}

TEST (TriangleMesh, RejectsOutOfRangeFaceIndex)
{
  Vertices v (3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Faces f (1, 3);
  f << 0, 1, 3;
  EXPECT_THROW (TriangleMesh (v, f), KinematicsException);
}

TEST (TriangleMesh, ReportsDegenerateAndDuplicateFacesAndNonManifoldEdges)
{
  Vertices v (5, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  Faces f (5, 3);
  f << 0, 1, 2,  //
      0, 1, 3,   //
      1, 0, 4,   // third face on edge 0-1: non-manifold
      2, 1, 0,   // same triangle as face 0
      3, 3, 4;   // degenerate
  const TriangleMesh mesh (v, f);
  const MeshDiagnostics& d = mesh.topology ().diagnostics ();
  EXPECT_EQ (d.degenerate_faces, std::vector<int>{4});
  EXPECT_EQ (d.duplicate_faces, std::vector<int>{3});
  EXPECT_EQ (d.non_manifold_edges, 1);
  EXPECT_EQ (mesh.topology ().validFaces ().size (), 3u);
}

TEST (TriangleMesh, WithVerticesSharesTopology)
{
  const TriangleMesh mesh = makeTetrahedron ();
  const TriangleMesh moved = mesh.withVertices (mesh.vertices () * 2.0);
  EXPECT_EQ (moved.topologyPtr (), mesh.topologyPtr ());
  EXPECT_NEAR (moved.area (), 4.0 * mesh.area (), 1e-12);
  EXPECT_THROW (mesh.withVertices (Vertices::Zero (3, 3)), KinematicsException);
}

TEST (MeshSequence, DetectsAndSharesCommonConnectivity)
{
  const TriangleMesh a = makeTetrahedron ();
  const TriangleMesh b (a.vertices () * 1.5, a.faces ());  // same triangles, own topology
  MeshSequence sequence ({a, b});
  EXPECT_TRUE (sequence.sharesConnectivity ());
  EXPECT_EQ (sequence[1].topologyPtr (), sequence[0].topologyPtr ());

  sequence.addFrame (synthetic::makeIcosphere (1.0, 1), "sphere.ply");
  EXPECT_FALSE (sequence.sharesConnectivity ());
  EXPECT_EQ (sequence.size (), 3);
  EXPECT_EQ (sequence.source (2), "sphere.ply");
  EXPECT_THROW (sequence.frame (3), KinematicsException);
}

TEST (KinematicsException, ComposesFileAndFrame)
{
  const KinematicsException plain ("vertex 3 is NaN");
  const KinematicsException located = plain.withContext ("a/7.ply", 7);
  EXPECT_STREQ (located.what (), "a/7.ply: frame 7: vertex 3 is NaN");
  EXPECT_EQ (located.reason (), "vertex 3 is NaN");
  EXPECT_EQ (located.frame (), 7);
}

TEST (Skeleton, ValidateCatchesBrokenTrees)
{
  Skeleton s;
  s.joints = {{0, "root", -1}, {1, "a", 0}, {2, "b", 1}};
  s.bones = {{0, 1, 1.0}, {1, 2, 1.0}};
  s.positions = {{Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (1, 0, 0), std::nullopt}};
  s.intervals = {{0, 0}};
  EXPECT_NO_THROW (s.validate ());
  EXPECT_EQ (s.root (), 0);
  EXPECT_EQ (s.degree (1), 2);
  EXPECT_EQ (s.children (0), std::vector<int>{1});

  Skeleton two_roots = s;
  two_roots.joints[2].parent = -1;
  EXPECT_THROW (two_roots.validate (), KinematicsException);

  Skeleton cycle = s;
  cycle.joints[0].parent = 2;
  EXPECT_THROW (cycle.validate (), KinematicsException);

  Skeleton short_frame = s;
  short_frame.positions[0].pop_back ();
  EXPECT_THROW (short_frame.validate (), KinematicsException);

  Skeleton gap = s;
  gap.intervals = {{1, 1}};
  EXPECT_THROW (gap.validate (), KinematicsException);
}
