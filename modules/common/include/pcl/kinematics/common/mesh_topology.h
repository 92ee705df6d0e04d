#pragma once

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Row-major N x 3 array of triangle vertex indices. */
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** \brief Row-major E x 2 array of undirected edges (first index < second). */
using Edges = Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>;

/** \brief What validation found in a triangle list that is legal but worth knowing. */
struct MeshDiagnostics
{
  /** \brief Faces that use one vertex twice (kept out of the topology). */
  std::vector<int> degenerate_faces;
  /** \brief Faces with the same three vertices as an earlier face (kept out of the topology). */
  std::vector<int> duplicate_faces;
  /** \brief Number of edges shared by more than two faces. */
  int non_manifold_edges = 0;
  /** \brief Number of vertices that no face uses. */
  int unreferenced_vertices = 0;

  /** \brief True when nothing was found. */
  bool
  clean () const
  {
    return degenerate_faces.empty () && duplicate_faces.empty () && non_manifold_edges == 0 &&
           unreferenced_vertices == 0;
  }
};

/** \brief Connectivity of a triangle mesh and everything that follows from it alone:
  * compact (CSR) vertex adjacency, unique edges, connected components, Euler characteristic,
  * genus and boundary loops per component.
  *
  * It is immutable and shared between meshes with the same triangles (the frames of a
  * time-coherent sequence), so that it is computed once.
  */
class MeshTopology
{
public:
  using Ptr = std::shared_ptr<MeshTopology>;
  using ConstPtr = std::shared_ptr<const MeshTopology>;

  /** \brief Builds the topology of \a faces over \a vertex_count vertices.
    * \throws KinematicsException when an index is out of range.
    */
  MeshTopology (int vertex_count, Faces faces);

  /** \brief Number of vertices. */
  int
  vertexCount () const { return vertex_count_; }

  /** \brief The triangles as given, degenerate and duplicate ones included. */
  const Faces&
  faces () const { return faces_; }

  /** \brief Indices of the faces that take part in the topology (not degenerate, not duplicate). */
  const std::vector<int>&
  validFaces () const { return valid_faces_; }

  /** \brief Unique undirected edges of the valid faces. */
  const Edges&
  edges () const { return edges_; }

  /** \brief Neighbours of vertex \a v are neighbors()[neighborOffsets()[v] .. neighborOffsets()[v+1]). */
  const std::vector<int>&
  neighborOffsets () const { return neighbor_offsets_; }

  /** \brief Concatenated neighbour lists, see neighborOffsets(). */
  const std::vector<int>&
  neighbors () const { return neighbors_; }

  /** \brief For each entry of neighbors(), the index of that edge in edges(). */
  const std::vector<int>&
  neighborEdges () const { return neighbor_edges_; }

  /** \brief Number of neighbours of vertex \a v. */
  int
  degree (int v) const { return neighbor_offsets_[v + 1] - neighbor_offsets_[v]; }

  /** \brief Connected component of each vertex (0-based, by first appearance). An
    * unreferenced vertex is a component of its own.
    */
  const std::vector<int>&
  componentOf () const { return component_of_; }

  /** \brief Number of connected components. */
  int
  componentCount () const { return component_count_; }

  /** \brief Number of vertices in each component. */
  const std::vector<int>&
  componentSizes () const { return component_sizes_; }

  /** \brief V - E + F of the whole mesh. */
  int
  eulerCharacteristic () const;

  /** \brief V - E + F of each component. */
  const std::vector<int>&
  componentEulerCharacteristics () const { return component_euler_; }

  /** \brief Genus of each component, (2 - chi - boundary loops) / 2; meaningful for
    * orientable manifold components.
    */
  const std::vector<int>&
  componentGenus () const { return component_genus_; }

  /** \brief Closed boundary loops, each as the ordered vertex indices around it. */
  const std::vector<std::vector<int>>&
  boundaryLoops () const { return boundary_loops_; }

  /** \brief Faces that validation set aside and other remarks. */
  const MeshDiagnostics&
  diagnostics () const { return diagnostics_; }

private:
  void
  selectValidFaces ();
  void
  buildEdgesAndAdjacency ();
  void
  labelComponents ();
  void
  traceBoundaryLoops (const std::vector<int>& edge_face_count);
  void
  computeComponentInvariants ();

  int vertex_count_;
  Faces faces_;
  std::vector<int> valid_faces_;
  Edges edges_;
  std::vector<int> neighbor_offsets_;
  std::vector<int> neighbors_;
  std::vector<int> neighbor_edges_;
  std::vector<int> component_of_;
  int component_count_ = 0;
  std::vector<int> component_sizes_;
  std::vector<int> component_euler_;
  std::vector<int> component_genus_;
  std::vector<std::vector<int>> boundary_loops_;
  MeshDiagnostics diagnostics_;
};

}  // namespace kinematics
}  // namespace pcl
