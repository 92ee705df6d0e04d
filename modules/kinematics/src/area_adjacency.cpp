#include "area_adjacency.h"

namespace pcl {
namespace kinematics {
namespace detail {

std::set<std::pair<int, int>>
adjacentAreas (const TriangleMesh& reference, const std::vector<SurfaceArea>& areas)
{
  std::vector<std::vector<int>> areas_of_vertex (static_cast<std::size_t> (reference.vertexCount ()));
  for (const SurfaceArea& area : areas)
    for (int v : area.vertices)
      areas_of_vertex[v].push_back (area.label);
  std::set<std::pair<int, int>> pairs;
  auto link = [&] (int a, int b) {
    if (a != b)
      pairs.emplace (std::min (a, b), std::max (a, b));
  };
  for (const auto& here : areas_of_vertex)
    for (int a : here)
      for (int b : here)
        link (a, b);
  const Edges& edges = reference.topology ().edges ();
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
    for (int a : areas_of_vertex[edges (e, 0)])
      for (int b : areas_of_vertex[edges (e, 1)])
        link (a, b);
  return pairs;
}

}  // namespace detail
}  // namespace kinematics
}  // namespace pcl
