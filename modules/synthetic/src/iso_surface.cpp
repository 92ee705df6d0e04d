#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/iso_surface.h>

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

ScalarGrid
makeLatticeGrid (const Eigen::AlignedBox3d& box, double spacing, int margin_cells, float fill)
{
  if (!(spacing > 0.0) || box.isEmpty () || margin_cells < 0)
    throw KinematicsException ("makeLatticeGrid needs a non-empty box, a positive spacing and a margin >= 0");
  ScalarGrid grid;
  grid.spacing = spacing;
  Eigen::Vector3i first, last;
  for (int c = 0; c < 3; ++c)
  {
    first[c] = static_cast<int> (std::floor (box.min ()[c] / spacing)) - margin_cells;
    last[c] = static_cast<int> (std::ceil (box.max ()[c] / spacing)) + margin_cells;
  }
  grid.origin = spacing * first.cast<double> ();
  grid.dims = (last - first).array () + 1;
  grid.values.assign (grid.size (), fill);
  return grid;
}

TriangleMesh
extractIsoSurface (const ScalarGrid& grid, double iso)
{
  if ((grid.dims.array () < 2).any ())
    throw KinematicsException ("extractIsoSurface needs a grid of at least 2 x 2 x 2 samples");
  if (grid.values.size () != grid.size ())
    throw KinematicsException ("extractIsoSurface: the grid has " + std::to_string (grid.values.size ()) +
                               " values for " + std::to_string (grid.size ()) + " samples");

  vtkNew<vtkImageData> image;
  image->SetDimensions (grid.dims.x (), grid.dims.y (), grid.dims.z ());
  image->SetOrigin (grid.origin.x (), grid.origin.y (), grid.origin.z ());
  image->SetSpacing (grid.spacing, grid.spacing, grid.spacing);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents (1);
  scalars->SetNumberOfTuples (static_cast<vtkIdType> (grid.size ()));
  // A sample exactly at the iso-value puts vertices of several edges on one point and makes
  // degenerate triangles; nudging it by 1% of a cell keeps every vertex off the samples.
  const float nudge = static_cast<float> (0.01 * grid.spacing);
  const auto fiso = static_cast<float> (iso);
  for (std::size_t i = 0; i < grid.size (); ++i)
  {
    float value = grid.values[i] - fiso;
    if (std::fabs (value) < nudge)
      value = value < 0.0f ? -nudge : nudge;
    scalars->SetValue (static_cast<vtkIdType> (i), value);
  }
  image->GetPointData ()->SetScalars (scalars);

  vtkNew<vtkFlyingEdges3D> flying_edges;
  flying_edges->SetInputData (image);
  flying_edges->SetValue (0, 0.0);
  flying_edges->ComputeNormalsOff ();
  flying_edges->ComputeGradientsOff ();
  flying_edges->ComputeScalarsOff ();
  flying_edges->InterpolateAttributesOff ();

  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection (flying_edges->GetOutputPort ());
  clean->PointMergingOn ();
  clean->SetTolerance (0.0);
  clean->ConvertPolysToLinesOff ();
  clean->ConvertLinesToPointsOff ();
  clean->ConvertStripsToPolysOff ();
  clean->Update ();
  vtkPolyData* surface = clean->GetOutput ();

  const vtkIdType point_count = surface->GetNumberOfPoints ();
  Vertices vertices (point_count, 3);
  for (vtkIdType p = 0; p < point_count; ++p)
  {
    double xyz[3];
    surface->GetPoint (p, xyz);
    vertices.row (p) << xyz[0], xyz[1], xyz[2];
  }
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve (static_cast<std::size_t> (surface->GetNumberOfPolys ()));
  vtkCellArray* polys = surface->GetPolys ();
  vtkNew<vtkIdList> cell;
  polys->InitTraversal ();
  while (polys->GetNextCell (cell))
  {
    if (cell->GetNumberOfIds () != 3)
      continue;
    const Eigen::Vector3i tri (static_cast<int> (cell->GetId (0)), static_cast<int> (cell->GetId (1)),
                               static_cast<int> (cell->GetId (2)));
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      continue;  // collapsed by point merging: no area, not part of the surface
    triangles.push_back (tri);
  }

  // Orient outwards: the enclosed volume (divergence theorem) must be positive when values
  // grow outwards (a signed distance); flying edges' own orientation is not documented.
  double volume = 0.0;
  for (const Eigen::Vector3i& tri : triangles)
    volume += vertices.row (tri[0]).dot (vertices.row (tri[1]).cross (vertices.row (tri[2])));
  const bool flip = volume < 0.0;
  Faces faces (static_cast<Eigen::Index> (triangles.size ()), 3);
  for (std::size_t f = 0; f < triangles.size (); ++f)
  {
    const Eigen::Vector3i& tri = triangles[f];
    if (flip)
      faces.row (static_cast<Eigen::Index> (f)) << tri[0], tri[2], tri[1];
    else
      faces.row (static_cast<Eigen::Index> (f)) << tri[0], tri[1], tri[2];
  }
  return TriangleMesh (std::move (vertices), std::move (faces));
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
