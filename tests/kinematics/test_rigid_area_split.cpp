#include <pcl/kinematics/kinematics/rigid_area_split.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace pcl {
namespace kinematics {
namespace {

constexpr int kAround = 16;
constexpr int kAlong = 80;
constexpr double kLength = 2.0;
constexpr double kRadius = 0.1;

/** Vertex of ring i (along x), position j around it. */
int
tubeVertex (int i, int j)
{
  return i * kAround + (j % kAround);
}

Faces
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

double
ringX (int i)
{
  return kLength * i / (kAlong - 1);
}

/** A tube along x whose part beyond \a hinge_x turns about the z axis through (hinge_x, 0, 0) by
  * bend_degrees * sin (phase) in frame f; every vertex gets Gaussian noise of \a noise. */
AlignedInterval
bentTube (double hinge_x, double bend_degrees, double noise, int frames, unsigned seed)
{
  std::mt19937 random (seed);
  std::normal_distribution<double> gauss (0.0, noise);
  const Faces faces = tubeFaces ();
  std::vector<TriangleMesh> meshes;
  for (int f = 0; f < frames; ++f)
  {
    const double angle = bend_degrees * M_PI / 180.0 * std::sin (2.0 * M_PI * f / frames);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd (angle, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
    const Eigen::Vector3d hinge (hinge_x, 0.0, 0.0);
    Vertices vertices (kAlong * kAround, 3);
    for (int i = 0; i < kAlong; ++i)
      for (int j = 0; j < kAround; ++j)
      {
        const double phi = 2.0 * M_PI * j / kAround;
        Eigen::Vector3d p (ringX (i), kRadius * std::cos (phi), kRadius * std::sin (phi));
        if (p.x () > hinge_x)
          p = hinge + turn * (p - hinge);
        p += Eigen::Vector3d (gauss (random), gauss (random), gauss (random));
        vertices.row (tubeVertex (i, j)) = p.transpose ();
      }
    meshes.emplace_back (std::move (vertices), faces);
  }
  AlignedInterval interval;
  interval.interval = Interval{0, frames - 1};
  interval.reference_frame = 0;  // the unbent pose
  interval.frames = MeshSequence (std::move (meshes));
  interval.deformed = false;
  return interval;
}

/** Rigid areas of the rings [begin, end) for each of \a cuts' consecutive pairs. */
IntervalSegmentation
ringAreas (const AlignedInterval& interval, const std::vector<int>& cuts)
{
  IntervalSegmentation segmentation;
  segmentation.interval = interval.interval;
  segmentation.reference_frame = interval.reference_frame;
  segmentation.labels.assign (kAlong * kAround, -1);
  for (std::size_t a = 0; a + 1 < cuts.size (); ++a)
  {
    SurfaceArea area;
    area.label = static_cast<int> (a);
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

double
meanX (const AlignedInterval& interval, const std::vector<int>& vertices)
{
  double sum = 0.0;
  for (int v : vertices)
    sum += interval.frames[interval.reference_frame].vertex (v).x ();
  return sum / static_cast<double> (vertices.size ());
}

// Areas of 20, 40 and 20 rings; the hinge lies somewhere inside the middle one.
const std::vector<int> kCuts{0, 20, 60, 80};

TEST (RigidAreaSplit, SplitsTheAreaThatHoldsAHingeAtTheHinge)
{
  const double spacing = kLength / (kAlong - 1);
  for (double hinge_ring : {27.3, 38.6, 49.1})
  {
    const double hinge_x = ringX (0) + hinge_ring * spacing;
    const AlignedInterval interval = bentTube (hinge_x, 35.0, 1e-3, 20, static_cast<unsigned> (hinge_ring * 10));
    IntervalSegmentation segmentation = ringAreas (interval, kCuts);
    ASSERT_EQ (splitTwoPartAreas (interval, segmentation), 1) << "hinge at ring " << hinge_ring;
    ASSERT_EQ (segmentation.areas.size (), 5u);
    // The two untouched areas keep their vertices.
    EXPECT_EQ (segmentation.areas[0].vertices.size (), 20u * kAround);
    EXPECT_EQ (segmentation.areas[2].vertices.size (), 20u * kAround);
    const SurfaceArea& joint = segmentation.areas[4];
    EXPECT_EQ (joint.kind, AreaKind::NonRigid);
    EXPECT_EQ (segmentation.areas[3].kind, AreaKind::Rigid);
    EXPECT_NEAR (meanX (interval, joint.vertices), hinge_x, 1.5 * spacing) << "hinge at ring " << hinge_ring;
    // Each vertex of the old area is in exactly one of its three pieces, and labelled so.
    std::size_t pieces = 0;
    for (int a : {1, 3, 4})
    {
      pieces += segmentation.areas[a].vertices.size ();
      for (int v : segmentation.areas[a].vertices)
        EXPECT_EQ (segmentation.labels[v], a);
    }
    EXPECT_EQ (pieces, 40u * kAround);
  }
}

TEST (RigidAreaSplit, LeavesRigidAndBarelyBendingAreasAlone)
{
  for (double bend : {0.0, 4.0})
  {
    const AlignedInterval interval = bentTube (ringX (41), bend, 1e-3, 20, 7);
    IntervalSegmentation segmentation = ringAreas (interval, kCuts);
    EXPECT_EQ (splitTwoPartAreas (interval, segmentation), 0) << bend << " degrees";
    EXPECT_EQ (segmentation.areas.size (), 3u);
  }
}

TEST (RigidAreaSplit, PiecesThatDoNotTouchAreNotSplit)
{
  // One area of two separate stretches of the tube, rings [10, 30) and [45, 65), with the
  // hinge between them: they move apart, but no joint lies between pieces that do not touch.
  // Six clean areas around them set the noise level.
  const AlignedInterval interval = bentTube (ringX (37), 35.0, 1e-3, 20, 5);
  IntervalSegmentation segmentation = ringAreas (interval, {0, 5, 10, 30, 33, 41, 45, 65, 70, 75, 80});
  SurfaceArea& pieces = segmentation.areas[2];
  SurfaceArea& other = segmentation.areas[6];
  for (int v : other.vertices)
    segmentation.labels[v] = pieces.label;
  pieces.vertices.insert (pieces.vertices.end (), other.vertices.begin (), other.vertices.end ());
  std::sort (pieces.vertices.begin (), pieces.vertices.end ());
  other.kind = AreaKind::NonRigid;  // its vertices now belong to the pieces
  const std::vector<int> before = pieces.vertices;
  // The area of rings [33, 41) holds the hinge and may be split; the pieces may not.
  splitTwoPartAreas (interval, segmentation);
  EXPECT_EQ (segmentation.areas[2].vertices, before);
  for (std::size_t a = 10; a < segmentation.areas.size (); ++a)
    for (int v : segmentation.areas[a].vertices)
      ASSERT_FALSE (std::binary_search (before.begin (), before.end (), v)) << "area " << a << " took vertex " << v;
}

TEST (RigidAreaSplit, SplitsAnAreaWithTwoHingesIntoThreeParts)
{
  // One area over the whole tube, bent at two places: the rings beyond the second hinge turn
  // again, about y, relative to the middle.
  AlignedInterval interval = bentTube (ringX (25), 30.0, 1e-3, 24, 11);
  const Eigen::Vector3d second (ringX (55), 0.0, 0.0);
  for (int f = 0; f < interval.frames.size (); ++f)
  {
    const TriangleMesh& mesh = interval.frames[f];
    Vertices vertices = mesh.vertices ();
    const RigidMotion first = fitRigidMotion (interval.frames[0].vertices (), vertices, [] {
      std::vector<int> middle;
      for (int i = 30; i < 50; ++i)
        for (int j = 0; j < kAround; ++j)
          middle.push_back (tubeVertex (i, j));
      return middle;
    } ());
    const double angle = 40.0 * M_PI / 180.0 * std::sin (4.0 * M_PI * f / interval.frames.size ());
    const Eigen::Matrix3d turn = first.rotation * Eigen::AngleAxisd (angle, Eigen::Vector3d::UnitY ()).toRotationMatrix ()
                                 * first.rotation.transpose ();
    const Eigen::Vector3d pivot = first.apply (second);
    for (int i = 56; i < kAlong; ++i)
      for (int j = 0; j < kAround; ++j)
        vertices.row (tubeVertex (i, j)) = (pivot + turn * (vertices.row (tubeVertex (i, j)).transpose () - pivot)).transpose ();
    std::vector<TriangleMesh> frames = interval.frames.frames ();
    frames[f] = TriangleMesh (std::move (vertices), mesh.faces ());
    interval.frames = MeshSequence (std::move (frames));
  }
  // Two clean areas far from both hinges set the noise level.
  IntervalSegmentation segmentation = ringAreas (interval, {0, 10, 70, 80});
  EXPECT_EQ (splitTwoPartAreas (interval, segmentation), 2);
  std::vector<double> joints;
  for (const SurfaceArea& area : segmentation.areas)
    if (area.kind == AreaKind::NonRigid)
      joints.push_back (meanX (interval, area.vertices));
  ASSERT_EQ (joints.size (), 2u);
  std::sort (joints.begin (), joints.end ());
  const double spacing = kLength / (kAlong - 1);
  EXPECT_NEAR (joints[0], ringX (25), 1.5 * spacing);
  EXPECT_NEAR (joints[1], ringX (55), 1.5 * spacing);
}

}  // namespace
}  // namespace kinematics
}  // namespace pcl
