// Point clouds: the surface sampler that makes test clouds, meshing (normals, their
// orientation, Poisson, spurious pieces), PCD files in and out, and sequences of clouds.

#include "io_test_utils.h"
#include "test_data.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/pcl_conversions.h>
#include <pcl/kinematics/io/point_cloud_io.h>
#include <pcl/kinematics/io/point_cloud_mesher.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/synthetic/primitives.h>
#include <pcl/kinematics/synthetic/surface_sampling.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

using namespace pcl::kinematics;
using ::testing::HasSubstr;

namespace {

/** The signed volume the triangles enclose (positive when they face out). */
double
signedVolume (const TriangleMesh& mesh)
{
  double six_volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.faces ().rows (); ++f)
    six_volume += mesh.vertices ().row (mesh.faces () (f, 0))
                      .dot (mesh.vertices ().row (mesh.faces () (f, 1)).cross (mesh.vertices ().row (mesh.faces () (f, 2))));
  return six_volume / 6.0;
}

/** Points drawn on a sphere of \a radius about \a centre. */
Vertices
spherePoints (int count, double radius, const Eigen::Vector3d& centre, std::uint64_t seed)
{
  Vertices points = synthetic::sampleSurfacePoints (synthetic::makeIcosphere (1.0, 5), count, seed);
  for (Eigen::Index i = 0; i < points.rows (); ++i)
    points.row (i) = (centre + radius * points.row (i).transpose ().normalized ()).transpose ();
  return points;
}

/** \a points (on a sphere about the origin) moved along their radii by Gaussian noise of \a sigma. */
Vertices
withRadialNoise (Vertices points, double sigma, std::uint64_t seed)
{
  std::mt19937 random (static_cast<std::mt19937::result_type> (seed));
  std::normal_distribution<double> noise (0.0, sigma);
  for (Eigen::Index i = 0; i < points.rows (); ++i)
    points.row (i) += noise (random) * points.row (i).normalized ();
  return points;
}

TriangleMesh
meshed (const Vertices& points, const std::function<void (io::PointCloudMesher&)>& configure = {})
{
  io::PointCloudMesher mesher;
  if (configure)
    configure (mesher);
  mesher.setInputCloud (io::toPointCloud (points));
  TriangleMesh mesh;
  mesher.reconstruct (mesh);
  return mesh;
}

/** Largest distance of a vertex from the sphere of \a radius about \a centre. */
double
largestSphereDeviation (const TriangleMesh& mesh, double radius, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero ())
{
  double largest = 0.0;
  for (Eigen::Index v = 0; v < mesh.vertices ().rows (); ++v)
    largest = std::max (largest, std::abs ((mesh.vertices ().row (v).transpose () - centre).norm () - radius));
  return largest;
}

class PointCloudFiles : public test::TempFolderTest
{
};

}  // namespace

TEST (SurfaceSampling, PointsLieOnTheTrianglesInProportionToTheirArea)
{
  // Two triangles, of areas 1 (z = 0) and 3 (z = 1).
  Vertices vertices (6, 3);
  vertices << 0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, 3, 0, 1, 0, 2, 1;
  Faces faces (2, 3);
  faces << 0, 1, 2, 3, 4, 5;
  const TriangleMesh mesh (vertices, faces);
  const int count = 20000;
  const Vertices points = synthetic::sampleSurfacePoints (mesh, count, 7);
  ASSERT_EQ (points.rows (), count);
  int upper = 0;
  for (Eigen::Index i = 0; i < count; ++i)
  {
    const bool on_upper = points (i, 2) == 1.0;
    ASSERT_TRUE (on_upper || points (i, 2) == 0.0) << "point " << i << " is off both triangles";
    upper += on_upper;
    // Inside its triangle: x / a + y / b <= 1 with legs a, b.
    const double a = on_upper ? 3.0 : 2.0, b = on_upper ? 2.0 : 1.0;
    EXPECT_GE (points (i, 0), -1e-12);
    EXPECT_GE (points (i, 1), -1e-12);
    EXPECT_LE (points (i, 0) / a + points (i, 1) / b, 1.0 + 1e-12);
  }
  // Binomial standard deviation sqrt (0.75 * 0.25 / 20000) = 0.003.
  EXPECT_NEAR (static_cast<double> (upper) / count, 0.75, 0.012);
  EXPECT_EQ (synthetic::sampleSurfacePoints (mesh, 50, 7), synthetic::sampleSurfacePoints (mesh, 50, 7));
  EXPECT_NE (synthetic::sampleSurfacePoints (mesh, 50, 7), synthetic::sampleSurfacePoints (mesh, 50, 8));
  EXPECT_THROW (synthetic::sampleSurfacePoints (mesh, 0, 7), KinematicsException);
  EXPECT_THROW (synthetic::sampleSurfacePoints (TriangleMesh (vertices, Faces (0, 3)), 10, 7), KinematicsException);
}

TEST (PointCloudMesher, ASphereCloudBecomesOneClosedOutwardSphere)
{
  const TriangleMesh mesh = meshed (spherePoints (8000, 1.0, Eigen::Vector3d (0.3, -2.0, 5.0), 1));
  const MeshTopology& topology = mesh.topology ();
  ASSERT_EQ (topology.componentCount (), 1);
  EXPECT_EQ (topology.componentGenus ()[0], 0);
  EXPECT_TRUE (topology.boundaryLoops ().empty ());
  EXPECT_TRUE (topology.diagnostics ().clean ());
  // The cells are about 2.2 / 2^7 = 0.017 wide; Poisson's surface stays within about one.
  EXPECT_LT (largestSphereDeviation (mesh, 1.0, Eigen::Vector3d (0.3, -2.0, 5.0)), 0.02);
  EXPECT_NEAR (signedVolume (mesh), 4.0 / 3.0 * M_PI, 0.03 * 4.0 / 3.0 * M_PI);
  // Each step of depth halves the cells: about four times the vertices, until there are more
  // cells than points (Poisson refines no cell below one sample): 8,000 points on the sphere
  // give about as many vertices at depth 7 as at depth 6.
  const auto vertices_at = [] (int depth) {
    return meshed (spherePoints (8000, 1.0, Eigen::Vector3d (0.3, -2.0, 5.0), 1),
                   [depth] (io::PointCloudMesher& m) { m.setDepth (depth); })
        .vertexCount ();
  };
  const int at5 = vertices_at (5), at6 = vertices_at (6);
  EXPECT_GT (at6, 3 * at5);
  EXPECT_LT (at6, 5 * at5);
  EXPECT_LT (mesh.vertexCount (), 1.2 * at6);
}

TEST (PointCloudMesher, ATorusKeepsItsHoleAndFacesOut)
{
  // Not convex: the normals' orientation has to travel round the hole.
  const double major = 1.0, minor = 0.35;
  const Vertices points = synthetic::sampleSurfacePoints (synthetic::makeTorus (major, minor, 96, 48), 12000, 3);
  const TriangleMesh mesh = meshed (points);
  ASSERT_EQ (mesh.topology ().componentCount (), 1);
  EXPECT_EQ (mesh.topology ().componentGenus ()[0], 1);
  const double volume = 2.0 * M_PI * M_PI * major * minor * minor;
  EXPECT_NEAR (signedVolume (mesh), volume, 0.05 * volume);
}

TEST (PointCloudMesher, NormalsOfTheCloudAreUsedAndInwardOnesStillGiveAnOutwardSurface)
{
  const Vertices points = spherePoints (6000, 1.0, Eigen::Vector3d::Zero (), 5);
  for (const double sign : {1.0, -1.0})
  {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>> ();
    for (Eigen::Index i = 0; i < points.rows (); ++i)
    {
      pcl::PointNormal p;
      p.x = static_cast<float> (points (i, 0));
      p.y = static_cast<float> (points (i, 1));
      p.z = static_cast<float> (points (i, 2));
      p.normal_x = static_cast<float> (sign * points (i, 0));
      p.normal_y = static_cast<float> (sign * points (i, 1));
      p.normal_z = static_cast<float> (sign * points (i, 2));
      cloud->push_back (p);
    }
    io::PointCloudMesher mesher;
    mesher.setInputCloud (cloud);
    TriangleMesh mesh;
    mesher.reconstruct (mesh);
    ASSERT_EQ (mesh.topology ().componentCount (), 1) << "sign " << sign;
    EXPECT_NEAR (signedVolume (mesh), 4.0 / 3.0 * M_PI, 0.03 * 4.0 / 3.0 * M_PI) << "sign " << sign;
  }
}

TEST (PointCloudMesher, NoisyPointsStillGiveOneClosedSurfaceNearTheTrueOne)
{
  const Vertices points = withRadialNoise (spherePoints (10000, 1.0, Eigen::Vector3d::Zero (), 9), 0.01, 9);
  for (const bool smoothed : {false, true})
  {
    const TriangleMesh mesh = meshed (points, [smoothed] (io::PointCloudMesher& m) {
      m.setSmoothing (smoothed ? 1.0 : 0.0);
      m.setSmoothingThreshold (0.0);  // whatever the cloud measures
    });
    ASSERT_EQ (mesh.topology ().componentCount (), 1) << "smoothed " << smoothed;
    EXPECT_EQ (mesh.topology ().componentGenus ()[0], 0) << "smoothed " << smoothed;
    EXPECT_LT (largestSphereDeviation (mesh, 1.0), 0.02) << "smoothed " << smoothed;
  }
}

TEST (PointCloudMesher, RoughnessMeasuresNoiseInPointSpacingsNotCurvature)
{
  const auto roughness = [] (const Vertices& points) {
    io::PointCloudMesher mesher;
    mesher.setInputCloud (io::toPointCloud (points));
    return mesher.computeRoughness ();
  };
  // A sphere of 10,000 points and a thin torus of as many (tube radius 0.15, about 8 point
  // spacings) are smooth; noise of one point spacing along the normals is not.
  const Vertices sphere = spherePoints (10000, 1.0, Eigen::Vector3d::Zero (), 31);
  const Vertices torus = synthetic::sampleSurfacePoints (synthetic::makeTorus (1.0, 0.15, 96, 24), 10000, 32);
  const double spacing = std::sqrt (4.0 * M_PI / 10000.0);
  const double clean = roughness (sphere), thin = roughness (torus);
  const Vertices rough = withRadialNoise (sphere, spacing, 33);
  const double noisy = roughness (rough);
  EXPECT_LT (clean, 0.15);
  EXPECT_LT (thin, 0.15);
  EXPECT_GT (noisy, 0.6);
  EXPECT_LT (noisy, 1.5);
  EXPECT_GT (noisy, 4.0 * std::max (clean, thin));
  // In units of the spacing, so the same at any scale.
  EXPECT_NEAR (roughness (100.0 * rough), noisy, 1e-4 * noisy);
}

TEST (PointCloudMesher, OnlyCloudsMeasuredNoisyAreSmoothed)
{
  const Vertices clean = spherePoints (6000, 1.0, Eigen::Vector3d::Zero (), 41);
  const Vertices noisy = withRadialNoise (clean, std::sqrt (4.0 * M_PI / 6000.0), 42);
  const auto never = [] (io::PointCloudMesher& m) { m.setSmoothing (0.0); };
  const auto when_noisy = [] (io::PointCloudMesher& m) { m.setSmoothing (1.0); };
  const auto always = [] (io::PointCloudMesher& m) {
    m.setSmoothing (1.0);
    m.setSmoothingThreshold (0.0);
  };
  EXPECT_EQ (meshed (clean).vertices (), meshed (clean, never).vertices ());  // off by default
  EXPECT_EQ (meshed (clean, when_noisy).vertices (), meshed (clean, never).vertices ());
  EXPECT_NE (meshed (clean, always).vertices (), meshed (clean, never).vertices ());
  EXPECT_EQ (meshed (noisy, when_noisy).vertices (), meshed (noisy, always).vertices ());
  EXPECT_NE (meshed (noisy, when_noisy).vertices (), meshed (noisy, never).vertices ());
}

TEST (PointCloudMesher, SmallPiecesAreDroppedAndLargeOnesKept)
{
  // A sphere and a speck 2.5% of its area away from it; then two equal spheres.
  Vertices body = spherePoints (8000, 1.0, Eigen::Vector3d::Zero (), 11);
  Vertices speck = spherePoints (400, 0.16, Eigen::Vector3d (2.5, 0.0, 0.0), 12);
  Vertices both (body.rows () + speck.rows (), 3);
  both << body, speck;
  EXPECT_EQ (meshed (both).topology ().componentCount (), 1);
  EXPECT_LT (largestSphereDeviation (meshed (both), 1.0), 0.02);
  EXPECT_EQ (meshed (both, [] (io::PointCloudMesher& m) { m.setMinimumComponentShare (0.0); }).topology ().componentCount (), 2);

  Vertices twin = spherePoints (8000, 1.0, Eigen::Vector3d (3.0, 0.0, 0.0), 13);
  Vertices pair (body.rows () + twin.rows (), 3);
  pair << body, twin;
  const TriangleMesh two = meshed (pair);
  ASSERT_EQ (two.topology ().componentCount (), 2);
  EXPECT_NEAR (signedVolume (two), 2.0 * 4.0 / 3.0 * M_PI, 0.03 * 2.0 * 4.0 / 3.0 * M_PI);  // both face out
}

TEST (PointCloudMesher, NaNPointsAreMissingMeasurementsAndAreSkipped)
{
  const Vertices points = spherePoints (5000, 1.0, Eigen::Vector3d::Zero (), 15);
  Vertices with_gaps (points.rows () + points.rows () / 10, 3);
  const double nan = std::numeric_limits<double>::quiet_NaN ();
  Eigen::Index row = 0;
  for (Eigen::Index i = 0; i < points.rows (); ++i)
  {
    with_gaps.row (row++) = points.row (i);
    if (i % 10 == 0)
      with_gaps.row (row++) << nan, nan, nan;
  }
  const TriangleMesh clean = meshed (points), gapped = meshed (with_gaps);
  ASSERT_EQ (gapped.vertexCount (), clean.vertexCount ());
  EXPECT_EQ (gapped.vertices (), clean.vertices ());
}

TEST (PointCloudMesher, BadCloudsAndSettingsAreRejected)
{
  io::PointCloudMesher mesher;
  TriangleMesh mesh;
  EXPECT_THROW (mesher.reconstruct (mesh), KinematicsException);  // no input

  const auto message = [&] (const Vertices& points) {
    mesher.setInputCloud (io::toPointCloud (points));
    try
    {
      mesher.reconstruct (mesh);
    }
    catch (const KinematicsException& error)
    {
      return std::string (error.what ());
    }
    return std::string ("no error");
  };
  EXPECT_THAT (message (spherePoints (10, 1.0, Eigen::Vector3d::Zero (), 1)), HasSubstr ("10 points"));
  Vertices infinite = spherePoints (500, 1.0, Eigen::Vector3d::Zero (), 1);
  infinite (123, 1) = std::numeric_limits<double>::infinity ();
  EXPECT_THAT (message (infinite), HasSubstr ("point 123"));
  Vertices flat = spherePoints (500, 1.0, Eigen::Vector3d::Zero (), 1);
  flat.col (2).setZero ();
  EXPECT_THAT (message (flat), HasSubstr ("plane"));

  EXPECT_THROW (mesher.setDepth (3), KinematicsException);
  EXPECT_THROW (mesher.setDepth (13), KinematicsException);
  EXPECT_THROW (mesher.setNormalNeighbours (2), KinematicsException);
  EXPECT_THROW (mesher.setMinimumComponentShare (-0.1), KinematicsException);
  EXPECT_THROW (mesher.setMinimumComponentShare (std::nan ("")), KinematicsException);
  EXPECT_THROW (mesher.setSmoothing (-1.0), KinematicsException);
  EXPECT_THROW (mesher.setSmoothing (std::nan ("")), KinematicsException);
  EXPECT_THROW (mesher.setSmoothingThreshold (-0.1), KinematicsException);
  EXPECT_THROW (mesher.setSmoothingThreshold (std::numeric_limits<double>::infinity ()), KinematicsException);
  EXPECT_EQ (mesher.getDepth (), io::PointCloudMesher::kDefaultDepth);  // unchanged by the rejected values
}

TEST_F (PointCloudFiles, SavedCloudsReadBackWithAndWithoutNormals)
{
  const Vertices points = spherePoints (300, 2.0, Eigen::Vector3d (1.0, 2.0, 3.0), 21);
  const Vertices normals = points.rowwise () - Eigen::RowVector3d (1.0, 2.0, 3.0);
  io::savePointCloud (path ("with.pcd"), points, normals);
  io::savePointCloud (path ("without.pcd"), points);
  bool has_normals = false;
  const auto with = io::loadPointCloud (path ("with.pcd"), has_normals);
  EXPECT_TRUE (has_normals);
  const auto without = io::loadPointCloud (path ("without.pcd"), has_normals);
  EXPECT_FALSE (has_normals);
  ASSERT_EQ (with->size (), 300u);
  ASSERT_EQ (without->size (), 300u);
  for (int i = 0; i < 300; ++i)
  {
    EXPECT_EQ ((*with)[i].y, static_cast<float> (points (i, 1)));
    EXPECT_EQ ((*with)[i].normal_z, static_cast<float> (normals (i, 2)));
    EXPECT_EQ ((*without)[i].x, static_cast<float> (points (i, 0)));
    EXPECT_EQ ((*without)[i].normal_x, 0.0f);
  }
  EXPECT_THROW (io::savePointCloud (path ("bad.pcd"), points, normals.topRows (10)), KinematicsException);
  EXPECT_FALSE (std::filesystem::exists (path ("bad.pcd")));
}

TEST_F (PointCloudFiles, AsciiCloudsInDoublePrecisionAndNaNPointsAreRead)
{
  test::writeBytes (dir_ / "double.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\n"
                                         "COUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n"
                                         "DATA ascii\n0.125 -2.5 3\nnan nan nan\n1e-3 4 5.5\n");
  bool has_normals = true;
  const auto cloud = io::loadPointCloud (path ("double.pcd"), has_normals);
  EXPECT_FALSE (has_normals);
  ASSERT_EQ (cloud->size (), 3u);
  EXPECT_EQ ((*cloud)[0].x, 0.125f);
  EXPECT_EQ ((*cloud)[0].y, -2.5f);
  EXPECT_TRUE (std::isnan ((*cloud)[1].z));
  EXPECT_EQ ((*cloud)[2].z, 5.5f);
}

TEST_F (PointCloudFiles, BadFilesAreNamedWithTheirReason)
{
  const auto reason = [&] (const std::string& name) {
    bool has_normals = false;
    try
    {
      io::loadPointCloud (path (name), has_normals);
    }
    catch (const KinematicsException& error)
    {
      EXPECT_EQ (error.file (), path (name));
      return error.reason ();
    }
    return std::string ("no error");
  };
  EXPECT_THAT (reason ("missing.pcd"), HasSubstr ("does not exist"));
  test::writeBytes (dir_ / "garbage.pcd", "this is not a point cloud\n");
  EXPECT_THAT (reason ("garbage.pcd"), HasSubstr ("not a PCD file"));
  io::savePointCloud (path ("whole.pcd"), spherePoints (100, 1.0, Eigen::Vector3d::Zero (), 1));
  const std::string whole = test::readBytes (dir_ / "whole.pcd");
  test::writeBytes (dir_ / "truncated.pcd", whole.substr (0, whole.size () - 12));
  EXPECT_THAT (reason ("truncated.pcd"), HasSubstr ("truncated"));
  test::writeBytes (dir_ / "uneven.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\n"
                                         "DATA ascii\n1 2 3\n");
  EXPECT_THAT (reason ("uneven.pcd"), HasSubstr ("different lengths"));
  test::writeBytes (dir_ / "empty.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS 0\n"
                                        "DATA ascii\n");
  EXPECT_THAT (reason ("empty.pcd"), HasSubstr ("no points"));
  test::writeBytes (dir_ / "flat.pcd", "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\n"
                                       "HEIGHT 1\nPOINTS 1\nDATA ascii\n1 2\n");
  EXPECT_THAT (reason ("flat.pcd"), HasSubstr ("no x, y, z"));
  test::writeBytes (dir_ / "integer.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE I I I\nCOUNT 1 1 1\n"
                                          "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_THAT (reason ("integer.pcd"), HasSubstr ("not a floating-point"));
}

TEST_F (PointCloudFiles, AFolderOfCloudsLoadsAsOneMeshedFrameEach)
{
  for (int f = 0; f < 3; ++f)
    io::savePointCloud (path ("cloud_" + std::to_string (f) + ".pcd"),
                        spherePoints (5000, 1.0 + 0.2 * f, Eigen::Vector3d::Zero (), 30 + f));
  io::PointCloudMesher coarse;
  coarse.setDepth (6);
  const MeshSequence sequence = io::loadMeshSequence (dir_.string (), coarse);
  ASSERT_EQ (sequence.size (), 3);
  for (int f = 0; f < 3; ++f)
  {
    EXPECT_EQ (sequence.source (f), path ("cloud_" + std::to_string (f) + ".pcd"));
    EXPECT_EQ (sequence[f].topology ().componentCount (), 1);
    EXPECT_LT (largestSphereDeviation (sequence[f], 1.0 + 0.2 * f), 0.05);
  }

  // A mesh file without faces is a point set (as scanners write PLY), meshed the same way.
  const Vertices points = spherePoints (5000, 1.5, Eigen::Vector3d::Zero (), 40);
  io::saveMesh (path ("points.ply"), TriangleMesh (points, Faces (0, 3)));
  const MeshSequence point_set = io::loadMeshSequence (path ("points.ply"), coarse);
  ASSERT_EQ (point_set.size (), 1);
  EXPECT_EQ (point_set[0].topology ().componentCount (), 1);
  EXPECT_LT (largestSphereDeviation (point_set[0], 1.5), 0.05);
  std::filesystem::remove (path ("points.ply"));

  // Meshes beside the clouds: the folder is refused, a pattern picks one kind.
  io::saveMesh (path ("mesh_0.ply"), sequence[0]);
  try
  {
    io::loadMeshSequence (dir_.string ());
    ADD_FAILURE () << "a folder of clouds and meshes was loaded";
  }
  catch (const KinematicsException& error)
  {
    EXPECT_THAT (error.reason (), HasSubstr ("3 point clouds and 1 mesh files"));
  }
  EXPECT_EQ (io::listSequenceFiles (path ("*.pcd")).size (), 3u);
  EXPECT_EQ (io::loadMeshSequence (path ("*.ply")).size (), 1);

  // A bad cloud is named with its frame.
  test::writeBytes (dir_ / "cloud_1.pcd", "garbage\n");
  try
  {
    io::loadMeshSequence (path ("*.pcd"), coarse);
    ADD_FAILURE () << "a bad cloud was loaded";
  }
  catch (const KinematicsException& error)
  {
    EXPECT_EQ (error.file (), path ("cloud_1.pcd"));
    EXPECT_EQ (error.frame (), 1);
  }
}
