#pragma once

// Internal to the kinematics module: union-find over small index sets (Kruskal's tree, joints
// and rigid parts made of touching areas).

#include <numeric>
#include <vector>

namespace pcl {
namespace kinematics {
namespace detail {

class DisjointSets
{
public:
  explicit DisjointSets (int count) : parent_ (static_cast<std::size_t> (count))
  {
    std::iota (parent_.begin (), parent_.end (), 0);
  }

  int
  find (int x)
  {
    while (parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }

  /** Joins the sets of a and b; false when they were one set already. */
  bool
  unite (int a, int b)
  {
    a = find (a);
    b = find (b);
    if (a == b)
      return false;
    parent_[b] = a;
    return true;
  }

private:
  std::vector<int> parent_;
};

}  // namespace detail
}  // namespace kinematics
}  // namespace pcl
