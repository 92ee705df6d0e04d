#pragma once

#include <pcl/kinematics/common/mesh_topology.h>

#include <Eigen/Core>

#include <memory>

namespace pcl {
namespace kinematics {

/** \brief Row-major N x 3 array of vertex positions. */
using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** \brief A triangle mesh as plain Eigen arrays, validated on construction, with its derived
  * geometry (edge lengths, face and vertex areas, area-weighted vertex normals) computed once.
  *
  * The connectivity lives in a shared, immutable MeshTopology: withVertices() makes a mesh of
  * the same triangles at new positions without recomputing it (time-coherent sequences).
  * TriangleMesh is a value type: cheap to copy, safe to read from many threads.
  */
class TriangleMesh
{
public:
  using Ptr = std::shared_ptr<TriangleMesh>;
  using ConstPtr = std::shared_ptr<const TriangleMesh>;

  /** \brief An empty mesh. */
  TriangleMesh ();

  /** \brief Validates and builds a mesh.
    * \throws KinematicsException when a coordinate is not finite or a face index is out of
    * range. Degenerate and duplicate faces are kept and reported in diagnostics().
    */
  TriangleMesh (Vertices vertices, Faces faces);

  /** \brief A mesh with the connectivity of \a topology at \a vertices.
    * \throws KinematicsException when the sizes disagree or a coordinate is not finite.
    */
  TriangleMesh (Vertices vertices, MeshTopology::ConstPtr topology);

  /** \brief The same connectivity at new vertex positions. */
  TriangleMesh
  withVertices (Vertices vertices) const;

  /** \brief Number of vertices. */
  int
  vertexCount () const { return static_cast<int> (vertices_.rows ()); }

  /** \brief Number of faces (as given, including degenerate ones). */
  int
  faceCount () const { return static_cast<int> (topology_->faces ().rows ()); }

  /** \brief True when the mesh has no vertices. */
  bool
  empty () const { return vertices_.rows () == 0; }

  /** \brief Vertex positions. */
  const Vertices&
  vertices () const { return vertices_; }

  /** \brief Position of vertex \a v. */
  Eigen::Vector3d
  vertex (int v) const { return vertices_.row (v).transpose (); }

  /** \brief The triangles. */
  const Faces&
  faces () const { return topology_->faces (); }

  /** \brief The shared connectivity. */
  const MeshTopology&
  topology () const { return *topology_; }

  /** \brief The shared connectivity as a pointer, to build meshes that share it. */
  const MeshTopology::ConstPtr&
  topologyPtr () const { return topology_; }

  /** \brief True when \a other has exactly this mesh's vertex count and triangles (the same
    * connectivity, shared or equal): the two are then one surface in two poses, with the same
    * topology and a known vertex correspondence.
    */
  bool
  sharesConnectivityWith (const TriangleMesh& other) const;

  /** \brief Length of each edge of topology().edges(). */
  const Eigen::VectorXd&
  edgeLengths () const { return edge_lengths_; }

  /** \brief Area of each face (0 for degenerate faces). */
  const Eigen::VectorXd&
  faceAreas () const { return face_areas_; }

  /** \brief One third of the area of the faces around each vertex (barycentric area). */
  const Eigen::VectorXd&
  vertexAreas () const { return vertex_areas_; }

  /** \brief Unit vertex normals, the area-weighted mean of the adjacent face normals. */
  const Vertices&
  vertexNormals () const { return vertex_normals_; }

  /** \brief Total surface area. */
  double
  area () const { return face_areas_.sum (); }

  /** \brief Minimum corner of the axis-aligned bounding box. */
  Eigen::Vector3d
  boundingBoxMin () const;

  /** \brief Maximum corner of the axis-aligned bounding box. */
  Eigen::Vector3d
  boundingBoxMax () const;

  /** \brief Length of the diagonal of the axis-aligned bounding box (the scale of EVALUATION.md). */
  double
  boundingBoxDiagonal () const;

private:
  void
  validateVertices () const;
  void
  computeGeometry ();

  Vertices vertices_;
  MeshTopology::ConstPtr topology_;
  Eigen::VectorXd edge_lengths_;
  Eigen::VectorXd face_areas_;
  Eigen::VectorXd vertex_areas_;
  Vertices vertex_normals_;
};

}  // namespace kinematics
}  // namespace pcl
