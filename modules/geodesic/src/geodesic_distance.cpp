#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/geodesic_distance.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace kinematics {
namespace {

/** Arrival time at c across the triangle (a, b, c), given final times at a and b: the
  * first-order fast-marching update (Kimmel & Sethian 1998). A planar front T(x) = T_c + d.(x - c),
  * |d| = 1, through (a, T_a) and (b, T_b) gives a quadratic in T_c; the front is accepted only
  * when it enters the triangle through edge ab (d points from inside the angle at c), otherwise
  * the two edge paths are used, as Dijkstra would.
  */
double
triangleArrival (const Eigen::Vector3d& pa, double ta, const Eigen::Vector3d& pb, double tb,
                 const Eigen::Vector3d& pc)
{
  const Eigen::Vector3d ea = pa - pc;
  const Eigen::Vector3d eb = pb - pc;
  const double via_edges = std::min (ta + ea.norm (), tb + eb.norm ());
  // Q = (P^T P)^-1 for P = [ea eb]; the front's direction is d = P Q (t - T_c 1).
  const double g11 = ea.dot (ea), g12 = ea.dot (eb), g22 = eb.dot (eb);
  const double det = g11 * g22 - g12 * g12;
  if (det <= 1e-12 * g11 * g22)
    return via_edges;  // degenerate triangle
  const Eigen::Matrix2d q = (Eigen::Matrix2d () << g22, -g12, -g12, g11).finished () / det;
  const Eigen::Vector2d t (ta, tb);
  const Eigen::Vector2d ones (1.0, 1.0);
  // |d|^2 = 1  <=>  (1'Q1) T^2 - 2 (1'Qt) T + t'Qt - 1 = 0; the larger root is the arrival.
  const double qa = ones.dot (q * ones);
  const double qb = ones.dot (q * t);
  const double qc = t.dot (q * t) - 1.0;
  const double discriminant = qb * qb - qa * qc;
  if (discriminant < 0.0)
    return via_edges;
  const double arrival = (qb + std::sqrt (discriminant)) / qa;
  if (arrival < std::max (ta, tb))
    return via_edges;
  // Causality: -d must be a non-negative combination of ea and eb.
  const Eigen::Vector2d coefficients = q * (t - arrival * ones);
  if (coefficients[0] > 0.0 || coefficients[1] > 0.0)
    return via_edges;
  return std::min (arrival, via_edges);
}

}  // namespace

GeodesicDistance::GeodesicDistance (const TriangleMesh& mesh, GeodesicMethod method)
  : method_ (method)
{
  setInputMesh (mesh);
}

void
GeodesicDistance::setInputMesh (const TriangleMesh& mesh)
{
  mesh_ = mesh;
  const MeshTopology& topology = mesh_.topology ();
  const auto& neighbor_edges = topology.neighborEdges ();
  arcs_.resize (neighbor_edges.size ());
  for (std::size_t i = 0; i < neighbor_edges.size (); ++i)
    arcs_[i] = {topology.neighbors ()[i], mesh_.edgeLengths ()[neighbor_edges[i]]};
  buildFaceIncidence ();
  slot_.assign (mesh_.vertexCount (), kNotQueued);
  heap_.reserve (mesh_.vertexCount ());
}

void
GeodesicDistance::buildFaceIncidence ()
{
  const MeshTopology& topology = mesh_.topology ();
  const Faces& faces = topology.faces ();
  face_offsets_.assign (mesh_.vertexCount () + 1, 0);
  for (int f : topology.validFaces ())
    for (int c = 0; c < 3; ++c)
      ++face_offsets_[faces (f, c) + 1];
  for (int v = 0; v < mesh_.vertexCount (); ++v)
    face_offsets_[v + 1] += face_offsets_[v];
  incident_faces_.resize (face_offsets_.back ());
  std::vector<int> fill (face_offsets_.begin (), face_offsets_.end () - 1);
  for (int f : topology.validFaces ())
    for (int c = 0; c < 3; ++c)
      incident_faces_[fill[faces (f, c)]++] = f;
}

void
GeodesicDistance::compute (int source, Eigen::VectorXd& distances)
{
  run ({source}, kUnreachable, distances);
}

void
GeodesicDistance::compute (const std::vector<int>& sources, Eigen::VectorXd& distances)
{
  run (sources, kUnreachable, distances);
}

void
GeodesicDistance::computeWithin (const std::vector<int>& sources, double max_distance,
                                 Eigen::VectorXd& distances)
{
  run (sources, max_distance, distances);
}

void
GeodesicDistance::run (const std::vector<int>& sources, double max_distance, Eigen::VectorXd& distances)
{
  const int n = mesh_.vertexCount ();
  distances.setConstant (n, kUnreachable);
  std::fill (slot_.begin (), slot_.end (), kNotQueued);
  heap_.clear ();
  for (int s : sources)
  {
    if (s < 0 || s >= n)
      throw KinematicsException ("geodesic source vertex " + std::to_string (s) +
                                 " is out of range for " + std::to_string (n) + " vertices");
    push (s, 0.0, distances);
  }
  if (method_ == GeodesicMethod::FastMarching)
    for (int s : sources)
      seedSourceNeighbourhood (s, distances);
  while (!heap_.empty ())
  {
    const int v = popNearest (distances);
    if (distances[v] > max_distance)
      break;
    relaxEdges (v, distances);
    if (method_ == GeodesicMethod::FastMarching)
      relaxTriangles (v, distances);
  }
}

void
GeodesicDistance::push (int v, double distance, Eigen::VectorXd& distances)
{
  // Lowers v's tentative distance, inserting it in the heap if it is not queued yet.
  distances[v] = distance;
  if (slot_[v] == kNotQueued)
  {
    slot_[v] = static_cast<int> (heap_.size ());
    heap_.push_back (v);
  }
  siftUp (slot_[v], distances);
}

int
GeodesicDistance::popNearest (const Eigen::VectorXd& distances)
{
  const int nearest = heap_.front ();
  slot_[nearest] = kFrozen;
  const int last = heap_.back ();
  heap_.pop_back ();
  if (!heap_.empty ())
  {
    heap_.front () = last;
    slot_[last] = 0;
    siftDown (0, distances);
  }
  return nearest;
}

void
GeodesicDistance::siftUp (int index, const Eigen::VectorXd& distances)
{
  const int v = heap_[index];
  const double key = distances[v];
  while (index > 0)
  {
    const int parent = (index - 1) / 4;
    if (distances[heap_[parent]] <= key)
      break;
    heap_[index] = heap_[parent];
    slot_[heap_[index]] = index;
    index = parent;
  }
  heap_[index] = v;
  slot_[v] = index;
}

void
GeodesicDistance::siftDown (int index, const Eigen::VectorXd& distances)
{
  const int size = static_cast<int> (heap_.size ());
  const int v = heap_[index];
  const double key = distances[v];
  while (true)
  {
    const int first_child = 4 * index + 1;
    if (first_child >= size)
      break;
    int best = first_child;
    double best_key = distances[heap_[first_child]];
    for (int c = first_child + 1; c < std::min (first_child + 4, size); ++c)
      if (distances[heap_[c]] < best_key)
      {
        best_key = distances[heap_[c]];
        best = c;
      }
    if (best_key >= key)
      break;
    heap_[index] = heap_[best];
    slot_[heap_[index]] = index;
    index = best;
  }
  heap_[index] = v;
  slot_[v] = index;
}

void
GeodesicDistance::seedSourceNeighbourhood (int source, Eigen::VectorXd& distances)
{
  // A point source sends out a circular front, which the planar-front update of
  // triangleArrival() follows badly in the first rings. Within two rings the surface is
  // nearly flat, so the straight-line distance is the geodesic there to second order.
  const auto& offsets = mesh_.topology ().neighborOffsets ();
  const auto& neighbors = mesh_.topology ().neighbors ();
  const Eigen::RowVector3d origin = mesh_.vertices ().row (source);
  auto seed = [&] (int v) {
    const double euclidean = (mesh_.vertices ().row (v) - origin).norm ();
    if (!frozen (v) && euclidean < distances[v])
      push (v, euclidean, distances);
  };
  for (int i = offsets[source]; i < offsets[source + 1]; ++i)
  {
    const int ring1 = neighbors[i];
    seed (ring1);
    for (int j = offsets[ring1]; j < offsets[ring1 + 1]; ++j)
      seed (neighbors[j]);
  }
}

void
GeodesicDistance::relaxEdges (int v, Eigen::VectorXd& distances)
{
  const auto& offsets = mesh_.topology ().neighborOffsets ();
  const double dv = distances[v];
  for (int i = offsets[v]; i < offsets[v + 1]; ++i)
  {
    const int w = arcs_[i].to;
    const double candidate = dv + arcs_[i].length;
    if (candidate < distances[w] && !frozen (w))
      push (w, candidate, distances);
  }
}

void
GeodesicDistance::relaxTriangles (int v, Eigen::VectorXd& distances)
{
  // With v now final, every triangle (v, o, c) whose o is final too updates c across it.
  const Faces& faces = mesh_.faces ();
  const Vertices& points = mesh_.vertices ();
  for (int i = face_offsets_[v]; i < face_offsets_[v + 1]; ++i)
  {
    const int f = incident_faces_[i];
    const int corner = faces (f, 0) == v ? 0 : (faces (f, 1) == v ? 1 : 2);
    const int p = faces (f, (corner + 1) % 3);
    const int q = faces (f, (corner + 2) % 3);
    for (const auto& [other, target] : {std::pair<int, int>{p, q}, std::pair<int, int>{q, p}})
    {
      if (!frozen (other) || frozen (target))
        continue;
      const double candidate =
          triangleArrival (points.row (v).transpose (), distances[v], points.row (other).transpose (),
                           distances[other], points.row (target).transpose ());
      if (candidate < distances[target])
        push (target, candidate, distances);
    }
  }
}

}  // namespace kinematics
}  // namespace pcl
