#include "disjoint_sets.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/joint_tree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace pcl {
namespace kinematics {

using detail::DisjointSets;

double
lengthVariation (const JointTracks& tracks, int a, int b)
{
  std::vector<double> lengths;
  for (const auto& frame : tracks)
    if (frame[a] && frame[b])
      lengths.push_back ((*frame[a] - *frame[b]).norm ());
  if (lengths.size () < 2)
    return std::numeric_limits<double>::infinity ();
  const double mean = std::accumulate (lengths.begin (), lengths.end (), 0.0) / lengths.size ();
  if (mean <= 0.0)
    return std::numeric_limits<double>::infinity ();
  // Two passes: a rigid link's variation must come out as (nearly) zero, not as the rounding
  // error of E[l^2] - E[l]^2.
  double variance = 0.0;
  for (double length : lengths)
    variance += (length - mean) * (length - mean);
  return std::sqrt (variance / lengths.size ()) / mean;
}

std::vector<int>
spanningTreeByLengthVariation (int joint_count, const std::vector<std::pair<int, int>>& candidates,
                               const JointTracks& tracks, int root)
{
  if (root < 0 || root >= joint_count)
    throw KinematicsException ("root joint " + std::to_string (root) + " is out of range for " +
                               std::to_string (joint_count) + " joints");
  for (const auto& frame : tracks)
    if (static_cast<int> (frame.size ()) != joint_count)
      throw KinematicsException ("joint tracks have " + std::to_string (frame.size ()) + " joints per frame, expected " +
                                 std::to_string (joint_count));
  struct Weighted
  {
    double weight;
    int a, b;
  };
  std::vector<Weighted> edges;
  for (const auto& [a, b] : candidates)
  {
    if (a < 0 || b < 0 || a >= joint_count || b >= joint_count || a == b)
      throw KinematicsException ("candidate bone " + std::to_string (a) + "-" + std::to_string (b) + " is invalid");
    edges.push_back ({lengthVariation (tracks, a, b), a, b});
  }
  // Kruskal; ties broken by the joint indices so that the tree does not depend on input order.
  std::sort (edges.begin (), edges.end (), [] (const Weighted& x, const Weighted& y) {
    return std::tie (x.weight, x.a, x.b) < std::tie (y.weight, y.a, y.b);
  });
  DisjointSets sets (joint_count);
  std::vector<std::vector<int>> adjacent (joint_count);
  for (const Weighted& edge : edges)
    if (sets.unite (edge.a, edge.b))
    {
      adjacent[edge.a].push_back (edge.b);
      adjacent[edge.b].push_back (edge.a);
    }
  // Orient the tree away from the root.
  std::vector<int> parent (joint_count, -2);
  parent[root] = -1;
  std::vector<int> stack{root};
  while (!stack.empty ())
  {
    const int j = stack.back ();
    stack.pop_back ();
    for (int k : adjacent[j])
      if (parent[k] == -2)
      {
        parent[k] = j;
        stack.push_back (k);
      }
  }
  for (int j = 0; j < joint_count; ++j)
    if (parent[j] == -2)
      throw KinematicsException ("joint " + std::to_string (j) + " is not connected to the root by any candidate bone");
  return parent;
}

}  // namespace kinematics
}  // namespace pcl
