// Rigid parts fitted to an input surface (refineRigidMotionOnSurface): a tapered limb piece,
// moved and re-triangulated, is found again from a start that slid along its axis, as Step II's
// alignment lets limbs slide. And the gain of fitting two areas apart (separateFitGain): none
// where the input is one rigid tube however the aligned frames bend it, the articulation's
// misfit where the input bends, whatever the noise.

#include <pcl/kinematics/alignment/surface_projection.h>
#include <pcl/kinematics/kinematics/surface_rigid_fit.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include "tube.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <memory>
#include <vector>

using namespace pcl::kinematics;
namespace tube = pcl::kinematics::testing;

namespace {

/** A limb segment's surface: a unit icosphere stretched to 0.8 along x, thicker at one end. */
TriangleMesh
taperedLimb (int subdivisions, const RigidMotion& motion)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, subdivisions);
  Vertices v = sphere.vertices ();
  for (Eigen::Index i = 0; i < v.rows (); ++i)
  {
    const double x = v (i, 0);
    const Eigen::Vector3d p (0.4 * x, 0.1 * (1.0 + 0.4 * x) * v (i, 1), 0.12 * (1.0 + 0.4 * x) * v (i, 2));
    v.row (i) = motion.apply (p).transpose ();
  }
  return sphere.withVertices (v);
}

/** The vertices of the middle of the segment (|x| < 0.25): what a rigid area between two
  * joint areas holds. */
std::vector<int>
middleOf (const TriangleMesh& mesh)
{
  std::vector<int> part;
  for (int v = 0; v < mesh.vertexCount (); ++v)
    if (std::abs (mesh.vertex (v).x ()) < 0.25)
      part.push_back (v);
  return part;
}

RigidMotion
trueMotion ()
{
  RigidMotion motion;
  motion.rotation = Eigen::AngleAxisd (0.5, Eigen::Vector3d (1, 2, 3).normalized ()).toRotationMatrix ();
  motion.translation = Eigen::Vector3d (0.3, -0.1, 0.2);
  return motion;
}

/** The true motion, slid 0.02 along the segment's axis and turned by 2 degrees. */
RigidMotion
slidStart ()
{
  RigidMotion start = trueMotion ();
  start.translation += start.rotation * Eigen::Vector3d (0.02, 0.0, 0.0);
  start.rotation = Eigen::AngleAxisd (2.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ ()).toRotationMatrix () * start.rotation;
  return start;
}

double
centroidError (const TriangleMesh& reference, const std::vector<int>& part, const RigidMotion& a, const RigidMotion& b)
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
  for (int v : part)
    centroid += reference.vertex (v);
  centroid /= static_cast<double> (part.size ());
  return (a.apply (centroid) - b.apply (centroid)).norm ();
}

}  // namespace

TEST (SurfaceRigidFit, ASlidPartIsPutBackWhereItsShapeFits)
{
  const TriangleMesh reference = taperedLimb (4, RigidMotion ());
  const TriangleMesh target = taperedLimb (5, trueMotion ());  // another triangulation
  SurfaceProjection projection;
  projection.setInputMesh (target);
  const std::vector<int> part = middleOf (reference);
  ASSERT_GT (part.size (), 100u);

  const RigidMotion start = slidStart ();
  ASSERT_GT (centroidError (reference, part, start, trueMotion ()), 0.019);
  const RigidMotion fitted = refineRigidMotionOnSurface (reference.vertices (), part, start, target, projection, 10, 0.1);
  EXPECT_LT (centroidError (reference, part, fitted, trueMotion ()), 0.002);
  EXPECT_LT (Eigen::AngleAxisd (fitted.rotation.transpose () * trueMotion ().rotation).angle (), 0.3 * M_PI / 180.0);
  EXPECT_NEAR (fitted.rotation.determinant (), 1.0, 1e-9);
}

TEST (SurfaceRigidFit, AFitThatMovesTooFarKeepsTheStart)
{
  const TriangleMesh reference = taperedLimb (4, RigidMotion ());
  const TriangleMesh target = taperedLimb (5, trueMotion ());
  SurfaceProjection projection;
  projection.setInputMesh (target);
  const std::vector<int> part = middleOf (reference);
  const RigidMotion start = slidStart ();
  const RigidMotion kept = refineRigidMotionOnSurface (reference.vertices (), part, start, target, projection, 10, 1e-4);
  EXPECT_TRUE (kept.rotation.isApprox (start.rotation, 0.0));
  EXPECT_TRUE (kept.translation.isApprox (start.translation, 0.0));
  // Too few vertices to fit six degrees of freedom: the start as well.
  const RigidMotion few = refineRigidMotionOnSurface (reference.vertices (), {0, 1, 2}, start, target, projection, 10, 0.1);
  EXPECT_TRUE (few.translation.isApprox (start.translation, 0.0));
}

namespace {

/** Aligned frames of the tube bent by \a aligned_degrees at ring 35, fitted to input frames
  * bent there by \a input_degrees with noise \a noise; Step II deformed the interval. */
AlignedInterval
tubeAlignedToInput (double aligned_degrees, double input_degrees, double noise)
{
  using tube::Hinge;
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ ();
  AlignedInterval interval = tube::hingedTube ({Hinge{35, axis, aligned_degrees}}, 0.0, 24, 7);
  const AlignedInterval input = tube::hingedTube ({Hinge{35, axis, input_degrees}}, noise, 24, 8);
  interval.input = std::make_shared<const MeshSequence> (input.frames);
  interval.deformed = true;
  return interval;
}

/** separateFitGain () of rings [5, 30) and [40, 65), either side of the hinge. */
double
gainAcrossTheHinge (const AlignedInterval& interval)
{
  const IntervalSegmentation areas = tube::ringAreas (interval, {5, 30, 40, 65}, true);
  std::vector<SurfaceProjection> projections (interval.frames.size ());
  for (int f = 0; f < interval.frames.size (); ++f)
    projections[f].setInputMesh ((*interval.input)[f]);
  const std::vector<int>& first = areas.areas[0].vertices;
  const std::vector<int>& second = areas.areas[2].vertices;
  const auto refined = [&] (const std::vector<int>& part) {
    return refineAreaMotionsOnInput (interval, part, areaMotions (interval, part), projections, 10, 0.1);
  };
  return separateFitGain (interval, first, refined (first), second, refined (second), projections, 10, 0.1);
}

}  // namespace

TEST (SeparateFitGain, ARigidInputGainsNothingHoweverTheAlignmentBendsIt)
{
  for (const double noise : {0.0, 0.004})
  {
    SCOPED_TRACE (noise);
    // The input does not bend; Step II's frames turn the far half by up to 25 degrees.
    const AlignedInterval interval = tubeAlignedToInput (25.0, 0.0, noise);
    EXPECT_LT (gainAcrossTheHinge (interval), 0.1 * std::max (noise, 1e-3));
  }
}

TEST (SeparateFitGain, ABendingInputGainsTheArticulationsMisfitWhateverTheNoise)
{
  // Both sides 0.63 long, turning by up to 20 degrees against each other: one rigid motion of
  // both leaves them more than 0.01 off the surface (the tube is 2 long), far above the 3e-4 of
  // the diagonal measured as a threshold in doc/kinematics.md.
  const double exact = gainAcrossTheHinge (tubeAlignedToInput (20.0, 20.0, 0.0));
  EXPECT_GT (exact, 0.01);
  // Noise of 0.004 in every coordinate puts each side's own fit about 0.004 off the surface;
  // it adds alike to both squares and the gain stays within a tenth.
  const double noisy = gainAcrossTheHinge (tubeAlignedToInput (20.0, 20.0, 0.004));
  EXPECT_NEAR (noisy, exact, 0.1 * exact);
}
