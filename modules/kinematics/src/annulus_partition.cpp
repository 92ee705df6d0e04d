#include <pcl/kinematics/kinematics/annulus_partition.h>

#include <pcl/kinematics/common/exceptions.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pcl {
namespace kinematics {

std::vector<int>
Cone::annulusOfVertices (int vertex_count) const
{
  std::vector<int> annulus_of (static_cast<std::size_t> (vertex_count), -1);
  for (int k = 0; k < annulusCount (); ++k)
    for (int v : annuli[k])
      annulus_of[v] = k;
  return annulus_of;
}

std::vector<std::vector<int>>
connectedPieces (const TriangleMesh& mesh, const std::vector<int>& vertices)
{
  const MeshTopology& topology = mesh.topology ();
  const std::vector<int>& offsets = topology.neighborOffsets ();
  const std::vector<int>& neighbors = topology.neighbors ();
  std::vector<int> sorted = vertices;
  std::sort (sorted.begin (), sorted.end ());
  // piece_of: -2 outside the set, -1 in the set and not visited yet, else the piece index.
  std::vector<int> piece_of (static_cast<std::size_t> (mesh.vertexCount ()), -2);
  for (int v : sorted)
    piece_of[v] = -1;
  std::vector<std::vector<int>> pieces;
  std::vector<int> stack;
  for (int seed : sorted)
  {
    if (piece_of[seed] != -1)
      continue;
    const int index = static_cast<int> (pieces.size ());
    pieces.emplace_back ();
    piece_of[seed] = index;
    stack.assign (1, seed);
    while (!stack.empty ())
    {
      const int v = stack.back ();
      stack.pop_back ();
      pieces.back ().push_back (v);
      for (int i = offsets[v]; i < offsets[v + 1]; ++i)
      {
        const int w = neighbors[i];
        if (piece_of[w] == -1)
        {
          piece_of[w] = index;
          stack.push_back (w);
        }
      }
    }
    std::sort (pieces.back ().begin (), pieces.back ().end ());
  }
  return pieces;
}

Cone
partitionCone (const TriangleMesh& mesh, const Eigen::VectorXd& distances, int leaf_vertex,
               double width, int min_piece_vertices)
{
  if (distances.size () != mesh.vertexCount ())
    throw KinematicsException ("cone partition: " + std::to_string (distances.size ())
                               + " distances for " + std::to_string (mesh.vertexCount ())
                               + " vertices");
  if (leaf_vertex < 0 || leaf_vertex >= mesh.vertexCount ())
    throw KinematicsException ("cone partition: leaf vertex " + std::to_string (leaf_vertex)
                               + " out of range");
  if (!(width > 0.0) || !std::isfinite (width))
    throw KinematicsException ("cone partition: the annulus width must be positive and finite");

  // (1) B^k: the vertices whose distance from the leaf falls in [width k, width (k + 1)).
  std::vector<std::vector<int>> rings;
  for (int v = 0; v < mesh.vertexCount (); ++v)
  {
    const double d = distances[v];
    if (!std::isfinite (d))
      continue;
    const std::size_t k = static_cast<std::size_t> (std::max (0.0, std::floor (d / width)));
    if (k >= rings.size ())
      rings.resize (k + 1);
    rings[k].push_back (v);
  }

  Cone cone;
  cone.leaf_vertex = leaf_vertex;
  cone.width = width;
  for (std::size_t k = 0; k < rings.size (); ++k)
  {
    // (2) Connected pieces of B^k, slivers aside.
    std::vector<std::vector<int>> pieces = connectedPieces (mesh, rings[k]);
    pieces.erase (std::remove_if (pieces.begin (), pieces.end (),
                                  [&] (const std::vector<int>& p) {
                                    return static_cast<int> (p.size ()) < min_piece_vertices &&
                                           !std::binary_search (p.begin (), p.end (), leaf_vertex);
                                  }),
                  pieces.end ());
    if (k == 0)
    {
      // (3) The cone starts as the piece of B^0 that holds the leaf.
      for (std::vector<int>& piece : pieces)
        if (std::binary_search (piece.begin (), piece.end (), leaf_vertex))
          cone.annuli.push_back (std::move (piece));
      continue;
    }
    // (4) Grow while B^k is one piece; a disjoint ring ends the cone at a branch, a ring of
    // slivers only (the far end of the component) ends it too.
    if (pieces.size () != 1)
    {
      cone.ends_at_branch = pieces.size () > 1;
      break;
    }
    cone.annuli.push_back (std::move (pieces.front ()));
  }
  return cone;
}

}  // namespace kinematics
}  // namespace pcl
