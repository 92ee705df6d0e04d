// End to end: kinematic_rig turns a rig's posed meshes into a sequence folder whose ground
// truth follows the bone transforms, and rejects bad input with exit code 2 and no output.

#include "app_runner.h"
#include "test_data.h"

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/io/skeleton_io.h>
#include <pcl/kinematics/io/text_file.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace pcl::kinematics;

namespace {

TriangleMesh
tetrahedron (double shift)
{
  Vertices vertices (4, 3);
  vertices << shift, 0, 0, 1 + shift, 0, 0, shift, 1, 0, shift, 0, 1;
  Faces faces (4, 3);
  faces << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return TriangleMesh (vertices, faces);
}

class KinematicRig : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    if (!fs::exists (test::appPath ("kinematic_rig")))
      GTEST_SKIP () << "kinematic_rig is not built";
    dir_ = test::makeTempDir ("kinematic_rig");
    // A two-bone rig; pose 1 moves everything by +2 in x, pose 2 by +5 (named 10 to check
    // that frames are ordered by number).
    io::writeTextFile ((dir_ / "rig.tgf").string (), "1 0 0 0\n2 0 1 0\n3 0 2 0\n#\n1 2\n2 3\n#\n");
    fs::create_directories (dir_ / "poses");
    for (const auto& [name, shift] : {std::pair<std::string, double> ("pose-2", 2.0), {"pose-10", 5.0}})
    {
      io::saveMesh ((dir_ / "poses" / (name + ".obj")).string (), tetrahedron (shift));
      const std::string block = "1 0 0\n0 1 0\n0 0 1\n" + std::to_string (shift) + " 0 0\n";
      io::writeTextFile ((dir_ / "poses" / (name + ".Tmat")).string (), block + block);
    }
    io::saveMesh ((dir_ / "rest.obj").string (), tetrahedron (0.0));
  }

  void
  TearDown () override
  {
    if (!dir_.empty ())
      fs::remove_all (dir_);
  }

  test::AppOutcome
  run (const std::string& arguments)
  {
    return test::runApp ("kinematic_rig", arguments + " --quiet", dir_);
  }

  fs::path dir_;
};

}  // namespace

TEST_F (KinematicRig, WritesTheRestAndThePosesWithAGroundTruthThatFollowsTheBones)
{
  const fs::path out = dir_ / "sequence";
  const test::AppOutcome outcome = run ("--skeleton " + (dir_ / "rig.tgf").string () + " --rest " +
                                        (dir_ / "rest.obj").string () + " --poses " + (dir_ / "poses").string () +
                                        " --output " + out.string ());
  ASSERT_EQ (outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ (io::listSequenceFiles (out.string ()).size (), 3u);
  const Skeleton truth = io::readSkeleton ((out / "ground_truth.json").string ());
  ASSERT_EQ (truth.frameCount (), 3);
  ASSERT_EQ (truth.jointCount (), 3);
  EXPECT_EQ (truth.joints[2].parent, 1);
  EXPECT_TRUE (truth.positions[0][2]->isApprox (Eigen::Vector3d (0, 2, 0)));
  EXPECT_TRUE (truth.positions[1][2]->isApprox (Eigen::Vector3d (2, 2, 0)));  // pose-2
  EXPECT_TRUE (truth.positions[2][0]->isApprox (Eigen::Vector3d (5, 0, 0)));  // pose-10
  ASSERT_TRUE (truth.bbox_diagonal);
  EXPECT_NEAR (*truth.bbox_diagonal, std::sqrt (3.0), 1e-9);
  EXPECT_NEAR (io::loadMesh ((out / "frame_0002.ply").string ()).vertex (0).x (), 5.0, 1e-6);
}

TEST_F (KinematicRig, BadInputIsOneLineAndExitCodeTwoAndWritesNothing)
{
  const fs::path out = dir_ / "sequence";
  const std::string rig = " --skeleton " + (dir_ / "rig.tgf").string ();
  const std::string poses = " --poses " + (dir_ / "poses").string ();
  const std::string output = " --output " + out.string ();

  // A pose without its bone transforms.
  fs::remove (dir_ / "poses" / "pose-10.Tmat");
  test::AppOutcome outcome = run (rig + poses + output);
  EXPECT_EQ (outcome.exit_code, 2);
  EXPECT_NE (outcome.err.find ("pose-10.Tmat"), std::string::npos) << outcome.err;
  EXPECT_FALSE (fs::exists (out));

  // Transforms for the wrong number of bones.
  io::writeTextFile ((dir_ / "poses" / "pose-10.Tmat").string (), "1 0 0\n0 1 0\n0 0 1\n0 0 0\n");
  outcome = run (rig + poses + output);
  EXPECT_EQ (outcome.exit_code, 2);
  EXPECT_NE (outcome.err.find ("2 bones"), std::string::npos) << outcome.err;
  EXPECT_FALSE (fs::exists (out));

  // A skeleton that is not a tree, and a pose of another mesh.
  io::writeTextFile ((dir_ / "loop.tgf").string (), "1 0 0 0\n2 0 1 0\n#\n1 2\n2 1\n");
  outcome = run (" --skeleton " + (dir_ / "loop.tgf").string () + poses + output);
  EXPECT_EQ (outcome.exit_code, 2);
  EXPECT_NE (outcome.err.find ("loop.tgf"), std::string::npos) << outcome.err;
  io::saveMesh ((dir_ / "big.obj").string (), TriangleMesh (Vertices::Random (5, 3), tetrahedron (0).faces ()));
  outcome = run (rig + " --rest " + (dir_ / "big.obj").string () + poses + output);
  EXPECT_EQ (outcome.exit_code, 2);
  EXPECT_FALSE (fs::exists (out));
  EXPECT_EQ (run (rig + output).exit_code, 2);  // no --poses
}
