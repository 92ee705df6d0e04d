#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief How geodesic distances are approximated on a triangle mesh. */
enum class GeodesicMethod
{
  /** Shortest paths along mesh edges (Dijkstra). Fast; overestimates the true surface
    * distance by the "metrication error" of the edge graph, a few percent on typical meshes. */
  Dijkstra,
  /** Fast marching on the triangulation (Kimmel & Sethian 1998): the wavefront crosses the
    * triangles, so paths are not restricted to edges. About 2-3x the cost of Dijkstra. */
  FastMarching
};

/** \brief Distance value of a vertex that no source reaches (another connected component). */
constexpr double kUnreachable = std::numeric_limits<double>::infinity ();

/** \brief Single- and multi-source geodesic distances on one TriangleMesh.
  *
  * Distances never cross between connected components: vertices of a component without a
  * source get kUnreachable, and every sum over distances in this library runs per component.
  * The solver keeps its work arrays between calls, so reuse one instance per mesh and thread;
  * distinct instances are independent and may run concurrently.
  *
  * \code
  * pcl::kinematics::GeodesicDistance geodesic;
  * geodesic.setInputMesh (mesh);
  * Eigen::VectorXd distances;
  * geodesic.compute (leaf_vertex, distances);
  * \endcode
  */
class GeodesicDistance
{
public:
  using Ptr = std::shared_ptr<GeodesicDistance>;
  using ConstPtr = std::shared_ptr<const GeodesicDistance>;

  /** \brief A solver without a mesh; call setInputMesh() before compute(). */
  GeodesicDistance () = default;

  /** \brief A solver for \a mesh using \a method. */
  explicit GeodesicDistance (const TriangleMesh& mesh, GeodesicMethod method = GeodesicMethod::FastMarching);

  /** \brief Sets the mesh (copied; TriangleMesh shares its topology, so this is cheap). */
  void
  setInputMesh (const TriangleMesh& mesh);

  /** \brief The mesh distances are computed on. */
  const TriangleMesh&
  getInputMesh () const { return mesh_; }

  /** \brief Sets the method (default FastMarching). */
  void
  setMethod (GeodesicMethod method) { method_ = method; }

  /** \brief The method in use. */
  GeodesicMethod
  getMethod () const { return method_; }

  /** \brief Distances from vertex \a source to every vertex.
    * \throws KinematicsException when \a source is out of range.
    */
  void
  compute (int source, Eigen::VectorXd& distances);

  /** \brief Distances from the nearest of \a sources to every vertex. */
  void
  compute (const std::vector<int>& sources, Eigen::VectorXd& distances);

  /** \brief Like compute(), but stops once every vertex closer than \a max_distance is final;
    * farther vertices keep an upper bound or kUnreachable. For local neighbourhoods.
    */
  void
  computeWithin (const std::vector<int>& sources, double max_distance, Eigen::VectorXd& distances);

private:
  void
  buildFaceIncidence ();
  void
  run (const std::vector<int>& sources, double max_distance, Eigen::VectorXd& distances);
  void
  seedSourceNeighbourhood (int source, Eigen::VectorXd& distances);
  void
  relaxEdges (int v, Eigen::VectorXd& distances);
  void
  relaxTriangles (int v, Eigen::VectorXd& distances);

  TriangleMesh mesh_;
  GeodesicMethod method_ = GeodesicMethod::FastMarching;
  /** The CSR adjacency with each edge's length beside its end vertex, for cache locality. */
  struct Arc
  {
    int to;
    double length;
  };
  std::vector<Arc> arcs_;
  /** Faces around each vertex, CSR: face_offsets_[v] .. face_offsets_[v+1] into incident_faces_. */
  std::vector<int> face_offsets_;
  std::vector<int> incident_faces_;
  /** Work arrays reused between calls: an indexed 4-ary min-heap of vertices keyed by their
    * tentative distance (decrease-key in place, so the heap never holds stale entries), and each
    * vertex's slot in it (kNotQueued, kFrozen, or its index). */
  std::vector<int> heap_;
  std::vector<int> slot_;
  static constexpr int kNotQueued = -1;
  static constexpr int kFrozen = -2;

  void
  push (int v, double distance, Eigen::VectorXd& distances);
  int
  popNearest (const Eigen::VectorXd& distances);
  void
  siftUp (int index, const Eigen::VectorXd& distances);
  void
  siftDown (int index, const Eigen::VectorXd& distances);
  bool
  frozen (int v) const { return slot_[v] == kFrozen; }
};

}  // namespace kinematics
}  // namespace pcl
