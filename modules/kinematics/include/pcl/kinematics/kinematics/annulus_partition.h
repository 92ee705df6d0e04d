#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A cone (paper section 6.1.1.1): the contiguous annuli A^0, A^1, ... of one leaf. */
struct Cone
{
  /** \brief The leaf vertex the geodesic distances are measured from. */
  int leaf_vertex = -1;
  /** \brief The geodesic width delta of every annulus. */
  double width = 0.0;
  /** \brief annuli[k]: the vertices of A^k, distance in [width k, width (k + 1)), ascending. */
  std::vector<std::vector<int>> annuli;
  /** \brief True when growth stopped because the next ring B^k split into several pieces (a
    * branching of the body: annuli.back () is the conjugation area and overlaps other cones);
    * false when it stopped because the leaf's connected component was used up (or only
    * slivers of it were left).
    */
  bool ends_at_branch = false;

  /** \brief Number of annuli. */
  int
  annulusCount () const { return static_cast<int> (annuli.size ()); }

  /** \brief For each of the \a vertex_count vertices of the mesh, the annulus k it lies in
    * (the last one where annuli overlap), or -1 outside the cone.
    */
  std::vector<int>
  annulusOfVertices (int vertex_count) const;
};

/** \brief The connected pieces of the sub-mesh induced by \a vertices (edges with both ends in
  * the set), each sorted ascending, in order of their smallest vertex.
  */
std::vector<std::vector<int>>
connectedPieces (const TriangleMesh& mesh, const std::vector<int>& vertices);

/** \brief Partitions \a mesh into the cone of \a leaf_vertex (section 6.1.1.1):
  * (1) sub-surfaces B^k of the vertices whose distance (\a distances, from the leaf) lies in
  * [width k, width (k + 1)); (2) each split into connected pieces; (3) the cone starts as the
  * piece of B^0 that holds the leaf; (4) it grows by B^k for k = 1, 2, ... while B^k is one
  * connected piece, and stops at the first B^k that is disjoint (or empty). Pieces smaller than
  * \a min_piece_vertices vertices are ignored when deciding whether B^k is disjoint (and left
  * out of the cone): slivers of a coarse triangulation are not limbs.
  * \throws KinematicsException when the sizes disagree, the leaf is out of range or the width
  * is not positive.
  */
Cone
partitionCone (const TriangleMesh& mesh, const Eigen::VectorXd& distances, int leaf_vertex,
               double width, int min_piece_vertices = 1);

}  // namespace kinematics
}  // namespace pcl
