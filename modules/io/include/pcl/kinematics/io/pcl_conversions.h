#pragma once

// The PCL adapters live in this header alone, so that code using the rest of the library
// does not pay for PCL's headers.

#include <pcl/kinematics/common/triangle_mesh.h>

#include <pcl/PolygonMesh.h>
#include <pcl/Vertices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief A TriangleMesh from a pcl::PolygonMesh (its cloud must have x, y, z fields);
  * polygons with more than three corners are fanned into triangles.
  * \throws KinematicsException when the cloud has no x/y/z or a polygon is invalid.
  */
TriangleMesh
fromPolygonMesh (const pcl::PolygonMesh& polygon_mesh);

/** \brief A pcl::PolygonMesh (PointXYZ cloud and triangles) from \a mesh. */
pcl::PolygonMesh
toPolygonMesh (const TriangleMesh& mesh);

/** \brief A TriangleMesh from a cloud and its polygons. */
TriangleMesh
fromPointCloud (const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<pcl::Vertices>& polygons);

/** \brief \a points (one row per point) as a PointXYZ cloud, in float precision. */
pcl::PointCloud<pcl::PointXYZ>::Ptr
toPointCloud (const Vertices& points);

/** \brief The vertices of \a mesh as a PointXYZ cloud. */
pcl::PointCloud<pcl::PointXYZ>::Ptr
toPointCloud (const TriangleMesh& mesh);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
