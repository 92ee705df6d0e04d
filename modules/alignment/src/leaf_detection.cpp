#include <pcl/kinematics/alignment/leaf_detection.h>
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/geodesic/mu_function.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace pcl {
namespace kinematics {

void
LeafDetector::setRadius (double fraction)
{
  if (!std::isfinite (fraction) || fraction < 0.0)
    throw KinematicsException ("LeafDetector: the radius must be a finite fraction >= 0");
  radius_ = fraction;
}

void
LeafDetector::setMinimumProminence (double prominence)
{
  if (!std::isfinite (prominence) || prominence < 0.0)
    throw KinematicsException ("LeafDetector: the minimum prominence must be finite and >= 0");
  minimum_prominence_ = prominence;
}

namespace {

/** Union-find over vertices; each root remembers the highest vertex of its set (its peak). */
struct PeakSets
{
  explicit PeakSets (int n) : parent (static_cast<std::size_t> (n), -1), peak (static_cast<std::size_t> (n), -1) {}

  int
  find (int v)
  {
    while (parent[v] != v)
    {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  }

  std::vector<int> parent;
  std::vector<int> peak;
};

}  // namespace

std::vector<LeafCandidate>
muMaxima (const TriangleMesh& mesh, const Eigen::VectorXd& normalized_mu)
{
  const int n = mesh.vertexCount ();
  // Higher mu first; equal values by index, so that a plateau has one maximum.
  std::vector<int> order (static_cast<std::size_t> (n));
  std::iota (order.begin (), order.end (), 0);
  std::sort (order.begin (), order.end (), [&] (int a, int b) {
    return normalized_mu[a] > normalized_mu[b] || (normalized_mu[a] == normalized_mu[b] && a < b);
  });

  const MeshTopology& topology = mesh.topology ();
  const std::vector<int>& offsets = topology.neighborOffsets ();
  const std::vector<int>& neighbors = topology.neighbors ();
  PeakSets sets (n);
  std::vector<double> prominence (static_cast<std::size_t> (n), -1.0);
  std::vector<double> lowest (static_cast<std::size_t> (topology.componentCount ()),
                              std::numeric_limits<double>::infinity ());
  for (const int v : order)
  {
    sets.parent[v] = v;
    sets.peak[v] = v;
    lowest[topology.componentOf ()[v]] = normalized_mu[v];
    for (int k = offsets[v]; k < offsets[v + 1]; ++k)
    {
      const int u = neighbors[k];
      if (sets.parent[u] < 0)
        continue;  // not swept yet: lower
      const int a = sets.find (u);
      const int b = sets.find (v);
      if (a == b)
        continue;
      // The set with the lower peak dies here; its peak's prominence is its drop to v.
      const bool a_higher = normalized_mu[sets.peak[a]] > normalized_mu[sets.peak[b]] ||
                            (normalized_mu[sets.peak[a]] == normalized_mu[sets.peak[b]] && sets.peak[a] < sets.peak[b]);
      const int survivor = a_higher ? a : b;
      const int dying = a_higher ? b : a;
      if (sets.peak[dying] != v)
        prominence[sets.peak[dying]] = normalized_mu[sets.peak[dying]] - normalized_mu[v];
      else
        prominence[v] = -1.0;  // v joined a higher set: it is not a maximum
      sets.parent[dying] = survivor;
    }
  }

  std::vector<LeafCandidate> maxima;
  for (int v = 0; v < n; ++v)
  {
    const bool peak = sets.find (v) == v || prominence[v] >= 0.0;
    if (!peak || sets.peak[sets.find (v)] < 0)
      continue;
    double p = prominence[v];
    if (sets.find (v) == v)  // the highest maximum of its component never dies
      p = normalized_mu[v] - lowest[topology.componentOf ()[v]];
    if (p < 0.0)
      continue;
    maxima.push_back ({v, normalized_mu[v], p});
  }
  std::sort (maxima.begin (), maxima.end (), [] (const LeafCandidate& a, const LeafCandidate& b) {
    return a.mu > b.mu || (a.mu == b.mu && a.vertex < b.vertex);
  });
  return maxima;
}

void
LeafDetector::detect (const TriangleMesh& mesh, const Eigen::VectorXd& mu, std::vector<LeafCandidate>& leaves) const
{
  leaves.clear ();
  if (mesh.empty ())
    throw KinematicsException ("LeafDetector: the mesh is empty");
  if (mu.size () != mesh.vertexCount ())
    throw KinematicsException ("LeafDetector: mu has " + std::to_string (mu.size ()) + " values for " +
                               std::to_string (mesh.vertexCount ()) + " vertices");
  if (!mu.allFinite ())
    throw KinematicsException ("LeafDetector: mu has a value that is not finite");

  const Eigen::VectorXd normalized = normalizeMu (mesh, mu);
  std::vector<LeafCandidate> maxima = muMaxima (mesh, normalized);

  const MeshTopology& topology = mesh.topology ();
  std::vector<double> component_area (static_cast<std::size_t> (topology.componentCount ()), 0.0);
  for (int v = 0; v < mesh.vertexCount (); ++v)
    component_area[topology.componentOf ()[v]] += mesh.vertexAreas ()[v];

  GeodesicDistance geodesic (mesh, GeodesicMethod::Dijkstra);
  Eigen::VectorXd distances;
  for (const LeafCandidate& candidate : maxima)
  {
    if (candidate.prominence < minimum_prominence_)
      continue;
    const double radius = radius_ * std::sqrt (component_area[topology.componentOf ()[candidate.vertex]]);
    bool dominates = true;
    if (radius > 0.0)
    {
      geodesic.computeWithin ({candidate.vertex}, radius, distances);
      for (int v = 0; v < mesh.vertexCount () && dominates; ++v)
        if (distances[v] < radius && normalized[v] > candidate.mu)
          dominates = false;
    }
    if (!dominates)
      continue;
    LeafCandidate leaf = candidate;
    leaf.normal = mesh.vertexNormals ().row (candidate.vertex).transpose ();
    if (radius > 0.0)
    {
      // The ball's distances are final, so its centroid is complete.
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
      double area = 0.0;
      for (int v = 0; v < mesh.vertexCount (); ++v)
        if (distances[v] < radius)
        {
          centroid += mesh.vertexAreas ()[v] * mesh.vertex (v);
          area += mesh.vertexAreas ()[v];
        }
      const Eigen::Vector3d outward = mesh.vertex (candidate.vertex) - centroid / std::max (area, 1e-300);
      if (area > 0.0 && outward.norm () > 0.0)
        leaf.normal = outward.normalized ();
    }
    leaves.push_back (leaf);
  }
}

namespace {

/** Index of the point of \a points nearest to \a p among those not \a excluded, -1 if none. */
int
nearestFree (const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& excluded)
{
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity ();
  for (std::size_t k = 0; k < points.size (); ++k)
  {
    const double d = (points[k] - p).squaredNorm ();
    if (!excluded[k] && d < best_distance)
    {
      best_distance = d;
      best = static_cast<int> (k);
    }
  }
  return best;
}

/** Eq. (3), repeated: pairs each tip with the candidate that is its nearest while it is the
  * candidate's nearest tip, with normals that agree; then pairs what is left the same way,
  * until a round finds no pair. The first round is the paper's. The later ones keep a tip that
  * moves farther in one frame than the distance to another tip's next position (a hand
  * leaving the head): its nearest candidate is that other tip's, which the first round gives
  * to the other tip, and its own is left over. Returns the candidate of each tip, or -1.
  */
std::vector<int>
matchTipsMutually (const std::vector<Eigen::Vector3d>& tips, const std::vector<Eigen::Vector3d>& tip_normals,
                   const std::vector<Eigen::Vector3d>& candidates,
                   const std::vector<Eigen::Vector3d>& candidate_normals)
{
  std::vector<int> match (tips.size (), -1);
  std::vector<bool> tip_done (tips.size (), false);
  std::vector<bool> taken (candidates.size (), false);
  for (bool paired = true; paired;)
  {
    // One round's pairs are found before any is taken, so that the round is symmetric.
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t a = 0; a < tips.size (); ++a)
    {
      if (tip_done[a])
        continue;
      const int m = nearestFree (tips[a], candidates, taken);
      if (m >= 0 && nearestFree (candidates[m], tips, tip_done) == static_cast<int> (a) &&
          tip_normals[a].dot (candidate_normals[m]) > 0.0)
        pairs.emplace_back (static_cast<int> (a), m);
    }
    for (const auto& [a, m] : pairs)
    {
      match[a] = m;
      tip_done[a] = true;
      taken[m] = true;
    }
    paired = !pairs.empty ();
  }
  return match;
}

}  // namespace

// Eq. (3): mutual nearest leaves of consecutive frames with agreeing normals.
std::vector<LeafTrack>
trackLeaves (const std::vector<const TriangleMesh*>& frames, const std::vector<std::vector<int>>& leaves,
             const std::vector<std::vector<Eigen::Vector3d>>& normals, int max_bridged)
{
  if (max_bridged < 0)
    throw KinematicsException ("trackLeaves: the longest bridge cannot be negative, not " +
                               std::to_string (max_bridged) + " frames");
  if (frames.size () != leaves.size ())
    throw KinematicsException ("trackLeaves: " + std::to_string (frames.size ()) + " frames but " +
                               std::to_string (leaves.size ()) + " leaf sets");
  if (!normals.empty ())
  {
    if (normals.size () != leaves.size ())
      throw KinematicsException ("trackLeaves: the normals are given for " + std::to_string (normals.size ()) +
                                 " frames, the leaves for " + std::to_string (leaves.size ()));
    for (std::size_t t = 0; t < leaves.size (); ++t)
      if (normals[t].size () != leaves[t].size ())
        throw KinematicsException ("trackLeaves: the number of normals and leaves differ", {}, static_cast<int> (t));
  }
  const auto normalOf = [&] (std::size_t t, std::size_t k) -> Eigen::Vector3d {
    return normals.empty () ? Eigen::Vector3d (frames[t]->vertexNormals ().row (leaves[t][k]).transpose ())
                            : normals[t][k];
  };
  for (std::size_t t = 0; t < frames.size (); ++t)
    for (const int v : leaves[t])
      if (v < 0 || v >= frames[t]->vertexCount ())
        throw KinematicsException ("trackLeaves: leaf vertex " + std::to_string (v) + " is out of range", {},
                                   static_cast<int> (t));

  std::vector<LeafTrack> tracks;
  if (frames.empty ())
    return tracks;
  std::vector<Eigen::Vector3d> track_normals;
  for (std::size_t k = 0; k < leaves[0].size (); ++k)
  {
    tracks.push_back ({{leaves[0][k]}, -1, {}});
    track_normals.push_back (normalOf (0, k));
  }

  std::vector<int> bridge_length (tracks.size (), 0);  // frames bridged in a row, per track
  // Per track, its tip's motion over the last frame both ends of which were matched.
  std::vector<Eigen::Vector3d> velocity (tracks.size (), Eigen::Vector3d::Zero ());
  for (std::size_t t = 0; t + 1 < frames.size (); ++t)
  {
    const TriangleMesh& now = *frames[t];
    const TriangleMesh& next = *frames[t + 1];
    // L(t): the leaves still tracked at t, and L(t+1): the candidates of the next frame.
    std::vector<int> alive;
    std::vector<Eigen::Vector3d> tips;
    std::vector<Eigen::Vector3d> tip_normals;
    for (std::size_t k = 0; k < tracks.size (); ++k)
      if (tracks[k].lost_at < 0)
      {
        alive.push_back (static_cast<int> (k));
        tips.push_back (now.vertex (tracks[k].vertices.back ()));
        tip_normals.push_back (track_normals[k]);
      }
    std::vector<Eigen::Vector3d> candidates;
    std::vector<Eigen::Vector3d> candidate_normals;
    for (std::size_t k = 0; k < leaves[t + 1].size (); ++k)
    {
      candidates.push_back (next.vertex (leaves[t + 1][k]));
      candidate_normals.push_back (normalOf (t + 1, k));
    }
    const std::vector<int> matches = matchTipsMutually (tips, tip_normals, candidates, candidate_normals);
    for (std::size_t a = 0; a < alive.size (); ++a)
    {
      LeafTrack& track = tracks[alive[a]];
      const int m = matches[a];
      if (m >= 0)
      {
        track.vertices.push_back (leaves[t + 1][m]);
        track_normals[alive[a]] = candidate_normals[m];
        if (bridge_length[alive[a]] == 0)
          velocity[alive[a]] = candidates[m] - tips[a];
        bridge_length[alive[a]] = 0;
      }
      else if (bridge_length[alive[a]] < max_bridged)
      {
        // Where the tip would be had it kept its last velocity (a fast foot would otherwise
        // leave the nearest vertex behind on its side).
        ++bridge_length[alive[a]];
        const Eigen::Vector3d predicted = tips[a] + velocity[alive[a]];
        Eigen::Index closest = 0;
        (next.vertices ().rowwise () - predicted.transpose ()).rowwise ().squaredNorm ().minCoeff (&closest);
        track.vertices.push_back (static_cast<int> (closest));
        track.bridged.push_back (static_cast<int> (t + 1));
      }
      else
        track.lost_at = static_cast<int> (t + 1);
    }
  }
  return tracks;
}

}  // namespace kinematics
}  // namespace pcl
