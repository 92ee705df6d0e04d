// The sampled mu against the exact one on body surfaces: generated and, when present, real.
#include "test_data.h"

#include <pcl/kinematics/geodesic/mu_function.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <gtest/gtest.h>

#include <iostream>

using namespace pcl::kinematics;

namespace {

double
meanRelativeError (const TriangleMesh& mesh)
{
  MuFunction exact;
  exact.setInputMesh (mesh);
  exact.setMethod (MuMethod::Exact);
  MuFunction sampled = exact;
  sampled.setMethod (MuMethod::Sampled);
  Eigen::VectorXd mu_exact, mu_sampled;
  exact.compute (mu_exact);
  sampled.compute (mu_sampled);
  return ((mu_sampled - mu_exact).cwiseAbs ().array () / mu_exact.array ()).mean ();
}

}  // namespace

TEST (MuOnBodies, SampledMuIsWithinOnePercentOnGeneratedBodies)
{
  for (const char* preset : {"human", "octopus"})
  {
    synthetic::ArticulatedBodyGenerator generator;
    generator.setPreset (preset);
    generator.setFrameCount (1);
    generator.setSeed (919);
    generator.setResolution (70);  // a few thousand vertices: the exact mu stays quick
    synthetic::SyntheticSequence sequence;
    generator.generate (sequence);
    const double error = meanRelativeError (sequence.frames[0]);
    EXPECT_LT (error, 0.01) << preset;
    std::cout << preset << ": " << sequence.frames[0].vertexCount () << " vertices, sampled mu mean relative error "
              << 100.0 * error << "%\n";
  }
}

TEST (MuOnBodies, SampledMuIsWithinOnePercentOnTheCrane)
{
  PCL_KINEMATICS_REQUIRE_DATA ("crane");
  const double error = meanRelativeError (io::loadMesh ((data_dir / "mesh_0100.obj").string ()));
  EXPECT_LT (error, 0.01);
  std::cout << "crane frame 100: sampled mu mean relative error " << 100.0 * error << "%\n";
}
