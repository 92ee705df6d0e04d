#pragma once

// Meshes to render and PNG files read back, shared by the visualization tests.

#include <pcl/kinematics/common/triangle_mesh.h>
#include <pcl/kinematics/visualization/scene_renderer.h>

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace test {

/** \brief A UV sphere of \a radius at \a centre, poles on the y axis. */
inline TriangleMesh
makeSphere (const Eigen::Vector3d& centre, double radius, int rings = 24, int segments = 32)
{
  const double pi = 3.14159265358979323846;
  Vertices vertices ((rings - 1) * segments + 2, 3);
  int v = 0;
  vertices.row (v++) = (centre + Eigen::Vector3d (0, radius, 0)).transpose ();
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s)
    {
      const double theta = pi * r / rings;
      const double phi = 2.0 * pi * s / segments;
      vertices.row (v++) = (centre + radius * Eigen::Vector3d (std::sin (theta) * std::cos (phi),
                                                                std::cos (theta),
                                                                std::sin (theta) * std::sin (phi)))
                               .transpose ();
    }
  const int south = v;
  vertices.row (v++) = (centre - Eigen::Vector3d (0, radius, 0)).transpose ();
  auto ring_vertex = [segments] (int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  std::vector<std::array<int, 3>> faces;
  for (int s = 0; s < segments; ++s)
    faces.push_back ({0, ring_vertex (1, s + 1), ring_vertex (1, s)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s)
    {
      faces.push_back ({ring_vertex (r, s), ring_vertex (r, s + 1), ring_vertex (r + 1, s)});
      faces.push_back ({ring_vertex (r, s + 1), ring_vertex (r + 1, s + 1), ring_vertex (r + 1, s)});
    }
  for (int s = 0; s < segments; ++s)
    faces.push_back ({south, ring_vertex (rings - 1, s), ring_vertex (rings - 1, s + 1)});
  Faces face_array (static_cast<int> (faces.size ()), 3);
  for (std::size_t f = 0; f < faces.size (); ++f)
    for (int c = 0; c < 3; ++c)
      face_array (static_cast<int> (f), c) = faces[f][static_cast<std::size_t> (c)];
  return TriangleMesh (std::move (vertices), std::move (face_array));
}

/** \brief Two meshes as one: the vertices of \a b follow those of \a a. */
inline TriangleMesh
concatenate (const TriangleMesh& a, const TriangleMesh& b)
{
  Vertices vertices (a.vertexCount () + b.vertexCount (), 3);
  vertices << a.vertices (), b.vertices ();
  Faces faces (a.faceCount () + b.faceCount (), 3);
  faces << a.faces (), (b.faces ().array () + a.vertexCount ()).matrix ();
  return TriangleMesh (std::move (vertices), std::move (faces));
}

/** \brief An RGB picture read back from a PNG file; pixel (0, 0) is the top-left one. */
struct Picture
{
  int width = 0;
  int height = 0;
  int components = 0;
  std::vector<std::uint8_t> data;

  std::array<int, 3>
  at (int x, int y) const
  {
    const std::size_t i = (static_cast<std::size_t> (y) * width + x) * components;
    return {data[i], data[i + 1], data[i + 2]};
  }

  std::array<int, 3>
  centre () const { return at (width / 2, height / 2); }
};

/** \brief Reads \a path with VTK's PNG reader (independent of the writer's settings). */
inline Picture
readPng (const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  Picture picture;
  if (!reader->CanReadFile (path.c_str ()))
    return picture;
  reader->SetFileName (path.c_str ());
  reader->Update ();
  vtkImageData* image = reader->GetOutput ();
  int dims[3];
  image->GetDimensions (dims);
  picture.width = dims[0];
  picture.height = dims[1];
  picture.components = image->GetNumberOfScalarComponents ();
  picture.data.resize (static_cast<std::size_t> (picture.width) * picture.height * picture.components);
  // VTK's rows run bottom-up; store them top-down as the file has them.
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x)
      for (int c = 0; c < picture.components; ++c)
        picture.data[(static_cast<std::size_t> (y) * picture.width + x) * picture.components + c] =
            static_cast<std::uint8_t> (image->GetScalarComponentAsDouble (x, picture.height - 1 - y, 0, c));
  return picture;
}

/** \brief Largest per-channel difference of two pixels. */
inline int
colourDistance (const std::array<int, 3>& a, const std::array<int, 3>& b)
{
  return std::max ({std::abs (a[0] - b[0]), std::abs (a[1] - b[1]), std::abs (a[2] - b[2])});
}

}  // namespace test
}  // namespace kinematics
}  // namespace pcl

/** Skips the current test when no OpenGL context can be created (no X server, e.g. on CI). */
#define PCL_KINEMATICS_REQUIRE_RENDERING()                                                       \
  do                                                                                             \
  {                                                                                              \
    std::string rendering_unavailable;                                                           \
    if (!::pcl::kinematics::visualization::SceneRenderer::isRenderingAvailable (                 \
            &rendering_unavailable))                                                             \
      GTEST_SKIP () << "off-screen rendering is not available here: " << rendering_unavailable;  \
  } while (false)
