#include <pcl/kinematics/alignment/surface_projection.h>
#include <pcl/kinematics/common/exceptions.h>

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>

#include <cmath>
#include <limits>
#include <string>

namespace pcl {
namespace kinematics {

struct SurfaceProjection::Tree
{
  explicit Tree (const Vertices& points)
    : index (flann::Matrix<double> (const_cast<double*> (points.data ()), static_cast<std::size_t> (points.rows ()), 3),
             flann::KDTreeSingleIndexParams (10, true))
  {
    index.buildIndex ();
  }

  int
  nearest (const double* query) const
  {
    flann::KNNSimpleResultSet<double> result (1);
    index.findNeighbors (result, query, params);
    std::size_t found = 0;
    double distance = 0.0;
    result.copy (&found, &distance, 1);
    return static_cast<int> (found);
  }

  flann::KDTreeSingleIndex<flann::L2<double>> index;
  flann::SearchParams params{-1, 0.0f, true};
};

SurfaceProjection::SurfaceProjection () = default;
SurfaceProjection::~SurfaceProjection () = default;

void
SurfaceProjection::setInputMesh (const TriangleMesh& mesh)
{
  if (mesh.empty ())
    throw KinematicsException ("SurfaceProjection: the mesh has no vertex");
  mesh_ = mesh;
  const int n = mesh.vertexCount ();
  const MeshTopology& topology = mesh.topology ();
  face_offsets_.assign (static_cast<std::size_t> (n) + 1, 0);
  for (const int f : topology.validFaces ())
    for (int k = 0; k < 3; ++k)
      ++face_offsets_[static_cast<std::size_t> (mesh.faces () (f, k)) + 1];
  for (int v = 0; v < n; ++v)
    face_offsets_[v + 1] += face_offsets_[v];
  incident_faces_.assign (static_cast<std::size_t> (face_offsets_.back ()), 0);
  std::vector<int> fill (face_offsets_.begin (), face_offsets_.end () - 1);
  for (const int f : topology.validFaces ())
    for (int k = 0; k < 3; ++k)
      incident_faces_[fill[mesh.faces () (f, k)]++] = f;
  tree_ = std::make_unique<Tree> (mesh_.vertices ());
}

Eigen::Vector3d
closestPointOnTriangle (const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot (ap), d2 = ac.dot (ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot (bp), d4 = ac.dot (bp);
  if (d3 >= 0.0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
    return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot (cp), d6 = ac.dot (cp);
  if (d6 >= 0.0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
    return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0.0))
    return a;  // degenerate triangle
  const double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

Eigen::Vector3d
SurfaceProjection::closestAround (int u, const Eigen::Vector3d& p, double& squared_distance) const
{
  const Faces& faces = mesh_.faces ();
  Eigen::Vector3d best = mesh_.vertex (u);
  squared_distance = (best - p).squaredNorm ();
  for (int k = face_offsets_[u]; k < face_offsets_[u + 1]; ++k)
  {
    const int f = incident_faces_[k];
    const Eigen::Vector3d q =
        closestPointOnTriangle (p, mesh_.vertex (faces (f, 0)), mesh_.vertex (faces (f, 1)), mesh_.vertex (faces (f, 2)));
    const double d = (q - p).squaredNorm ();
    if (d < squared_distance)
    {
      squared_distance = d;
      best = q;
    }
  }
  return best;
}

void
SurfaceProjection::project (const Vertices& points, Vertices& closest, Eigen::VectorXd* distances) const
{
  std::vector<int> hints (static_cast<std::size_t> (points.rows ()), -1);
  projectFrom (points, hints, closest, distances);
}

void
SurfaceProjection::projectFrom (const Vertices& points, std::vector<int>& hints, Vertices& closest,
                                Eigen::VectorXd* distances) const
{
  if (!tree_)
    throw KinematicsException ("SurfaceProjection: no mesh was set");
  if (hints.size () != static_cast<std::size_t> (points.rows ()))
    throw KinematicsException ("SurfaceProjection: " + std::to_string (hints.size ()) + " hints for " +
                               std::to_string (points.rows ()) + " points");
  closest.resize (points.rows (), 3);
  if (distances)
    distances->resize (points.rows ());
  const MeshTopology& topology = mesh_.topology ();
  const std::vector<int>& offsets = topology.neighborOffsets ();
  const std::vector<int>& neighbors = topology.neighbors ();
  const int n = mesh_.vertexCount ();
  for (Eigen::Index i = 0; i < points.rows (); ++i)
  {
    const Eigen::Vector3d p = points.row (i).transpose ();
    int u = hints[i];
    if (u < 0 || u >= n)
      u = tree_->nearest (points.row (i).data ());
    else
    {
      // Greedy descent over the vertex graph towards p (the nearest neighbour of each vertex
      // reached, until none is nearer).
      double d = (mesh_.vertex (u) - p).squaredNorm ();
      for (int from = -1; from != u;)
      {
        from = u;
        for (int k = offsets[from]; k < offsets[from + 1]; ++k)
        {
          const double dk = (mesh_.vertex (neighbors[k]) - p).squaredNorm ();
          if (dk < d)
          {
            d = dk;
            u = neighbors[k];
          }
        }
      }
    }
    hints[i] = u;
    double best_distance = 0.0;
    closest.row (i) = closestAround (u, p, best_distance).transpose ();
    if (distances)
      (*distances)[i] = std::sqrt (best_distance);
  }
}

double
SurfaceProjection::meanDistance (const Vertices& points) const
{
  if (points.rows () == 0)
    return 0.0;
  Vertices closest;
  Eigen::VectorXd distances;
  project (points, closest, &distances);
  return distances.mean ();
}

}  // namespace kinematics
}  // namespace pcl
