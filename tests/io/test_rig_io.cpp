// libigl rigs (TGF skeletons, .Tmat bone transforms) and the ground truth of their poses:
// parsing, clear errors, and on the shared cow that the transforms are the ones that skin the
// rest mesh into the posed meshes.

#include "test_data.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/rig_io.h>
#include <pcl/kinematics/io/text_file.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <string>

using namespace pcl::kinematics;
using namespace pcl::kinematics::io;

namespace {

// An arm: shoulder (root), elbow, wrist; the bones listed child-first to check the order is kept.
const char* const kArm = "1 0 0 0\n2 1 0 0\n3 2 0 0 label\n#\n2 3 0 0\n1 2 1 0\n#\n";

std::string
transformsText (const std::vector<BoneTransform>& transforms)
{
  std::ostringstream text;
  text.precision (17);
  for (const BoneTransform& t : transforms)
    text << t << "\n";
  return text.str ();
}

/** The 4 x 3 transform of the rotation \a r about the point \a pivot. */
BoneTransform
rotationAbout (const Eigen::Matrix3d& r, const Eigen::Vector3d& pivot)
{
  BoneTransform t;
  t.topRows<3> () = r.transpose ();
  t.row (3) = (pivot - r * pivot).transpose ();
  return t;
}

void
expectError (const std::string& tgf, const std::string& fragment)
{
  try
  {
    parseTgf (tgf, "rig.tgf");
    ADD_FAILURE () << "no error for:\n" << tgf;
  }
  catch (const KinematicsException& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("rig.tgf"), std::string::npos) << e.what ();
    EXPECT_NE (std::string (e.what ()).find (fragment), std::string::npos) << e.what ();
  }
}

}  // namespace

TEST (RigIo, TgfGivesJointsAndBonesInFileOrder)
{
  const Rig rig = parseTgf (kArm);
  ASSERT_EQ (rig.joints.rows (), 3);
  EXPECT_DOUBLE_EQ (rig.joints (2, 0), 2.0);
  ASSERT_EQ (rig.bones.size (), 2u);
  EXPECT_EQ (rig.bones[0], std::make_pair (1, 2));
  EXPECT_EQ (rig.bones[1], std::make_pair (0, 1));
}

TEST (RigIo, PosesCarryEveryJointWithItsBone)
{
  const Rig rig = parseTgf (kArm);
  // Pose 1: the forearm bends 90 degrees about z at the elbow, the upper arm stays.
  const Eigen::Matrix3d bend = Eigen::AngleAxisd (M_PI / 2.0, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  const BoneTransform still = rotationAbout (Eigen::Matrix3d::Identity (), Eigen::Vector3d::Zero ());
  const std::vector<BoneTransform> bent{rotationAbout (bend, {1, 0, 0}), still};
  const std::vector<BoneTransform> read = parseBoneTransforms (transformsText (bent), 2, "pose.Tmat");
  ASSERT_EQ (read.size (), 2u);
  EXPECT_TRUE (read[0].isApprox (bent[0], 1e-15));

  const Skeleton truth = posedRigSkeleton (rig, {{}, read}, "arm.tgf");
  ASSERT_EQ (truth.frameCount (), 2);
  EXPECT_EQ (truth.root (), 0);
  EXPECT_EQ (truth.joints[2].parent, 1);
  EXPECT_EQ (truth.joints[2].name, "joint_3");
  EXPECT_DOUBLE_EQ (truth.bones[0].length, 1.0);
  EXPECT_TRUE (truth.positions[0][2]->isApprox (Eigen::Vector3d (2, 0, 0)));
  EXPECT_TRUE (truth.positions[1][0]->isApprox (Eigen::Vector3d (0, 0, 0)));
  EXPECT_TRUE (truth.positions[1][1]->isApprox (Eigen::Vector3d (1, 0, 0)));
  EXPECT_TRUE (truth.positions[1][2]->isApprox (Eigen::Vector3d (1, 1, 0), 1e-12));
  ASSERT_EQ (truth.intervals.size (), 1u);
  EXPECT_EQ (truth.intervals[0].end, 1);
}

TEST (RigIo, BadSkeletonsAreNamedWithTheProblem)
{
  expectError ("1 0 0 0\n2 1 0 0\n", "no '#'");
  expectError ("1 0 0\n#\n", "line 1");
  expectError ("1 0 0 nan\n2 1 0 0\n#\n1 2\n", "not finite");
  expectError ("1 0 0 0\n2 1 0 0\n#\n1 3\n", "not in 1..2");
  expectError ("1 0 0 0\n2 1 0 0\n#\n1\n", "line 4");
  expectError ("1 0 0 0\n2 1 0 0\n3 2 0 0\n#\n1 3\n2 3\n", "two parents");
  expectError ("1 0 0 0\n2 1 0 0\n3 2 0 0\n#\n1 2\n", "2 trees");
  expectError ("1 0 0 0\n2 1 0 0\n3 2 0 0\n4 3 0 0\n#\n1 2\n3 4\n4 3\n", "cycle");
  expectError ("1 0 0 0\n2 1 0 0\n3 2 0 0\n#\n2 3\n3 2\n1 1\n", "to itself");
  expectError ("1 0 0 0\n2 1 0 0\n#\n1 2\n2 1\n", "no root");
  expectError ("1 0 0 0\n#\n", "at least one bone");
  EXPECT_THROW (parseBoneTransforms ("1 0 0\n0 1 0\n0 0 1\n", 1, "p.Tmat"), KinematicsException);
  EXPECT_THROW (parseBoneTransforms ("1 0 0\n0 1 0\n0 0 1\n0 0 x\n", 1, "p.Tmat"), KinematicsException);
  EXPECT_THROW (readTgf ("/nonexistent/rig.tgf"), KinematicsException);
  const Rig rig = parseTgf (kArm);
  EXPECT_THROW (posedRigSkeleton (rig, {{BoneTransform::Zero ()}}, "arm"), KinematicsException);
}

// The shared cow (../shared/data/cow-all): its .Tmat transforms, blended by its skinning
// weights, must give its posed meshes; this pins the 4 x 3 layout and the bone order on real
// data, and the ground truth built from them.
TEST (RigIo, CowTransformsSkinTheRestMeshIntoItsPoses)
{
  PCL_KINEMATICS_REQUIRE_DATA ("cow-all");
  const Rig rig = readTgf ((data_dir / "cow.tgf").string ());
  ASSERT_EQ (rig.joints.rows (), 16);
  ASSERT_EQ (rig.bones.size (), 15u);
  const TriangleMesh rest = loadMesh ((data_dir / "cow.obj").string ());
  const TriangleMesh posed = loadMesh ((data_dir / "poses-2" / "cow-3.obj").string ());
  const std::vector<BoneTransform> pose = readBoneTransforms ((data_dir / "poses-2" / "cow-3.Tmat").string (), 15);

  // cow.DMAT: "columns rows", then the vertices x bones weights column by column.
  std::istringstream weights_text (readTextFile ((data_dir / "cow.DMAT").string ()));
  int columns = 0, rows = 0;
  weights_text >> columns >> rows;
  ASSERT_EQ (columns, 15);
  ASSERT_EQ (rows, rest.vertexCount ());
  Eigen::MatrixXd weights (rows, columns);
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < rows; ++r)
      weights_text >> weights (r, c);
  ASSERT_TRUE (weights_text);

  double worst = 0.0;
  for (int v = 0; v < rest.vertexCount (); ++v)
  {
    Eigen::RowVector3d skinned = Eigen::RowVector3d::Zero ();
    for (int b = 0; b < 15; ++b)
      skinned += weights (v, b) * (rest.vertex (v).transpose ().homogeneous () * pose[b]);
    worst = std::max (worst, (skinned - posed.vertex (v).transpose ()).norm ());
  }
  // The files store about 7 significant digits; the cow is 268 units across.
  EXPECT_LT (worst, 0.05);

  const Skeleton truth = posedRigSkeleton (rig, {{}, pose}, "cow.tgf");
  EXPECT_EQ (truth.root (), 0);
  // Bones keep their lengths in the pose (the rig's transforms are rigid).
  for (const SkeletonBone& bone : truth.bones)
    EXPECT_NEAR ((*truth.positions[1][bone.child] - *truth.positions[1][bone.parent]).norm (), bone.length, 1e-3);
}
