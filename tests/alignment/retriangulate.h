#pragma once
// Test helper: independent re-triangulation of a surface with a known map back to it.

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <map>
#include <random>
#include <vector>

namespace pcl {
namespace kinematics {
namespace test {

/** A frame re-triangulated independently of the others: one new vertex at a random point
  * (random barycentric coordinates) of every face, and for every old vertex its ring of
  * face points triangulated as a fan from a random corner (the dual polygon). No old vertex
  * survives, and every new vertex lies on the old surface.
  */
struct Retriangulated
{
  TriangleMesh mesh;
  std::vector<int> face;                 // old face of each new vertex
  std::vector<Eigen::Vector3d> weights;  // its barycentric coordinates in that face
};

inline Retriangulated
retriangulate (const TriangleMesh& mesh, std::mt19937& rng)
{
  const Faces& faces = mesh.faces ();
  const int n = mesh.vertexCount ();
  Retriangulated out;
  std::uniform_real_distribution<double> uniform (0.15, 1.0);
  Vertices points (faces.rows (), 3);
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
  {
    Eigen::Vector3d w (uniform (rng), uniform (rng), uniform (rng));
    w /= w.sum ();
    points.row (f) = (w[0] * mesh.vertex (faces (f, 0)) + w[1] * mesh.vertex (faces (f, 1)) +
                      w[2] * mesh.vertex (faces (f, 2)))
                         .transpose ();
    out.face.push_back (static_cast<int> (f));
    out.weights.push_back (w);
  }
  // Around vertex v the faces follow each other as (v, a, b) -> (v, b, c): key "a" to the face.
  std::vector<std::map<int, int>> next_face (static_cast<std::size_t> (n));
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
    for (int k = 0; k < 3; ++k)
      next_face[faces (f, k)][faces (f, (k + 1) % 3)] = static_cast<int> (f);
  std::vector<Eigen::RowVector3i> triangles;
  for (int v = 0; v < n; ++v)
  {
    if (next_face[v].empty ())
      continue;
    std::vector<int> ring;
    int f = next_face[v].begin ()->second;
    for (std::size_t guard = 0; guard <= next_face[v].size (); ++guard)
    {
      ring.push_back (f);
      int k = 0;
      while (faces (f, k) != v)
        ++k;
      const auto it = next_face[v].find (faces (f, (k + 2) % 3));
      if (it == next_face[v].end () || it->second == ring.front ())
        break;
      f = it->second;
    }
    const int m = static_cast<int> (ring.size ());
    const int start = std::uniform_int_distribution<int> (0, m - 1) (rng);
    for (int i = 1; i + 1 < m; ++i)
      triangles.emplace_back (ring[start], ring[(start + i) % m], ring[(start + i + 1) % m]);
  }
  Faces new_faces (static_cast<Eigen::Index> (triangles.size ()), 3);
  for (std::size_t i = 0; i < triangles.size (); ++i)
    new_faces.row (static_cast<Eigen::Index> (i)) = triangles[i];
  out.mesh = TriangleMesh (std::move (points), std::move (new_faces));
  return out;
}

/** Where the point of reference vertex \a v of \a reference lies on \a posed, a frame with the
  * connectivity of the mesh \a reference was made from. */
inline Eigen::Vector3d
truePosition (const Retriangulated& reference, int v, const TriangleMesh& posed)
{
  const Eigen::RowVector3i corners = posed.faces ().row (reference.face[v]);
  const Eigen::Vector3d& w = reference.weights[v];
  return w[0] * posed.vertex (corners[0]) + w[1] * posed.vertex (corners[1]) + w[2] * posed.vertex (corners[2]);
}

}  // namespace test
}  // namespace kinematics
}  // namespace pcl
