#pragma once
// A PCL adapter: this header includes PCL's cloud types, the rest of the library does not.

#include <pcl/kinematics/common/triangle_mesh.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl {
namespace kinematics {
namespace io {

class PointCloudMesher;

/** \brief Whether \a path names a point-cloud file that the sequence loader meshes (.pcd, any
  * case). */
bool
isPointCloudFile (const std::string& path);

/** \brief Reads a PCD file (ASCII, binary or binary compressed) into a cloud; \a has_normals
  * tells whether the file had normal_x, normal_y and normal_z fields (otherwise they are 0).
  * \throws KinematicsException naming the file when it is missing, unreadable, not a PCD file,
  *         or has no x, y, z fields or no points.
  */
pcl::PointCloud<pcl::PointNormal>::Ptr
loadPointCloud (const std::string& path, bool& has_normals);

/** \brief Writes \a points (one row per point) to \a path as a binary PCD file, with
  * \a normals when it has as many rows (x y z only when it is empty); the file appears whole
  * or not at all.
  * \throws KinematicsException when the sizes disagree or the file cannot be written.
  */
void
savePointCloud (const std::string& path, const Vertices& points, const Vertices& normals = Vertices ());

/** \brief Meshes \a points (one row per point; normals are estimated) with a copy of \a mesher:
  * a mesh file without faces, as scanners write their point sets in PLY, is one.
  * \throws KinematicsException (see PointCloudMesher::reconstruct ()).
  */
TriangleMesh
meshPointSet (const Vertices& points, const PointCloudMesher& mesher);

/** \brief Reads the PCD file \a path and meshes it with a copy of \a mesher.
  * \throws KinematicsException naming the file (see loadPointCloud () and
  *         PointCloudMesher::reconstruct ()).
  */
TriangleMesh
loadMeshedPointCloud (const std::string& path, const PointCloudMesher& mesher);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
