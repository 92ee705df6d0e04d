#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/mesh_topology.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>

namespace pcl {
namespace kinematics {
namespace {

std::uint64_t
edgeKey (int a, int b, int vertex_count)
{
  const auto lo = static_cast<std::uint64_t> (std::min (a, b));
  const auto hi = static_cast<std::uint64_t> (std::max (a, b));
  return lo * static_cast<std::uint64_t> (vertex_count) + hi;
}

}  // namespace

MeshTopology::MeshTopology (int vertex_count, Faces faces)
  : vertex_count_ (vertex_count), faces_ (std::move (faces))
{
  if (vertex_count_ < 0)
    throw KinematicsException ("negative vertex count");
  selectValidFaces ();
  buildEdgesAndAdjacency ();
  labelComponents ();
}

void
MeshTopology::selectValidFaces ()
{
  const int face_count = static_cast<int> (faces_.rows ());
  std::vector<std::array<int, 4>> sorted;  // three sorted indices and the face index
  sorted.reserve (face_count);
  for (int f = 0; f < face_count; ++f)
  {
    std::array<int, 4> key{faces_ (f, 0), faces_ (f, 1), faces_ (f, 2), f};
    for (int c = 0; c < 3; ++c)
      if (key[c] < 0 || key[c] >= vertex_count_)
        throw KinematicsException ("face " + std::to_string (f) + " uses vertex " +
                                   std::to_string (key[c]) + ", out of range for " +
                                   std::to_string (vertex_count_) + " vertices");
    std::sort (key.begin (), key.begin () + 3);
    if (key[0] == key[1] || key[1] == key[2])
      diagnostics_.degenerate_faces.push_back (f);
    else
      sorted.push_back (key);
  }
  std::sort (sorted.begin (), sorted.end ());
  std::vector<char> valid (face_count, 0);
  for (std::size_t i = 0; i < sorted.size (); ++i)
  {
    const bool repeats = i > 0 && std::equal (sorted[i].begin (), sorted[i].begin () + 3,
                                              sorted[i - 1].begin ());
    if (repeats)
      diagnostics_.duplicate_faces.push_back (sorted[i][3]);
    else
      valid[sorted[i][3]] = 1;
  }
  std::sort (diagnostics_.duplicate_faces.begin (), diagnostics_.duplicate_faces.end ());
  for (int f = 0; f < face_count; ++f)
    if (valid[f])
      valid_faces_.push_back (f);
}

void
MeshTopology::buildEdgesAndAdjacency ()
{
  std::vector<std::uint64_t> keys;
  keys.reserve (valid_faces_.size () * 3);
  for (int f : valid_faces_)
    for (int c = 0; c < 3; ++c)
      keys.push_back (edgeKey (faces_ (f, c), faces_ (f, (c + 1) % 3), vertex_count_));
  std::sort (keys.begin (), keys.end ());

  // Unique edges and how many faces share each one.
  std::vector<int> edge_face_count;
  std::vector<std::array<int, 2>> edge_list;
  for (std::size_t i = 0; i < keys.size ();)
  {
    std::size_t j = i;
    while (j < keys.size () && keys[j] == keys[i])
      ++j;
    const auto n = static_cast<std::uint64_t> (vertex_count_);
    edge_list.push_back ({static_cast<int> (keys[i] / n), static_cast<int> (keys[i] % n)});
    edge_face_count.push_back (static_cast<int> (j - i));
    i = j;
  }
  edges_.resize (static_cast<Eigen::Index> (edge_list.size ()), 2);
  for (std::size_t e = 0; e < edge_list.size (); ++e)
  {
    edges_ (e, 0) = edge_list[e][0];
    edges_ (e, 1) = edge_list[e][1];
  }
  diagnostics_.non_manifold_edges = static_cast<int> (
      std::count_if (edge_face_count.begin (), edge_face_count.end (), [] (int c) { return c > 2; }));

  // Compressed adjacency: neighbours of v in neighbors_[offsets[v], offsets[v+1]).
  neighbor_offsets_.assign (vertex_count_ + 1, 0);
  for (const auto& edge : edge_list)
  {
    ++neighbor_offsets_[edge[0] + 1];
    ++neighbor_offsets_[edge[1] + 1];
  }
  std::partial_sum (neighbor_offsets_.begin (), neighbor_offsets_.end (), neighbor_offsets_.begin ());
  neighbors_.resize (edge_list.size () * 2);
  neighbor_edges_.resize (edge_list.size () * 2);
  std::vector<int> fill (neighbor_offsets_.begin (), neighbor_offsets_.end () - 1);
  for (std::size_t e = 0; e < edge_list.size (); ++e)
  {
    const int a = edge_list[e][0];
    const int b = edge_list[e][1];
    neighbors_[fill[a]] = b;
    neighbor_edges_[fill[a]++] = static_cast<int> (e);
    neighbors_[fill[b]] = a;
    neighbor_edges_[fill[b]++] = static_cast<int> (e);
  }

  std::vector<char> referenced (vertex_count_, 0);
  for (int f : valid_faces_)
    for (int c = 0; c < 3; ++c)
      referenced[faces_ (f, c)] = 1;
  diagnostics_.unreferenced_vertices =
      static_cast<int> (std::count (referenced.begin (), referenced.end (), 0));

  traceBoundaryLoops (edge_face_count);
}

void
MeshTopology::labelComponents ()
{
  component_of_.assign (vertex_count_, -1);
  std::vector<int> stack;
  for (int seed = 0; seed < vertex_count_; ++seed)
  {
    if (component_of_[seed] >= 0)
      continue;
    const int label = component_count_++;
    component_sizes_.push_back (0);
    component_of_[seed] = label;
    stack.push_back (seed);
    while (!stack.empty ())
    {
      const int v = stack.back ();
      stack.pop_back ();
      ++component_sizes_[label];
      for (int i = neighbor_offsets_[v]; i < neighbor_offsets_[v + 1]; ++i)
        if (component_of_[neighbors_[i]] < 0)
        {
          component_of_[neighbors_[i]] = label;
          stack.push_back (neighbors_[i]);
        }
    }
  }
  computeComponentInvariants ();
}

void
MeshTopology::traceBoundaryLoops (const std::vector<int>& edge_face_count)
{
  // Walk the graph of edges used by exactly one face; undirected, so that inconsistently
  // oriented input still gives its loops.
  std::vector<char> used (edge_face_count.size (), 0);
  for (std::size_t start = 0; start < edge_face_count.size (); ++start)
  {
    if (edge_face_count[start] != 1 || used[start])
      continue;
    used[start] = 1;
    const int first = edges_ (start, 0);
    std::vector<int> loop{first};
    int current = edges_ (start, 1);
    while (current != first)
    {
      loop.push_back (current);
      int next_edge = -1;
      for (int i = neighbor_offsets_[current]; i < neighbor_offsets_[current + 1]; ++i)
      {
        const int e = neighbor_edges_[i];
        if (edge_face_count[e] == 1 && !used[e])
        {
          next_edge = e;
          break;
        }
      }
      if (next_edge < 0)
        break;  // an open chain at a non-manifold vertex: keep what was walked
      used[next_edge] = 1;
      current = edges_ (next_edge, 0) == current ? edges_ (next_edge, 1) : edges_ (next_edge, 0);
    }
    boundary_loops_.push_back (std::move (loop));
  }
}

void
MeshTopology::computeComponentInvariants ()
{
  component_euler_.assign (component_count_, 0);
  for (int v = 0; v < vertex_count_; ++v)
    ++component_euler_[component_of_[v]];
  for (Eigen::Index e = 0; e < edges_.rows (); ++e)
    --component_euler_[component_of_[edges_ (e, 0)]];
  for (int f : valid_faces_)
    ++component_euler_[component_of_[faces_ (f, 0)]];

  std::vector<int> loops_per_component (component_count_, 0);
  for (const auto& loop : boundary_loops_)
    ++loops_per_component[component_of_[loop.front ()]];
  component_genus_.resize (component_count_);
  for (int c = 0; c < component_count_; ++c)
    component_genus_[c] = std::max (0, (2 - component_euler_[c] - loops_per_component[c]) / 2);
}

int
MeshTopology::eulerCharacteristic () const
{
  return vertex_count_ - static_cast<int> (edges_.rows ()) + static_cast<int> (valid_faces_.size ());
}

}  // namespace kinematics
}  // namespace pcl
