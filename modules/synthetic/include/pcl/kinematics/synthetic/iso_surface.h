#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief Scalar samples on a regular cubic grid: value (i, j, k) sits at
  * origin + spacing * (i, j, k), with i varying fastest (the layout of vtkImageData).
  */
struct ScalarGrid
{
  /** \brief Position of sample (0, 0, 0). */
  Eigen::Vector3d origin = Eigen::Vector3d::Zero ();
  /** \brief Distance between neighbouring samples along every axis. */
  double spacing = 1.0;
  /** \brief Number of samples along x, y and z. */
  Eigen::Vector3i dims = Eigen::Vector3i::Zero ();
  /** \brief dims.prod () values, x fastest, then y, then z. */
  std::vector<float> values;

  /** \brief Index of sample (i, j, k) in values. */
  std::size_t
  index (int i, int j, int k) const
  {
    return static_cast<std::size_t> (i) +
           static_cast<std::size_t> (dims.x ()) *
               (static_cast<std::size_t> (j) + static_cast<std::size_t> (dims.y ()) * static_cast<std::size_t> (k));
  }

  /** \brief Position of sample (i, j, k). */
  Eigen::Vector3d
  point (int i, int j, int k) const
  {
    return origin + spacing * Eigen::Vector3d (i, j, k);
  }

  /** \brief Number of samples. */
  std::size_t
  size () const
  {
    return static_cast<std::size_t> (dims.x ()) * static_cast<std::size_t> (dims.y ()) *
           static_cast<std::size_t> (dims.z ());
  }
};

/** \brief A grid of \a spacing on the lattice of integer multiples of \a spacing that covers
  * \a box with \a margin_cells extra samples on every side, every value set to \a fill.
  * Grids made with the same spacing share sample positions wherever they overlap.
  */
ScalarGrid
makeLatticeGrid (const Eigen::AlignedBox3d& box, double spacing, int margin_cells, float fill);

/** \brief The iso-surface {value = iso} of \a grid as a closed triangle mesh, extracted with
  * VTK's flying edges and cleaned (coincident points merged, degenerate cells dropped).
  *
  * Samples within 1% of a cell of the iso-value are moved off it first, so that no vertex lands
  * exactly on a sample and no triangle degenerates. Triangles are oriented so that their
  * normals point towards larger values (outwards for a signed distance, negative inside).
  * \throws KinematicsException when the grid is smaller than 2 x 2 x 2 or its values do not
  * match its size.
  */
TriangleMesh
extractIsoSurface (const ScalarGrid& grid, double iso = 0.0);

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
