#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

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

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
