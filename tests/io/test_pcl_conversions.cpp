// The PCL adapters: TriangleMesh <-> pcl::PolygonMesh and pcl::PointCloud.

#include "io_test_utils.h"

#include <pcl/kinematics/io/pcl_conversions.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <pcl/conversions.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

using namespace pcl::kinematics;
using namespace pcl::kinematics::test;

TEST (PclConversions, PolygonMeshRoundTripKeepsTrianglesAndFloatPositions)
{
  const TriangleMesh torus = synthetic::makeTorus (2.0, 0.5, 20, 8);
  const pcl::PolygonMesh polygon_mesh = io::toPolygonMesh (torus);
  EXPECT_EQ (polygon_mesh.cloud.width * polygon_mesh.cloud.height, static_cast<std::uint32_t> (torus.vertexCount ()));
  ASSERT_EQ (polygon_mesh.polygons.size (), static_cast<std::size_t> (torus.faceCount ()));
  EXPECT_EQ (polygon_mesh.polygons[5].vertices[1], torus.faces () (5, 1));
  const TriangleMesh back = io::fromPolygonMesh (polygon_mesh);
  expectSameMesh (torus, back, 1e-6);  // PointXYZ holds floats
  EXPECT_EQ (back.topology ().componentGenus ()[0], 1);
}

TEST (PclConversions, PointCloudRoundTripAndPolygonFanning)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (2.0, 1);
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = io::toPointCloud (sphere);
  ASSERT_EQ (cloud->size (), static_cast<std::size_t> (sphere.vertexCount ()));
  EXPECT_EQ (cloud->width, cloud->size ());
  EXPECT_EQ (cloud->height, 1u);
  EXPECT_TRUE (cloud->is_dense);
  EXPECT_NEAR ((*cloud)[7].y, sphere.vertex (7).y (), 1e-6);

  pcl::PointCloud<pcl::PointXYZ> square;
  for (const auto& p : {pcl::PointXYZ (0, 0, 0), pcl::PointXYZ (1, 0, 0), pcl::PointXYZ (1, 1, 0), pcl::PointXYZ (0, 1, 0)})
    square.push_back (p);
  pcl::Vertices quad;
  quad.vertices = {0, 1, 2, 3};
  const TriangleMesh mesh = io::fromPointCloud (square, {quad});
  ASSERT_EQ (mesh.faceCount (), 2);
  Faces expected (2, 3);
  expected << 0, 1, 2, 0, 2, 3;
  EXPECT_TRUE (mesh.faces () == expected);
  EXPECT_NEAR (mesh.area (), 1.0, 1e-12);
}

TEST (PclConversions, CloudsWithExtraFieldsConvert)
{
  pcl::PointCloud<pcl::PointXYZRGBNormal> rich;
  for (int i = 0; i < 3; ++i)
  {
    pcl::PointXYZRGBNormal p;
    p.x = static_cast<float> (i == 1);
    p.y = static_cast<float> (i == 2);
    p.z = 0.5f;
    p.r = 200;
    rich.push_back (p);
  }
  pcl::PolygonMesh polygon_mesh;
  pcl::toPCLPointCloud2 (rich, polygon_mesh.cloud);
  pcl::Vertices triangle;
  triangle.vertices = {0, 1, 2};
  polygon_mesh.polygons = {triangle};
  const TriangleMesh mesh = io::fromPolygonMesh (polygon_mesh);
  EXPECT_EQ (mesh.vertexCount (), 3);
  EXPECT_EQ (mesh.vertices () (1, 0), 1.0);
  EXPECT_EQ (mesh.vertices () (2, 2), 0.5);
}

namespace {

/** A cloud of \a points with double x, y, z fields, built by hand as another tool might. */
pcl::PCLPointCloud2
makeDoubleCloud (const std::vector<Eigen::Vector3d>& points)
{
  pcl::PCLPointCloud2 cloud;
  for (int c = 0; c < 3; ++c)
  {
    pcl::PCLPointField field;
    field.name = std::string (1, "xyz"[c]);
    field.offset = static_cast<std::uint32_t> (8 * c);
    field.datatype = pcl::PCLPointField::FLOAT64;
    field.count = 1;
    cloud.fields.push_back (field);
  }
  cloud.point_step = 24;
  cloud.width = static_cast<std::uint32_t> (points.size ());
  cloud.height = 1;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize (cloud.row_step);
  for (std::size_t i = 0; i < points.size (); ++i)
    std::memcpy (cloud.data.data () + 24 * i, points[i].data (), 24);
  return cloud;
}

}  // namespace

TEST (PclConversions, DoubleFieldsKeepTheirPrecision)
{
  pcl::PolygonMesh polygon_mesh;
  polygon_mesh.cloud = makeDoubleCloud ({{0.1, 0.2, 0.3}, {1.0 / 3.0, 0.0, 0.0}, {0.0, 1.0 + 1e-12, 0.0}});
  pcl::Vertices triangle;
  triangle.vertices = {0, 1, 2};
  polygon_mesh.polygons = {triangle};
  const TriangleMesh mesh = io::fromPolygonMesh (polygon_mesh);
  EXPECT_EQ (mesh.vertices () (1, 0), 1.0 / 3.0);
  EXPECT_EQ (mesh.vertices () (2, 1), 1.0 + 1e-12);

  polygon_mesh.cloud.data.resize (50);  // shorter than 3 points of 24 bytes
  EXPECT_TRUE (throwsWith ([&] { io::fromPolygonMesh (polygon_mesh); }, {"smaller than its width"}));
}

TEST (PclConversions, BadInputThrows)
{
  pcl::PointCloud<pcl::Intensity> intensities;
  intensities.push_back (pcl::Intensity ());
  pcl::PolygonMesh no_xyz;
  pcl::toPCLPointCloud2 (intensities, no_xyz.cloud);
  EXPECT_TRUE (throwsWith ([&] { io::fromPolygonMesh (no_xyz); }, {"no 'x' field"}));

  pcl::PointCloud<pcl::PointXYZ> points;
  points.push_back (pcl::PointXYZ (0, 0, 0));
  points.push_back (pcl::PointXYZ (1, 0, 0));
  points.push_back (pcl::PointXYZ (0, 1, 0));
  pcl::Vertices out_of_range;
  out_of_range.vertices = {0, 1, 3};
  EXPECT_TRUE (throwsWith ([&] { io::fromPointCloud (points, {out_of_range}); }, {"polygon 0 uses vertex 3"}));
  pcl::Vertices two;
  two.vertices = {0, 1};
  EXPECT_TRUE (throwsWith ([&] { io::fromPointCloud (points, {two}); }, {"polygon 0 has 2 corners"}));
  points[1].y = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_TRUE (throwsWith ([&] { io::fromPointCloud (points, {}); }, {"point 1", "NaN"}));
}
