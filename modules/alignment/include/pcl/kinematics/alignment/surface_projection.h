#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Closest points on a triangle mesh's surface: the nearest vertex by an exact FLANN
  * k-d tree over the vertices, then the closest point on the triangles around it.
  *
  * The answer is the true closest surface point whenever that point lies on a triangle of the
  * nearest vertex (always for points near a reasonably even mesh, which is what Step II
  * queries: deformed vertices next to their target surface).
  */
class SurfaceProjection
{
public:
  using Ptr = std::shared_ptr<SurfaceProjection>;
  using ConstPtr = std::shared_ptr<const SurfaceProjection>;

  /** \brief No surface yet. */
  SurfaceProjection ();
  /** \brief Releases the tree. */
  ~SurfaceProjection ();
  SurfaceProjection (const SurfaceProjection&) = delete;
  SurfaceProjection&
  operator= (const SurfaceProjection&) = delete;

  /** \brief Sets the surface and builds the tree.
    * \throws KinematicsException when the mesh has no vertex.
    */
  void
  setInputMesh (const TriangleMesh& mesh);

  /** \brief For each row of \a points the closest point found on the surface.
    * \param[in] points query points
    * \param[out] closest one row per query
    * \param[out] distances the distance to it (may be null)
    * \throws KinematicsException when no mesh was set.
    */
  void
  project (const Vertices& points, Vertices& closest, Eigen::VectorXd* distances = nullptr) const;

  /** \brief As project(), starting each search from a hint instead of the k-d tree: from
    * hints[i] the search walks to ever nearer neighbouring vertices until none is nearer, then
    * takes the closest point on the triangles around that vertex. Much faster when the
    * points moved little since the hints were found (the rounds of an iterative fit); a hint
    * of -1 (or out of range) uses the tree. \a hints is updated to the vertices reached.
    * \throws KinematicsException when no mesh was set or the sizes differ.
    */
  void
  projectFrom (const Vertices& points, std::vector<int>& hints, Vertices& closest,
               Eigen::VectorXd* distances = nullptr) const;

  /** \brief Mean distance from \a points to the surface. */
  double
  meanDistance (const Vertices& points) const;

private:
  struct Tree;

  /** The closest point on the triangles around vertex \a u and its squared distance. */
  Eigen::Vector3d
  closestAround (int u, const Eigen::Vector3d& p, double& squared_distance) const;

  TriangleMesh mesh_;
  std::vector<int> face_offsets_;
  std::vector<int> incident_faces_;
  std::unique_ptr<Tree> tree_;
};

/** \brief The point of triangle (\a a, \a b, \a c) closest to \a p (Ericson, Real-Time
  * Collision Detection, 5.1.5).
  */
Eigen::Vector3d
closestPointOnTriangle (const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c);

}  // namespace kinematics
}  // namespace pcl
