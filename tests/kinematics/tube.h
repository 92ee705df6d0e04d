#pragma once

// Scaffolding for the area-split tests: a tube along x, 80 rings of 16 vertices, bent at hinges,
// and segmentations made of whole rings.

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/kinematics/kinematic_structure.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace pcl {
namespace kinematics {
namespace testing {

constexpr int kAround = 16;
constexpr int kAlong = 80;
constexpr double kLength = 2.0;
constexpr double kRadius = 0.1;
constexpr double kSpacing = kLength / (kAlong - 1);

/** Vertex of ring i (along x), position j around it. */
inline int
tubeVertex (int i, int j)
{
  return i * kAround + (j % kAround);
}

/** x of ring \a i (fractional rings lie between two). */
inline double
ringX (double i)
{
  return kSpacing * i;
}

inline Faces
tubeFaces ()
{
  Faces faces (2 * (kAlong - 1) * kAround, 3);
  int f = 0;
  for (int i = 0; i + 1 < kAlong; ++i)
    for (int j = 0; j < kAround; ++j)
    {
      faces.row (f++) << tubeVertex (i, j), tubeVertex (i + 1, j), tubeVertex (i + 1, j + 1);
      faces.row (f++) << tubeVertex (i, j), tubeVertex (i + 1, j + 1), tubeVertex (i, j + 1);
    }
  return faces;
}

/** A hinge of the tube: the rings beyond \a ring turn about \a axis through (ringX (ring), 0, 0). */
struct Hinge
{
  double ring;
  Eigen::Vector3d axis;
  double degrees;
};

/** The tube bent at \a hinges (ascending rings) over \a frames frames: hinge k turns by
  * degrees * sin (2 pi (k + 1) f / frames), so that each has its own frequency and frame 0, the
  * reference, is straight; every vertex gets Gaussian noise of \a noise. */
inline AlignedInterval
hingedTube (const std::vector<Hinge>& hinges, double noise, int frames, unsigned seed)
{
  std::mt19937 random (seed);
  std::normal_distribution<double> gauss (0.0, noise);
  const Faces faces = tubeFaces ();
  std::vector<TriangleMesh> meshes;
  for (int f = 0; f < frames; ++f)
  {
    Vertices vertices (kAlong * kAround, 3);
    for (int i = 0; i < kAlong; ++i)
      for (int j = 0; j < kAround; ++j)
      {
        const double phi = 2.0 * M_PI * j / kAround;
        Eigen::Vector3d p (ringX (i), kRadius * std::cos (phi), kRadius * std::sin (phi));
        // Forward kinematics in reference coordinates: the farthest hinge turns first.
        for (std::size_t k = hinges.size (); k-- > 0;)
        {
          if (i <= hinges[k].ring)
            continue;
          const double angle = hinges[k].degrees * M_PI / 180.0 * std::sin (2.0 * M_PI * (k + 1) * f / frames);
          const Eigen::Vector3d centre (ringX (hinges[k].ring), 0.0, 0.0);
          p = centre + Eigen::AngleAxisd (angle, hinges[k].axis.normalized ()) * (p - centre);
        }
        p += Eigen::Vector3d (gauss (random), gauss (random), gauss (random));
        vertices.row (tubeVertex (i, j)) = p.transpose ();
      }
    meshes.emplace_back (std::move (vertices), faces);
  }
  AlignedInterval interval;
  interval.interval = Interval{0, frames - 1};
  interval.reference_frame = 0;
  interval.frames = MeshSequence (std::move (meshes));
  interval.deformed = false;
  return interval;
}

/** Areas of the rings between consecutive \a cuts: all rigid, or (\a alternate) rigid and
  * non-rigid in turn from the first. */
inline IntervalSegmentation
ringAreas (const AlignedInterval& interval, const std::vector<int>& cuts, bool alternate = false)
{
  IntervalSegmentation segmentation;
  segmentation.interval = interval.interval;
  segmentation.reference_frame = interval.reference_frame;
  segmentation.labels.assign (kAlong * kAround, -1);
  for (std::size_t a = 0; a + 1 < cuts.size (); ++a)
  {
    SurfaceArea area;
    area.label = static_cast<int> (a);
    area.kind = alternate && a % 2 == 1 ? AreaKind::NonRigid : AreaKind::Rigid;
    area.chain = 0;
    for (int i = cuts[a]; i < cuts[a + 1]; ++i)
      for (int j = 0; j < kAround; ++j)
      {
        area.vertices.push_back (tubeVertex (i, j));
        segmentation.labels[tubeVertex (i, j)] = area.label;
      }
    segmentation.areas.push_back (area);
  }
  return segmentation;
}

}  // namespace testing
}  // namespace kinematics
}  // namespace pcl
