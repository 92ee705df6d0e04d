// Denoising before Step I (SurfaceDenoiser): noise along the normals is measured and smoothed
// away without shrinking the surface; curved but clean surfaces are measured clean and left
// exactly as they were.

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/surface_denoiser.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pcl::kinematics;

namespace {

/** \a mesh with Gaussian noise of standard deviation \a sigma along its vertex normals. */
TriangleMesh
withNormalNoise (const TriangleMesh& mesh, double sigma, unsigned seed)
{
  std::mt19937 random (seed);
  std::normal_distribution<double> normal;
  return synthetic::withNormalNoise (mesh, sigma, [&] { return normal (random); });
}

/** A thin limb: a unit icosphere squeezed to radius 0.15 across its long axis, so its edges are
  * long against its radius, as on a coarse capture of an arm. */
TriangleMesh
thinLimb (int subdivisions)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, subdivisions);
  Vertices v = sphere.vertices ();
  v.col (1) *= 0.15;
  v.col (2) *= 0.15;
  return sphere.withVertices (std::move (v));
}

/** RMS of |p| - 1 over the vertices: how far a unit sphere's vertices are off its surface. */
double
radialRms (const TriangleMesh& mesh)
{
  return std::sqrt ((mesh.vertices ().rowwise ().norm ().array () - 1.0).square ().mean ());
}

MeshSequence::ConstPtr
sequenceOf (std::vector<TriangleMesh> frames)
{
  return std::make_shared<MeshSequence> (std::move (frames));
}

}  // namespace

TEST (SurfaceRoughness, CurvatureIsNotNoise)
{
  // The thin limb's edges are a third of its radius: its normal Laplacian is large, but smooth.
  const TriangleMesh limb = thinLimb (3);
  EXPECT_LT (surfaceRoughness (limb), 0.045);
  EXPECT_LT (surfaceRoughness (synthetic::makeIcosphere (1.0, 4)), 0.045);

  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 4);
  const double edge = sphere.edgeLengths ().mean ();
  EXPECT_GT (surfaceRoughness (withNormalNoise (sphere, 0.15 * edge, 1)), 0.1);
  EXPECT_GT (surfaceRoughness (withNormalNoise (sphere, 0.5 * edge, 2)),
             surfaceRoughness (withNormalNoise (sphere, 0.15 * edge, 3)));
}

TEST (SurfaceDenoiser, SmoothsANoisySphereBackWithoutShrinkingIt)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 4);
  const double sigma = 0.3 * sphere.edgeLengths ().mean ();
  const TriangleMesh noisy = withNormalNoise (sphere, sigma, 7);
  ASSERT_NEAR (radialRms (noisy), sigma, 0.1 * sigma);

  SurfaceDenoiser denoiser;
  denoiser.setInputSequence (sequenceOf ({noisy, sphere}));
  EXPECT_EQ (denoiser.measure (), 1);  // the noisy frame only
  EXPECT_EQ (denoiser.getIterations (), (std::vector<int>{0, 0}));
  MeshSequence denoised;
  denoiser.denoise (denoised);

  ASSERT_EQ (denoised.size (), 2);
  EXPECT_GT (denoiser.getIterations ()[0], 0);
  EXPECT_LE (denoiser.getIterations ()[0], denoiser.getMaxIterations ());
  EXPECT_LE (surfaceRoughness (denoised[0]), denoiser.getTargetRoughness ());
  EXPECT_LT (radialRms (denoised[0]), 0.55 * sigma);  // the noise halved
  // Taubin's mu step keeps the size: the mean radius stays within a tenth of the noise.
  EXPECT_NEAR (denoised[0].vertices ().rowwise ().norm ().mean (), 1.0, 0.1 * sigma);
  EXPECT_TRUE (denoised[0].sharesConnectivityWith (noisy));
}

TEST (SurfaceDenoiser, LeavesCleanFramesExactlyAsTheyWere)
{
  const TriangleMesh limb = thinLimb (3);
  SurfaceDenoiser denoiser;
  denoiser.setInputSequence (sequenceOf ({limb, limb}));
  EXPECT_EQ (denoiser.measure (), 0);
  MeshSequence denoised;
  denoiser.denoise (denoised);
  EXPECT_EQ (denoiser.getIterations (), (std::vector<int>{0, 0}));
  EXPECT_EQ (denoised[1].vertices (), limb.vertices ());
  EXPECT_TRUE (denoised.sharesConnectivity ());
}

TEST (SurfaceDenoiser, StopsAtTheIterationCapAndZeroTurnsItOff)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 3);
  const TriangleMesh noisy = withNormalNoise (sphere, 0.5 * sphere.edgeLengths ().mean (), 11);
  SurfaceDenoiser denoiser;
  denoiser.setInputSequence (sequenceOf ({noisy}));
  denoiser.setTargetRoughness (1e-6);
  denoiser.setMaxIterations (3);
  MeshSequence denoised;
  denoiser.denoise (denoised);
  EXPECT_EQ (denoiser.getIterations ()[0], 3);

  denoiser.setMaxIterations (0);
  EXPECT_EQ (denoiser.measure (), 0);
  denoiser.denoise (denoised);
  EXPECT_EQ (denoiser.getIterations ()[0], 0);
  EXPECT_EQ (denoised[0].vertices (), noisy.vertices ());
  EXPECT_DOUBLE_EQ (denoiser.getInputRoughness ()[0], surfaceRoughness (noisy));
}

TEST (SurfaceDenoiser, RejectsBadSettings)
{
  SurfaceDenoiser denoiser;
  MeshSequence output;
  EXPECT_THROW (denoiser.denoise (output), KinematicsException);
  EXPECT_THROW (denoiser.measure (), KinematicsException);
  denoiser.setInputSequence (sequenceOf ({synthetic::makeIcosphere (1.0, 1)}));
  denoiser.setTargetRoughness (0.0);
  EXPECT_THROW (denoiser.denoise (output), KinematicsException);
  denoiser.setTargetRoughness (std::nan (""));
  EXPECT_THROW (denoiser.denoise (output), KinematicsException);
  denoiser.setTargetRoughness (0.08);
  denoiser.setMaxIterations (-1);
  EXPECT_THROW (denoiser.denoise (output), KinematicsException);
}
