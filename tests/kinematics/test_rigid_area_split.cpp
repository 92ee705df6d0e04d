#include <pcl/kinematics/kinematics/rigid_area_split.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include "tube.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace pcl {
namespace kinematics {
namespace {

using testing::hingedTube;
using testing::kAlong;
using testing::kAround;
using testing::kSpacing;
using testing::ringAreas;
using testing::ringX;
using testing::tubeVertex;

/** The tube turning at ring \a hinge_ring about z by up to \a bend_degrees. */
AlignedInterval
bentTube (double hinge_ring, double bend_degrees, double noise, int frames, unsigned seed)
{
  return hingedTube ({{hinge_ring, Eigen::Vector3d::UnitZ (), bend_degrees}}, noise, frames, seed);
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
  for (double hinge_ring : {27.3, 38.6, 49.1})
  {
    const double hinge_x = ringX (hinge_ring);
    const AlignedInterval interval = bentTube (hinge_ring, 35.0, 1e-3, 20, static_cast<unsigned> (hinge_ring * 10));
    IntervalSegmentation segmentation = ringAreas (interval, kCuts);
    ASSERT_EQ (splitTwoPartAreas (interval, segmentation), 1) << "hinge at ring " << hinge_ring;
    ASSERT_EQ (segmentation.areas.size (), 5u);
    // The two untouched areas keep their vertices.
    EXPECT_EQ (segmentation.areas[0].vertices.size (), 20u * kAround);
    EXPECT_EQ (segmentation.areas[2].vertices.size (), 20u * kAround);
    const SurfaceArea& joint = segmentation.areas[4];
    EXPECT_EQ (joint.kind, AreaKind::NonRigid);
    EXPECT_EQ (segmentation.areas[3].kind, AreaKind::Rigid);
    EXPECT_NEAR (meanX (interval, joint.vertices), hinge_x, 1.5 * kSpacing) << "hinge at ring " << hinge_ring;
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
    const AlignedInterval interval = bentTube (41, bend, 1e-3, 20, 7);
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
  const AlignedInterval interval = bentTube (37, 35.0, 1e-3, 20, 5);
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
  AlignedInterval interval = bentTube (25, 30.0, 1e-3, 24, 11);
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
  EXPECT_NEAR (joints[0], ringX (25), 1.5 * kSpacing);
  EXPECT_NEAR (joints[1], ringX (55), 1.5 * kSpacing);
}

}  // namespace
}  // namespace kinematics
}  // namespace pcl
