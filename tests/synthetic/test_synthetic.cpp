#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/synthetic/body_field.h>
#include <pcl/kinematics/synthetic/body_presets.h>
#include <pcl/kinematics/synthetic/ground_truth.h>
#include <pcl/kinematics/synthetic/iso_surface.h>
#include <pcl/kinematics/synthetic/motion_generator.h>
#include <pcl/kinematics/synthetic/primitives.h>
#include <pcl/kinematics/synthetic/skinning.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

using namespace pcl::kinematics;
using namespace pcl::kinematics::synthetic;
using ::testing::HasSubstr;

namespace {

// Low resolution and few frames keep the suite fast; every preset is valid from 60 up.
constexpr int kResolution = 64;

SyntheticSequence
generate (const std::string& preset, int frames, std::uint64_t seed, bool contact = false, double noise = 0.0,
          bool fixed = false, int resolution = kResolution)
{
  ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (frames);
  generator.setSeed (seed);
  generator.setContact (contact);
  generator.setNoise (noise);
  generator.setFixedConnectivity (fixed);
  generator.setResolution (resolution);
  SyntheticSequence sequence;
  generator.generate (sequence);
  return sequence;
}

/** Generalized winding number of a closed, outward-oriented mesh around \a p (1 inside, 0 outside),
  * from the solid angles of its triangles (Van Oosterom and Strackee).
  */
double
windingNumber (const TriangleMesh& mesh, const Eigen::Vector3d& p)
{
  double total = 0.0;
  const Faces& faces = mesh.faces ();
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
  {
    const Eigen::Vector3d a = mesh.vertex (faces (f, 0)) - p;
    const Eigen::Vector3d b = mesh.vertex (faces (f, 1)) - p;
    const Eigen::Vector3d c = mesh.vertex (faces (f, 2)) - p;
    const double la = a.norm (), lb = b.norm (), lc = c.norm ();
    const double numerator = a.dot (b.cross (c));
    const double denominator = la * lb * lc + a.dot (b) * lc + b.dot (c) * la + c.dot (a) * lb;
    total += 2.0 * std::atan2 (numerator, denominator);
  }
  return total / (4.0 * M_PI);
}

int
totalGenus (const TriangleMesh& mesh)
{
  int genus = 0;
  for (int g : mesh.topology ().componentGenus ())
    genus += g;
  return genus;
}

/** Angle at joint j between parent and child c, computed here independently of the library. */
double
angleAt (const Skeleton& s, int f, int j, int c)
{
  const Eigen::Vector3d u = *s.positions[f][s.joints[j].parent] - *s.positions[f][j];
  const Eigen::Vector3d v = *s.positions[f][c] - *s.positions[f][j];
  return std::acos (std::clamp (u.normalized ().dot (v.normalized ()), -1.0, 1.0)) * 180.0 / M_PI;
}

void
expectCleanClosedSurface (const TriangleMesh& mesh, const std::string& where)
{
  const MeshTopology& topology = mesh.topology ();
  EXPECT_TRUE (topology.diagnostics ().clean ()) << where;
  EXPECT_EQ (topology.diagnostics ().non_manifold_edges, 0) << where;
  EXPECT_TRUE (topology.boundaryLoops ().empty ()) << where;
  EXPECT_GT (mesh.faceAreas ().minCoeff (), 0.0) << where;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Body description

TEST (BodyModel, PresetsAreValidTreesWithTheAdvertisedParts)
{
  for (const std::string& name : presetNames ())
  {
    const BodyModel body = makePresetBody (name);
    EXPECT_NO_THROW (body.validate ()) << name;
    EXPECT_EQ (body.name, name);
    EXPECT_FALSE (body.contacts.empty ()) << name;
  }
  const BodyModel human = makeHumanBody ();
  EXPECT_GE (human.jointCount (), 14);
  for (const char* joint : {"pelvis", "chest", "neck", "head_top", "left_shoulder", "left_elbow", "left_wrist",
                            "left_hand", "right_hip", "right_knee", "right_ankle", "right_foot"})
    EXPECT_GE (human.findJoint (joint), 0) << joint;

  const BodyModel octopus = makeOctopusBody ();
  for (int k = 0; k < 8; ++k)
  {
    // Three segments below the base of every arm: base -> joint_1 -> joint_2 -> tip.
    const int base = octopus.joint ("arm_" + std::to_string (k) + "_base");
    int depth = 0;
    for (int j = base; !octopus.children (j).empty (); j = octopus.children (j)[0])
      ++depth;
    EXPECT_EQ (depth, 3) << "arm " << k;
  }
  const BodyModel snake = makeSnakeBody ();
  EXPECT_EQ (snake.boneCount (), 8);
  for (int j = 1; j < snake.jointCount (); ++j)
    EXPECT_EQ (snake.joints[j].parent, j - 1);

  const BodyModel quadruped = makeQuadrupedBody ();
  for (const char* leg : {"left_front_", "right_front_", "left_hind_", "right_hind_"})
  {
    int leg_joints = 0;
    for (const BodyJoint& joint : quadruped.joints)
      leg_joints += joint.name.rfind (leg, 0) == 0 && !joint.dofs.empty ();
    EXPECT_GE (leg_joints, 2) << leg;
  }
  for (const char* part : {"head", "tail_tip", "neck_base"})
    EXPECT_GE (quadruped.findJoint (part), 0) << part;
  EXPECT_THROW (makePresetBody ("dragon"), KinematicsException);
}

TEST (BodyModel, ValidationNamesTheProblem)
{
  BodyModel body = makeSnakeBody ();
  body.joints[3].parent = 5;
  try
  {
    body.validate ();
    FAIL () << "a parent after its child was accepted";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_THAT (e.what (), HasSubstr ("segment_3"));
  }
  body = makeSnakeBody ();
  body.joints.back ().dofs = body.joints[1].dofs;
  EXPECT_THROW (body.validate (), KinematicsException);  // a tip may not rotate
  body = makeSnakeBody ();
  body.joints[2].radii = {0.05};
  EXPECT_THROW (body.validate (), KinematicsException);
  body = makeSnakeBody ();
  body.joints[2].dofs[0].motion_upper = body.joints[2].dofs[0].upper + 0.1;
  EXPECT_THROW (body.validate (), KinematicsException);
}

TEST (BodyModel, ProportionVariationIsSmallSymmetricAndSeeded)
{
  const BodyModel human = makeHumanBody ();
  const BodyModel a = varyProportions (human, 11, 0.05);
  const BodyModel b = varyProportions (human, 11, 0.05);
  const BodyModel c = varyProportions (human, 12, 0.05);
  bool differs = false;
  for (int j = 1; j < human.jointCount (); ++j)
  {
    EXPECT_EQ (a.joints[j].rest_position, b.joints[j].rest_position);
    differs = differs || a.boneLength (j) != c.boneLength (j);
    const double ratio = a.boneLength (j) / human.boneLength (j);
    EXPECT_GE (ratio, 0.95 - 1e-12);
    EXPECT_LE (ratio, 1.05 + 1e-12);
  }
  EXPECT_TRUE (differs);
  for (const char* limb : {"shoulder", "elbow", "wrist", "hand", "hip", "knee", "ankle", "foot"})
  {
    const std::string name (limb);
    EXPECT_NEAR (a.boneLength (a.joint ("left_" + name)), a.boneLength (a.joint ("right_" + name)), 1e-12);
    EXPECT_NEAR (a.joints[a.joint ("left_" + name)].radii[0], a.joints[a.joint ("right_" + name)].radii[0], 1e-12);
  }
  EXPECT_THROW (varyProportions (human, 1, 0.5), KinematicsException);
}

// ---------------------------------------------------------------------------------------------
// Geometry kernels

TEST (RoundCone, EqualRadiiGiveACapsuleAndDistancesAreLipschitz)
{
  const Eigen::Vector3d a (0, 0, 0), b (0, 0, 1);
  const RoundCone capsule (a, b, 0.2, 0.2);
  EXPECT_NEAR (capsule.distance ({0.5, 0, 0.5}), 0.3, 1e-12);
  EXPECT_NEAR (capsule.distance ({0, 0, 1.5}), 0.3, 1e-12);
  EXPECT_NEAR (capsule.distance ({0, 0, -0.7}), 0.5, 1e-12);
  EXPECT_NEAR (capsule.distance ({0, 0, 0.5}), -0.2, 1e-12);

  const RoundCone cone (a, b, 0.3, 0.1);
  EXPECT_NEAR (cone.distance ({0, 0, -0.3}), 0.0, 1e-12);  // pole of the big sphere
  EXPECT_NEAR (cone.distance ({0, 0, 1.1}), 0.0, 1e-12);   // pole of the small sphere
  EXPECT_LT (cone.distance ({0, 0, 0.5}), 0.0);
  // A signed distance changes no faster than the point moves.
  for (int i = 0; i < 200; ++i)
  {
    const Eigen::Vector3d p = Eigen::Vector3d::Random ();
    const Eigen::Vector3d q = p + 0.01 * Eigen::Vector3d::Random ();
    EXPECT_LE (std::abs (cone.distance (p) - cone.distance (q)), (p - q).norm () + 1e-12);
  }
  // One sphere inside the other: the hull is the bigger sphere.
  const RoundCone nested (a, {0, 0, 0.05}, 0.5, 0.1);
  EXPECT_NEAR (nested.distance ({1, 0, 0}), 0.5, 1e-12);
}

TEST (IsoSurface, SphereFieldGivesAClosedGenusZeroSurfaceOnTheSphere)
{
  const double radius = 0.8;
  const Eigen::AlignedBox3d box (Eigen::Vector3d::Constant (-1.0), Eigen::Vector3d::Constant (1.0));
  ScalarGrid grid = makeLatticeGrid (box, 0.05, 2, 1.0f);
  for (int k = 0; k < grid.dims.z (); ++k)
    for (int j = 0; j < grid.dims.y (); ++j)
      for (int i = 0; i < grid.dims.x (); ++i)
        grid.values[grid.index (i, j, k)] = static_cast<float> (grid.point (i, j, k).norm () - radius);
  const TriangleMesh mesh = extractIsoSurface (grid);
  expectCleanClosedSurface (mesh, "sphere");
  EXPECT_EQ (mesh.topology ().componentCount (), 1);
  EXPECT_EQ (mesh.topology ().eulerCharacteristic (), 2);
  for (int v = 0; v < mesh.vertexCount (); ++v)
    EXPECT_NEAR (mesh.vertex (v).norm (), radius, 0.01);
  // Oriented outwards: normals point away from the centre.
  EXPECT_GT (mesh.vertexNormals ().row (0).dot (mesh.vertex (0).transpose ()), 0.0);
  EXPECT_NEAR (windingNumber (mesh, Eigen::Vector3d::Zero ()), 1.0, 1e-6);
  EXPECT_THROW (extractIsoSurface (ScalarGrid ()), KinematicsException);
}

TEST (GroundTruth, TopologyChangesAndIntervalsComeFromTheSurfaces)
{
  const TriangleMesh sphere = makeIcosphere (1.0, 2);
  const TriangleMesh torus = makeTorus (1.0, 0.3, 24, 12);
  const MeshSequence frames ({sphere, sphere, torus, torus, torus, sphere});
  EXPECT_EQ (topologyChanges (frames), (std::vector<int>{2, 5}));
  const std::vector<Interval> intervals = intervalsFromChanges ({2, 5}, 6);
  ASSERT_EQ (intervals.size (), 3u);
  EXPECT_EQ (intervals[0], (Interval{0, 1}));
  EXPECT_EQ (intervals[1], (Interval{2, 4}));
  EXPECT_EQ (intervals[2], (Interval{5, 5}));
  EXPECT_TRUE (coversSequence (intervalsFromChanges ({}, 4), 4));
}

TEST (GroundTruth, ArticulationFollowsTheTenDegreeRule)
{
  // A three-joint chain whose middle joint bends by 30 degrees and then by 5 degrees.
  Skeleton s;
  s.joints = {{0, "a", -1}, {1, "b", 0}, {2, "c", 1}};
  s.bones = {{0, 1, 1.0}, {1, 2, 1.0}};
  for (double degrees : {0.0, 30.0})
  {
    const double r = degrees * M_PI / 180.0;
    s.positions.push_back ({Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (1, 0, 0),
                            Eigen::Vector3d (1 + std::cos (r), std::sin (r), 0)});
  }
  EXPECT_NEAR (jointBendRange (s, 1), 30.0, 1e-9);
  EXPECT_EQ (articulatedJoints (s), (std::vector<bool>{false, true, false}));
  s.positions[1][2] = Eigen::Vector3d (1 + std::cos (0.087), std::sin (0.087), 0);  // about 5 degrees
  EXPECT_EQ (articulatedJoints (s), (std::vector<bool>{false, false, false}));
}

TEST (BodyPose, ForwardKinematicsKeepsBoneLengths)
{
  const BodyModel body = makeHumanBody ();
  const PosedBody rest = poseBody (body, restPose (body));
  for (int j = 0; j < body.jointCount (); ++j)
    EXPECT_NEAR ((rest.positions[j] - body.joints[j].rest_position).norm (), 0.0, 1e-12);
  BodyPose pose = restPose (body);
  for (auto& angles : pose.angles)
    for (double& angle : angles)
      angle = 0.7 * Eigen::Vector2d::Random ()[0];
  pose.root_translation = Eigen::Vector3d (0.3, -0.2, 0.1);
  pose.root_rotation = Eigen::AngleAxisd (0.4, Eigen::Vector3d::UnitY ()).toRotationMatrix ();
  const PosedBody posed = poseBody (body, pose);
  for (int j = 1; j < body.jointCount (); ++j)
    EXPECT_NEAR ((posed.positions[j] - posed.positions[body.joints[j].parent]).norm (), body.boneLength (j), 1e-12);
  BodyPose wrong = pose;
  wrong.angles.pop_back ();
  EXPECT_THROW (poseBody (body, wrong), KinematicsException);
}

TEST (MotionGenerator, AnglesStayWithinLimitsAndSweepTheirRanges)
{
  MotionGenerator generator;
  generator.setBody (makeHumanBody ());
  generator.setFrameCount (30);
  generator.setSeed (5);
  BodyMotion motion;
  generator.generate (motion);
  ASSERT_EQ (motion.poses.size (), 30u);
  const BodyModel& body = generator.getBody ();
  for (int j = 0; j < body.jointCount (); ++j)
    for (std::size_t k = 0; k < body.joints[j].dofs.size (); ++k)
    {
      const JointDof& dof = body.joints[j].dofs[k];
      double lo = 1e9, hi = -1e9;
      for (const BodyPose& pose : motion.poses)
      {
        lo = std::min (lo, pose.angles[j][k]);
        hi = std::max (hi, pose.angles[j][k]);
      }
      EXPECT_GE (lo, dof.motion_lower - 1e-12) << body.joints[j].name;
      EXPECT_LE (hi, dof.motion_upper + 1e-12) << body.joints[j].name;
      EXPECT_NEAR (hi - lo, dof.motion_upper - dof.motion_lower, 1e-9) << body.joints[j].name;
    }
  // Smooth: no joint jumps by more than a fraction of its range between frames.
  for (std::size_t f = 1; f < motion.poses.size (); ++f)
    for (int j = 0; j < body.jointCount (); ++j)
      for (std::size_t k = 0; k < body.joints[j].dofs.size (); ++k)
        EXPECT_LT (std::abs (motion.poses[f].angles[j][k] - motion.poses[f - 1].angles[j][k]), 0.5);
}

TEST (MotionGenerator, BadSettingsThrow)
{
  MotionGenerator generator;
  generator.setBody (makeHumanBody ());
  BodyMotion motion;
  generator.setFrameCount (0);
  EXPECT_THROW (generator.generate (motion), KinematicsException);
  generator.setFrameCount (5);
  generator.setContact (true);
  EXPECT_THROW (generator.generate (motion), KinematicsException);  // too short for a contact
  generator.setFrameCount (20);
  generator.setContactTarget (7);
  EXPECT_THROW (generator.generate (motion), KinematicsException);
}

// ---------------------------------------------------------------------------------------------
// Generated sequences

TEST (ArticulatedBodyGenerator, SameSeedSameSurfacesOtherSeedOtherSurfaces)
{
  const SyntheticSequence a = generate ("human", 4, 21);
  const SyntheticSequence b = generate ("human", 4, 21);
  const SyntheticSequence c = generate ("human", 4, 22);
  ASSERT_EQ (a.frames.size (), 4);
  for (int f = 0; f < 4; ++f)
  {
    ASSERT_EQ (a.frames[f].vertexCount (), b.frames[f].vertexCount ());
    EXPECT_EQ (a.frames[f].vertices (), b.frames[f].vertices ());
    EXPECT_EQ (a.frames[f].faces (), b.frames[f].faces ());
    EXPECT_EQ (a.labels[f], b.labels[f]);
  }
  bool differs = false;
  for (int f = 0; f < 4; ++f)
    differs = differs || a.frames[f].vertexCount () != c.frames[f].vertexCount () ||
              a.frames[f].vertices () != c.frames[f].vertices ();
  EXPECT_TRUE (differs);
  EXPECT_NE (*a.ground_truth.positions[2][5], *c.ground_truth.positions[2][5]);
}

TEST (ArticulatedBodyGenerator, ThreadCountDoesNotChangeTheResult)
{
  ArticulatedBodyGenerator generator;
  generator.setPreset ("snake");
  generator.setFrameCount (5);
  generator.setResolution (kResolution);
  SyntheticSequence one, two;
  generator.setThreads (1);
  generator.generate (one);
  generator.setThreads (2);
  generator.generate (two);
  for (int f = 0; f < 5; ++f)
    EXPECT_EQ (one.frames[f].vertices (), two.frames[f].vertices ());
}

TEST (ArticulatedBodyGenerator, EveryPresetIsOneClosedGenusZeroSurfaceWithVaryingConnectivity)
{
  for (const std::string& name : presetNames ())
  {
    const SyntheticSequence s = generate (name, 6, 3);
    std::set<int> vertex_counts;
    for (int f = 0; f < s.frames.size (); ++f)
    {
      const TriangleMesh& mesh = s.frames[f];
      const std::string where = name + " frame " + std::to_string (f);
      expectCleanClosedSurface (mesh, where);
      EXPECT_EQ (mesh.topology ().componentCount (), 1) << where;
      EXPECT_EQ (totalGenus (mesh), 0) << where;
      vertex_counts.insert (mesh.vertexCount ());
    }
    EXPECT_GT (vertex_counts.size (), 1u) << name << ": every frame has the same vertex count";
    EXPECT_FALSE (s.frames.sharesConnectivity ()) << name;
    EXPECT_TRUE (s.ground_truth.topology_changes.empty ()) << name;
    ASSERT_EQ (s.ground_truth.intervals.size (), 1u) << name;
    EXPECT_NO_THROW (s.ground_truth.validate ());
  }
}

TEST (ArticulatedBodyGenerator, HumanGroundTruthHasTheSpecFields)
{
  const SyntheticSequence s = generate ("human", 6, 4);
  const Skeleton& gt = s.ground_truth;
  EXPECT_GE (gt.jointCount (), 14);
  EXPECT_EQ (gt.frameCount (), 6);
  EXPECT_EQ (gt.bones.size (), gt.joints.size () - 1);
  EXPECT_EQ (gt.root (), 0);
  std::set<std::string> names;
  for (const SkeletonJoint& joint : gt.joints)
    names.insert (joint.name);
  EXPECT_EQ (names.size (), gt.joints.size ());
  EXPECT_TRUE (names.count ("left_elbow"));
  ASSERT_TRUE (gt.height && gt.bbox_diagonal);
  EXPECT_NEAR (*gt.bbox_diagonal, s.frames[0].boundingBoxDiagonal (), 1e-12);
  EXPECT_GT (*gt.height, 1.5);  // a 1.8 m body, give or take its variation and knees
  EXPECT_LT (*gt.height, 2.0);
  EXPECT_THAT (gt.source, HasSubstr ("human"));
  ASSERT_EQ (gt.articulated.size (), gt.joints.size ());
}

TEST (ArticulatedBodyGenerator, BoneLengthsAreConstantOverFrames)
{
  for (const char* name : {"human", "octopus"})
  {
    const SyntheticSequence s = generate (name, 5, 8);
    const Skeleton& gt = s.ground_truth;
    for (const SkeletonBone& bone : gt.bones)
      for (int f = 0; f < gt.frameCount (); ++f)
        EXPECT_NEAR ((*gt.positions[f][bone.child] - *gt.positions[f][bone.parent]).norm (), bone.length, 1e-9)
            << name << " bone to " << gt.joints[bone.child].name << " frame " << f;
  }
}

TEST (ArticulatedBodyGenerator, ArticulatedJointsReallyBendAndAllInteriorJointsDo)
{
  for (const std::string& name : presetNames ())
  {
    const SyntheticSequence s = generate (name, 12, 6);
    const Skeleton& gt = s.ground_truth;
    int interior = 0, flagged = 0;
    for (int j = 0; j < gt.jointCount (); ++j)
    {
      const std::vector<int> children = gt.children (j);
      const bool is_interior = gt.joints[j].parent >= 0 && !children.empty ();
      interior += is_interior;
      if (!gt.articulated[j])
        continue;
      ++flagged;
      ASSERT_TRUE (is_interior) << name << ": " << gt.joints[j].name;
      double largest = 0.0;
      for (int c : children)
      {
        double lo = 180.0, hi = 0.0;
        for (int f = 0; f < gt.frameCount (); ++f)
        {
          lo = std::min (lo, angleAt (gt, f, j, c));
          hi = std::max (hi, angleAt (gt, f, j, c));
        }
        largest = std::max (largest, hi - lo);
      }
      EXPECT_GT (largest, 10.0) << name << ": " << gt.joints[j].name;
    }
    // Every interior joint of a preset has degrees of freedom that bend it well over 10 degrees.
    EXPECT_EQ (flagged, interior) << name;
  }
}

TEST (ArticulatedBodyGenerator, JointsLieInsideTheSurface)
{
  for (const std::string& name : presetNames ())
  {
    const SyntheticSequence s = generate (name, 3, 9);
    for (int f = 0; f < s.frames.size (); ++f)
      for (int j = 0; j < s.ground_truth.jointCount (); ++j)
        EXPECT_NEAR (windingNumber (s.frames[f], *s.ground_truth.positions[f][j]), 1.0, 0.05)
            << name << " frame " << f << " joint " << s.ground_truth.joints[j].name;
  }
}

TEST (ArticulatedBodyGenerator, LabelsNameTheNearestLimb)
{
  const SyntheticSequence s = generate ("human", 3, 2);
  const Skeleton& gt = s.ground_truth;
  for (int f = 0; f < s.frames.size (); ++f)
  {
    const TriangleMesh& mesh = s.frames[f];
    ASSERT_EQ (static_cast<int> (s.labels[f].size ()), mesh.vertexCount ());
    std::set<int> used (s.labels[f].begin (), s.labels[f].end ());
    EXPECT_EQ (static_cast<int> (used.size ()), static_cast<int> (gt.bones.size ())) << "every limb shows";
    // The vertex nearest a tip belongs to the limb that ends there.
    for (const char* tip : {"head_top", "left_hand", "right_foot"})
    {
      const int joint = s.body.joint (tip);
      int nearest = 0;
      for (int v = 1; v < mesh.vertexCount (); ++v)
        if ((mesh.vertex (v) - *gt.positions[f][joint]).norm () < (mesh.vertex (nearest) - *gt.positions[f][joint]).norm ())
          nearest = v;
      EXPECT_EQ (s.labels[f][nearest], joint - 1) << tip;
    }
  }
}

TEST (ArticulatedBodyGenerator, ContactAddsAHandleAndTakesItAwayAgain)
{
  for (const std::string& name : presetNames ())
  {
    const SyntheticSequence s = generate (name, 14, 3, true);
    ASSERT_TRUE (s.motion.contact) << name;
    const ContactSchedule& contact = *s.motion.contact;
    const Skeleton& gt = s.ground_truth;
    EXPECT_FALSE (gt.topology_changes.empty ()) << name;
    // The changes are where the surfaces say they are.
    std::vector<int> expected;
    for (int f = 1; f < s.frames.size (); ++f)
      if (s.frames[f].topology ().eulerCharacteristic () != s.frames[f - 1].topology ().eulerCharacteristic () ||
          s.frames[f].topology ().componentCount () != s.frames[f - 1].topology ().componentCount ())
        expected.push_back (f);
    EXPECT_EQ (gt.topology_changes, expected) << name;
    EXPECT_EQ (gt.intervals.size (), gt.topology_changes.size () + 1) << name;
    EXPECT_EQ (totalGenus (s.frames[0]), 0) << name;
    EXPECT_EQ (totalGenus (s.frames[s.frames.size () - 1]), 0) << name;
    for (int f = contact.hold_begin; f <= contact.hold_end; ++f)
    {
      EXPECT_EQ (s.frames[f].topology ().componentCount (), 1) << name << " frame " << f;
      EXPECT_EQ (totalGenus (s.frames[f]), 1) << name << " frame " << f;
      expectCleanClosedSurface (s.frames[f], name + " contact frame " + std::to_string (f));
    }
  }
}

TEST (ArticulatedBodyGenerator, EveryPresetMakesItsContactOnEverySeed)
{
  // Motions alone, at the default resolution and the accuracy runs' lengths: a contact that the
  // chain can reach in few poses fails whole sequences. The contacts were placed on seeds 900-939.
  for (const std::string& name : presetNames ())
    for (const int frames : {40, 60})
      for (std::uint64_t seed = 1; seed <= 10; ++seed)
      {
        ArticulatedBodyGenerator generator;
        generator.setPreset (name);
        generator.setFrameCount (frames);
        generator.setSeed (seed);
        generator.setContact (true);
        BodyMotion motion;
        EXPECT_NO_THROW (generator.generateMotion (motion)) << name << ", " << frames << " frames, seed " << seed;
        EXPECT_TRUE (motion.contact) << name << ", " << frames << " frames, seed " << seed;
      }
}

TEST (ArticulatedBodyGenerator, TheSequenceStartsFromTheMotionAlone)
{
  ArticulatedBodyGenerator generator;
  generator.setPreset ("quadruped");
  generator.setFrameCount (16);
  generator.setSeed (7);
  generator.setContact (true);
  generator.setResolution (kResolution);
  BodyMotion motion;
  generator.generateMotion (motion);
  SyntheticSequence sequence;
  generator.generate (sequence);
  ASSERT_EQ (sequence.motion.attempts, motion.attempts);  // the first motion's surfaces passed
  ASSERT_EQ (sequence.motion.poses.size (), motion.poses.size ());
  for (std::size_t f = 0; f < motion.poses.size (); ++f)
    EXPECT_EQ (sequence.motion.poses[f].angles, motion.poses[f].angles) << "frame " << f;
  ASSERT_TRUE (sequence.motion.contact && motion.contact);
  EXPECT_EQ (sequence.motion.contact->hold_begin, motion.contact->hold_begin);
  generator.setResolution (4);
  EXPECT_THROW (generator.generateMotion (motion), KinematicsException);
}

TEST (ArticulatedBodyGenerator, FixedConnectivityKeepsVerticesAndFaces)
{
  const SyntheticSequence s = generate ("human", 5, 10, false, 0.0, true);
  ASSERT_EQ (s.frames.size (), 5);
  EXPECT_TRUE (s.frames.sharesConnectivity ());
  for (int f = 1; f < 5; ++f)
  {
    EXPECT_EQ (s.frames[f].vertexCount (), s.frames[0].vertexCount ());
    EXPECT_EQ (s.frames[f].faces (), s.frames[0].faces ());
    EXPECT_EQ (s.labels[f], s.labels[0]);
    EXPECT_GT ((s.frames[f].vertices () - s.frames[0].vertices ()).rowwise ().norm ().maxCoeff (), 0.05);
  }
  EXPECT_TRUE (s.ground_truth.topology_changes.empty ());
  expectCleanClosedSurface (s.frames[0], "template");
  EXPECT_EQ (totalGenus (s.frames[0]), 0);
  // The skin follows the bones: joints stay inside it.
  for (int f = 0; f < 5; ++f)
    for (int j = 0; j < s.ground_truth.jointCount (); ++j)
      EXPECT_GT (windingNumber (s.frames[f], *s.ground_truth.positions[f][j]), 0.5)
          << "frame " << f << " joint " << s.ground_truth.joints[j].name;
}

TEST (ArticulatedBodyGenerator, NoiseMovesVerticesByTheAskedFractionOfTheDiagonal)
{
  const double noise = 0.004;
  const SyntheticSequence clean = generate ("quadruped", 3, 12);
  const SyntheticSequence noisy = generate ("quadruped", 3, 12, false, noise);
  const double diagonal = clean.frames[0].boundingBoxDiagonal ();
  for (int f = 0; f < 3; ++f)
  {
    ASSERT_EQ (noisy.frames[f].faces (), clean.frames[f].faces ());
    const Vertices delta = noisy.frames[f].vertices () - clean.frames[f].vertices ();
    const double rms = std::sqrt (delta.rowwise ().squaredNorm ().mean ());
    EXPECT_NEAR (rms / diagonal, noise, 0.1 * noise) << "frame " << f;
  }
  EXPECT_NE (noisy.frames[0].vertices (), generate ("quadruped", 3, 13, false, noise).frames[0].vertices ());
}

TEST (ArticulatedBodyGenerator, UserBodiesWork)
{
  // A finger: a palm block and three phalanges.
  BodyModel finger;
  finger.name = "finger";
  finger.joints.push_back ({"palm", -1, {0, 0, 0}, {}, {}});
  finger.joints.push_back ({"knuckle", 0, {0, 0.3, 0}, {0.12, 0.09}, {}});
  finger.joints.push_back ({"middle", 1, {0, 0.6, 0}, {0.09, 0.08}, {}});
  finger.joints.push_back ({"tip", 2, {0, 0.85, 0}, {0.08, 0.07}, {}});
  JointDof bend;
  bend.axis = Eigen::Vector3d::UnitX ();
  bend.lower = 0.0;
  bend.upper = 1.2;
  bend.motion_lower = 0.0;
  bend.motion_upper = 0.9;
  finger.joints[1].dofs.push_back (bend);
  finger.joints[2].dofs.push_back (bend);
  ArticulatedBodyGenerator generator;
  generator.setBody (finger);
  generator.setFrameCount (6);
  generator.setResolution (48);
  SyntheticSequence s;
  generator.generate (s);
  EXPECT_EQ (s.ground_truth.jointCount (), 4);
  EXPECT_EQ (s.ground_truth.articulated, (std::vector<bool>{false, true, true, false}));
  for (int f = 0; f < 6; ++f)
  {
    EXPECT_EQ (s.frames[f].topology ().componentCount (), 1);
    EXPECT_EQ (totalGenus (s.frames[f]), 0);
  }
  finger.joints[3].dofs.push_back (bend);  // a tip may not bend
  generator.setBody (finger);
  EXPECT_THROW (generator.generate (s), KinematicsException);
}

TEST (ArticulatedBodyGenerator, BadSettingsThrowWithAReason)
{
  ArticulatedBodyGenerator generator;
  SyntheticSequence s;
  EXPECT_THROW (generator.setPreset ("dragon"), KinematicsException);
  generator.setFrameCount (0);
  EXPECT_THROW (generator.generate (s), KinematicsException);
  generator.setFrameCount (3);
  generator.setNoise (-0.1);
  EXPECT_THROW (generator.generate (s), KinematicsException);
  generator.setNoise (0.0);
  generator.setResolution (20);
  try
  {
    generator.generate (s);
    FAIL () << "a resolution too coarse for the hands was accepted";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_THAT (e.what (), HasSubstr ("too coarse"));
  }
  generator.setResolution (kResolution);
  generator.setContact (true);
  EXPECT_THROW (generator.generate (s), KinematicsException);  // 3 frames cannot hold a contact
}
