// Adapters between TriangleMesh and PCL's mesh and cloud types (with point_cloud_io.cpp and
// point_cloud_mesher.cpp, the files of the library that include PCL).

#include <pcl/kinematics/io/pcl_conversions.h>

#include <pcl/kinematics/common/exceptions.h>

#include <pcl/PCLPointField.h>
#include <pcl/conversions.h>  // toPCLPointCloud2

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

Faces
fanPolygons (const std::vector<pcl::Vertices>& polygons, std::size_t vertex_count)
{
  std::size_t triangle_count = 0;
  for (std::size_t p = 0; p < polygons.size (); ++p)
  {
    const auto& corners = polygons[p].vertices;
    if (corners.size () < 3)
      throw KinematicsException ("polygon " + std::to_string (p) + " has " + std::to_string (corners.size ()) +
                                 " corners; at least 3 are needed");
    for (const auto index : corners)
      // pcl::index_t is signed or unsigned depending on how PCL was built.
      if (static_cast<long long> (index) < 0 || static_cast<unsigned long long> (index) >= vertex_count)
        throw KinematicsException ("polygon " + std::to_string (p) + " uses vertex " + std::to_string (index) +
                                   ", out of range for " + std::to_string (vertex_count) + " points");
    triangle_count += corners.size () - 2;
  }
  Faces faces (static_cast<Eigen::Index> (triangle_count), 3);
  Eigen::Index row = 0;
  for (const pcl::Vertices& polygon : polygons)
    for (std::size_t k = 1; k + 1 < polygon.vertices.size (); ++k)  // fan around the first corner
      faces.row (row++) << static_cast<int> (polygon.vertices[0]), static_cast<int> (polygon.vertices[k]),
          static_cast<int> (polygon.vertices[k + 1]);
  return faces;
}

std::vector<pcl::Vertices>
trianglesOf (const TriangleMesh& mesh)
{
  const Faces& faces = mesh.faces ();
  std::vector<pcl::Vertices> polygons (static_cast<std::size_t> (faces.rows ()));
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
    polygons[f].vertices = {static_cast<pcl::index_t> (faces (f, 0)), static_cast<pcl::index_t> (faces (f, 1)),
                            static_cast<pcl::index_t> (faces (f, 2))};
  return polygons;
}

}  // namespace

TriangleMesh
fromPolygonMesh (const pcl::PolygonMesh& polygon_mesh)
{
  // The coordinates are read from the blob directly rather than through
  // pcl::fromPCLPointCloud2: that keeps double fields at full precision (PCL's field mapping
  // only matches float x/y/z and prints a warning otherwise) and checks the sizes first.
  const pcl::PCLPointCloud2& cloud = polygon_mesh.cloud;
  const pcl::PCLPointField* axes[3] = {nullptr, nullptr, nullptr};
  for (const pcl::PCLPointField& field : cloud.fields)
    for (int c = 0; c < 3; ++c)
      if (field.name == std::string (1, "xyz"[c]) && !axes[c])
        axes[c] = &field;
  for (int c = 0; c < 3; ++c)
  {
    if (!axes[c])
      throw KinematicsException (std::string ("the PolygonMesh cloud has no '") + "xyz"[c] + "' field");
    if (axes[c]->datatype != pcl::PCLPointField::FLOAT32 && axes[c]->datatype != pcl::PCLPointField::FLOAT64)
      throw KinematicsException (std::string ("the PolygonMesh cloud's '") + "xyz"[c] +
                                 "' field is neither float32 nor float64");
    const std::size_t size = axes[c]->datatype == pcl::PCLPointField::FLOAT32 ? 4 : 8;
    if (axes[c]->offset + size > cloud.point_step)
      throw KinematicsException (std::string ("the PolygonMesh cloud's '") + "xyz"[c] +
                                 "' field lies outside its point_step");
  }
  const std::size_t width = cloud.width;
  const std::size_t height = cloud.height;
  if (width > 0 && height > 0 &&
      (static_cast<std::size_t> (cloud.row_step) < width * cloud.point_step ||
       cloud.data.size () < static_cast<std::size_t> (cloud.row_step) * (height - 1) + width * cloud.point_step))
    throw KinematicsException ("the PolygonMesh cloud's data (" + std::to_string (cloud.data.size ()) +
                               " bytes) is smaller than its width, height and point_step say");

  const bool swap = cloud.is_bigendian != (__BYTE_ORDER__ == __ORDER_BIG_ENDIAN__);
  const auto load = [swap] (const std::uint8_t* p, bool is_double) {
    std::uint8_t bytes[8];
    const std::size_t size = is_double ? 8 : 4;
    std::copy (p, p + size, bytes);
    if (swap)
      std::reverse (bytes, bytes + size);
    if (is_double)
    {
      double value;
      std::memcpy (&value, bytes, 8);
      return value;
    }
    float value;
    std::memcpy (&value, bytes, 4);
    return static_cast<double> (value);
  };
  Vertices vertices (static_cast<Eigen::Index> (width * height), 3);
  for (std::size_t row = 0; row < height; ++row)
    for (std::size_t column = 0; column < width; ++column)
    {
      const std::size_t i = row * width + column;
      const std::uint8_t* point = cloud.data.data () + row * cloud.row_step + column * cloud.point_step;
      for (int c = 0; c < 3; ++c)
        vertices (static_cast<Eigen::Index> (i), c) =
            load (point + axes[c]->offset, axes[c]->datatype == pcl::PCLPointField::FLOAT64);
      if (!vertices.row (static_cast<Eigen::Index> (i)).allFinite ())
        throw KinematicsException ("point " + std::to_string (i) + " has a coordinate that is NaN or infinite");
    }
  return TriangleMesh (std::move (vertices), fanPolygons (polygon_mesh.polygons, width * height));
}

pcl::PolygonMesh
toPolygonMesh (const TriangleMesh& mesh)
{
  pcl::PolygonMesh polygon_mesh;
  pcl::toPCLPointCloud2 (*toPointCloud (mesh), polygon_mesh.cloud);
  polygon_mesh.polygons = trianglesOf (mesh);
  return polygon_mesh;
}

TriangleMesh
fromPointCloud (const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<pcl::Vertices>& polygons)
{
  Vertices vertices (static_cast<Eigen::Index> (cloud.size ()), 3);
  for (std::size_t i = 0; i < cloud.size (); ++i)
  {
    const pcl::PointXYZ& point = cloud[i];
    if (!std::isfinite (point.x) || !std::isfinite (point.y) || !std::isfinite (point.z))
      throw KinematicsException ("point " + std::to_string (i) + " has a coordinate that is NaN or infinite");
    vertices.row (static_cast<Eigen::Index> (i)) << point.x, point.y, point.z;
  }
  return TriangleMesh (std::move (vertices), fanPolygons (polygons, cloud.size ()));
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
toPointCloud (const Vertices& points)
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
  cloud->resize (static_cast<std::size_t> (points.rows ()));
  for (Eigen::Index i = 0; i < points.rows (); ++i)
    (*cloud)[i] = pcl::PointXYZ (static_cast<float> (points (i, 0)), static_cast<float> (points (i, 1)),
                                 static_cast<float> (points (i, 2)));
  cloud->width = static_cast<std::uint32_t> (cloud->size ());
  cloud->height = 1;
  cloud->is_dense = points.allFinite ();
  return cloud;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
toPointCloud (const TriangleMesh& mesh)
{
  return toPointCloud (mesh.vertices ());
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
