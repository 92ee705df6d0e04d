// End to end: the kinematic_synth program writes frames and a ground truth that the io module
// reads back, rejects bad options with exit code 2, and leaves nothing half-written.

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/io/skeleton_io.h>

#include "test_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace pcl::kinematics;

namespace {

const fs::path kProgram = fs::path (PCL_KINEMATICS_APPS_DIR) / "kinematic_synth";

int
runProgram (const std::string& arguments)
{
  const std::string command = kProgram.string () + " " + arguments + " >/dev/null 2>&1";
  const int status = std::system (command.c_str ());
  return WIFEXITED (status) ? WEXITSTATUS (status) : -1;
}

}  // namespace

TEST (KinematicSynth, WritesLabelledFramesAndAGroundTruthThatReadBack)
{
  if (!fs::exists (kProgram))
    GTEST_SKIP () << "kinematic_synth is not built (PCL_KINEMATICS_BUILD_APPS off)";
  const fs::path dir = test::makeTempDir ("kinematic_synth");
  ASSERT_EQ (runProgram ("--preset snake --frames 9 --seed 4 --contact --resolution 64 --quiet --output " +
                         dir.string ()),
             0);
  for (int f = 0; f < 9; ++f)
  {
    char name[32];
    std::snprintf (name, sizeof (name), "frame_%04d.ply", f);
    io::MeshAttributes attributes;
    const TriangleMesh mesh = io::loadMesh ((dir / name).string (), &attributes);
    ASSERT_EQ (static_cast<int> (attributes.labels.size ()), mesh.vertexCount ()) << name;
    for (int label : attributes.labels)
      ASSERT_TRUE (label >= 0 && label < 8) << name;  // the snake has 8 limbs
  }
  EXPECT_FALSE (fs::exists (dir / "frame_0009.ply"));
  const Skeleton truth = io::readSkeleton ((dir / "ground_truth.json").string ());
  EXPECT_EQ (truth.jointCount (), 9);
  EXPECT_EQ (truth.frameCount (), 9);
  EXPECT_FALSE (truth.topology_changes.empty ());
  ASSERT_TRUE (truth.bbox_diagonal);
  EXPECT_NEAR (*truth.bbox_diagonal, io::loadMesh ((dir / "frame_0000.ply").string ()).boundingBoxDiagonal (), 1e-9);
  EXPECT_EQ (io::loadMeshSequence (dir.string ()).size (), 9);

  // A shorter run in the same place replaces the earlier frames instead of mixing with them.
  ASSERT_EQ (runProgram ("--preset snake --frames 3 --resolution 64 --quiet --output " + dir.string ()), 0);
  EXPECT_FALSE (fs::exists (dir / "frame_0003.ply"));
  EXPECT_EQ (io::readSkeleton ((dir / "ground_truth.json").string ()).frameCount (), 3);
  fs::remove_all (dir);
}

TEST (KinematicSynth, BadOptionsExitWithCodeTwoAndWriteNothing)
{
  if (!fs::exists (kProgram))
    GTEST_SKIP () << "kinematic_synth is not built (PCL_KINEMATICS_BUILD_APPS off)";
  const fs::path dir = test::makeTempDir ("kinematic_synth_bad");
  fs::remove_all (dir);
  EXPECT_EQ (runProgram ("--preset dragon --output " + dir.string ()), 2);
  EXPECT_EQ (runProgram ("--frames 0 --output " + dir.string ()), 2);
  EXPECT_EQ (runProgram ("--noise -0.1 --output " + dir.string ()), 2);
  EXPECT_EQ (runProgram ("--frames 4 --resolution 10 --output " + dir.string ()), 2);  // too coarse
  EXPECT_EQ (runProgram ("--frames 4 --contact --output " + dir.string ()), 2);       // too short
  EXPECT_EQ (runProgram ("--frames 4"), 2);                                            // no output
  EXPECT_EQ (runProgram ("--no-such-option --output " + dir.string ()), 2);
  EXPECT_FALSE (fs::exists (dir));
  EXPECT_EQ (runProgram ("--help"), 0);
}
