#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <utility>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief A sphere of \a radius centred at the origin: an icosahedron subdivided
  * \a subdivisions times and projected onto the sphere (10 * 4^s + 2 vertices).
  */
TriangleMesh
makeIcosphere (double radius, int subdivisions);

/** \brief A torus around the z axis with tube centre radius \a major and tube radius \a minor,
  * \a major_segments x \a minor_segments vertices (genus 1).
  */
TriangleMesh
makeTorus (double major, double minor, int major_segments, int minor_segments);

/** \brief An open cylinder (no caps) of \a radius along z from 0 to \a height, with
  * \a segments vertices around and \a rings + 1 rows of vertices (two boundary loops).
  */
TriangleMesh
makeOpenCylinder (double radius, double height, int segments, int rings);

/** \brief \a mesh with every vertex moved along its normal by \a sigma times a draw of
  * \a standard_normal (a callable returning standard normal values, called once per vertex in
  * vertex order): the depth noise of a capture rig, whose displacement has standard deviation
  * and RMS \a sigma.
  */
template <typename StandardNormal>
TriangleMesh
withNormalNoise (const TriangleMesh& mesh, double sigma, StandardNormal&& standard_normal)
{
  Vertices vertices = mesh.vertices ();
  const Vertices& normals = mesh.vertexNormals ();
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
    vertices.row (v) += sigma * standard_normal () * normals.row (v);
  return mesh.withVertices (std::move (vertices));
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
