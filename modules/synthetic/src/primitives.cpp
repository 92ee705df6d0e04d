#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace {

TriangleMesh
meshFromLists (const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3i>& triangles)
{
  Vertices vertices (static_cast<Eigen::Index> (points.size ()), 3);
  for (std::size_t i = 0; i < points.size (); ++i)
    vertices.row (i) = points[i].transpose ();
  Faces faces (static_cast<Eigen::Index> (triangles.size ()), 3);
  for (std::size_t i = 0; i < triangles.size (); ++i)
    faces.row (i) = triangles[i].transpose ();
  return TriangleMesh (std::move (vertices), std::move (faces));
}

}  // namespace

TriangleMesh
makeIcosphere (double radius, int subdivisions)
{
  if (radius <= 0.0 || subdivisions < 0)
    throw KinematicsException ("makeIcosphere needs a positive radius and subdivisions >= 0");
  const double t = (1.0 + std::sqrt (5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = {
      {-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
      {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> triangles = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& p : points)
    p.normalize ();
  for (int s = 0; s < subdivisions; ++s)
  {
    std::map<std::uint64_t, int> midpoint_of;
    auto midpoint = [&] (int a, int b) {
      const std::uint64_t key = (static_cast<std::uint64_t> (std::min (a, b)) << 32) |
                                static_cast<std::uint64_t> (std::max (a, b));
      auto it = midpoint_of.find (key);
      if (it != midpoint_of.end ())
        return it->second;
      points.push_back ((points[a] + points[b]).normalized ());
      const int index = static_cast<int> (points.size ()) - 1;
      midpoint_of.emplace (key, index);
      return index;
    };
    std::vector<Eigen::Vector3i> finer;
    finer.reserve (triangles.size () * 4);
    for (const auto& tri : triangles)
    {
      const int ab = midpoint (tri[0], tri[1]);
      const int bc = midpoint (tri[1], tri[2]);
      const int ca = midpoint (tri[2], tri[0]);
      finer.emplace_back (tri[0], ab, ca);
      finer.emplace_back (tri[1], bc, ab);
      finer.emplace_back (tri[2], ca, bc);
      finer.emplace_back (ab, bc, ca);
    }
    triangles.swap (finer);
  }
  for (auto& p : points)
    p *= radius;
  return meshFromLists (points, triangles);
}

TriangleMesh
makeTorus (double major, double minor, int major_segments, int minor_segments)
{
  if (major <= minor || minor <= 0.0 || major_segments < 3 || minor_segments < 3)
    throw KinematicsException ("makeTorus needs major > minor > 0 and at least 3 segments each way");
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
  const auto index = [&] (int i, int j) {
    return (i % major_segments) * minor_segments + (j % minor_segments);
  };
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j)
    {
      const double u = 2.0 * M_PI * i / major_segments;
      const double v = 2.0 * M_PI * j / minor_segments;
      points.emplace_back ((major + minor * std::cos (v)) * std::cos (u),
                           (major + minor * std::cos (v)) * std::sin (u), minor * std::sin (v));
      triangles.emplace_back (index (i, j), index (i + 1, j), index (i + 1, j + 1));
      triangles.emplace_back (index (i, j), index (i + 1, j + 1), index (i, j + 1));
    }
  return meshFromLists (points, triangles);
}

TriangleMesh
makeOpenCylinder (double radius, double height, int segments, int rings)
{
  if (radius <= 0.0 || height <= 0.0 || segments < 3 || rings < 1)
    throw KinematicsException ("makeOpenCylinder needs positive sizes, 3+ segments and 1+ rings");
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s)
    {
      const double angle = 2.0 * M_PI * s / segments;
      points.emplace_back (radius * std::cos (angle), radius * std::sin (angle), height * r / rings);
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s)
    {
      const int a = r * segments + s;
      const int b = r * segments + (s + 1) % segments;
      triangles.emplace_back (a, b, b + segments);
      triangles.emplace_back (a, b + segments, a + segments);
    }
  return meshFromLists (points, triangles);
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
