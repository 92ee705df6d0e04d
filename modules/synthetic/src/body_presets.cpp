#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/body_presets.h>

#include <Eigen/Geometry>

#include <cmath>
#include <optional>
#include <utility>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace {

constexpr double
deg (double degrees)
{
  return degrees * M_PI / 180.0;
}

const Eigen::Vector3d kUp (0.0, 1.0, 0.0);
const Eigen::Vector3d kForward (0.0, 0.0, 1.0);

/** Builds a body joint by joint; degrees of freedom are given as "bend this child limb towards
  * that direction", so that mirrored limbs get mirrored axes without thinking about signs.
  */
class BodyBuilder
{
public:
  explicit BodyBuilder (std::string name) { body_.name = std::move (name); }

  int
  root (const std::string& name, const Eigen::Vector3d& position)
  {
    body_.joints.push_back ({name, -1, position, {}, {}});
    return 0;
  }

  int
  limb (const std::string& name, int parent, const Eigen::Vector3d& position, std::vector<double> radii)
  {
    body_.joints.push_back ({name, parent, position, std::move (radii), {}});
    return body_.jointCount () - 1;
  }

  /** A rotation at \a joint that bends the limb to \a child towards \a toward for positive angles. */
  void
  bend (int joint, int child, const Eigen::Vector3d& toward, double lower, double upper, double motion_lower,
        double motion_upper, std::optional<double> wave = std::nullopt)
  {
    const Eigen::Vector3d direction = body_.joints[child].rest_position - body_.joints[joint].rest_position;
    add (joint, direction.cross (toward).normalized (), lower, upper, motion_lower, motion_upper, wave);
  }

  /** A rotation at \a joint about the limb to \a child (its axis times \a sign). */
  void
  twist (int joint, int child, double sign, double lower, double upper, double motion_lower, double motion_upper)
  {
    const Eigen::Vector3d direction = body_.joints[child].rest_position - body_.joints[joint].rest_position;
    add (joint, sign * direction.normalized (), lower, upper, motion_lower, motion_upper, std::nullopt);
  }

  void
  contact (ContactTarget target)
  {
    body_.contacts.push_back (std::move (target));
  }

  const Eigen::Vector3d&
  at (int joint) const
  {
    return body_.joints[joint].rest_position;
  }

  BodyModel&
  body ()
  {
    return body_;
  }

private:
  void
  add (int joint, const Eigen::Vector3d& axis, double lower, double upper, double motion_lower, double motion_upper,
       std::optional<double> wave)
  {
    JointDof dof;
    dof.axis = axis;
    dof.lower = lower;
    dof.upper = upper;
    dof.motion_lower = motion_lower;
    dof.motion_upper = motion_upper;
    dof.wave_phase = wave;
    body_.joints[joint].dofs.push_back (dof);
  }

  BodyModel body_;
};

ContactTarget
makeContact (const BodyModel& body, const std::string& name, const std::string& effector,
             const std::string& chain_root, const std::string& target_bone, double position,
             const Eigen::Vector3d& direction)
{
  ContactTarget contact;
  contact.name = name;
  contact.effector = body.joint (effector);
  contact.chain_root = body.joint (chain_root);
  contact.target_bone = body.joint (target_bone);
  contact.target_position = position;
  contact.target_direction = direction.normalized ();
  return contact;
}

}  // namespace

BodyModel
makeHumanBody ()
{
  BodyBuilder b ("human");
  const int pelvis = b.root ("pelvis", {0.0, 0.95, 0.0});
  const int chest = b.limb ("chest", pelvis, {0.0, 1.37, 0.0}, {0.13, 0.115, 0.135});
  const int neck = b.limb ("neck", chest, {0.0, 1.53, 0.0}, {0.1, 0.055});
  const int head = b.limb ("head_top", neck, {0.0, 1.72, 0.01}, {0.05, 0.09, 0.095, 0.07});
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX ();
  b.bend (chest, neck, kForward, deg (-25), deg (45), deg (-10), deg (22));
  b.bend (chest, neck, x, deg (-25), deg (25), deg (-9), deg (9));
  b.twist (chest, neck, 1.0, deg (-40), deg (40), deg (-14), deg (14));
  b.bend (neck, head, kForward, deg (-40), deg (50), deg (-18), deg (28));
  b.bend (neck, head, x, deg (-30), deg (30), deg (-12), deg (12));
  b.twist (neck, head, 1.0, deg (-70), deg (70), deg (-30), deg (30));
  for (const double s : {1.0, -1.0})
  {
    const std::string side = s > 0 ? "left_" : "right_";
    const Eigen::Vector3d lateral (s, 0.0, 0.0);
    // Arms hang in an A-pose, 25 degrees from the body, so that they stay clear of the torso.
    const Eigen::Vector3d arm (s * std::sin (deg (25)), -std::cos (deg (25)), 0.0);
    const int shoulder = b.limb (side + "shoulder", chest, {s * 0.2, 1.41, 0.0}, {0.09, 0.06});
    const int elbow = b.limb (side + "elbow", shoulder, b.at (shoulder) + 0.29 * arm, {0.055, 0.042});
    const int wrist = b.limb (side + "wrist", elbow, b.at (elbow) + 0.26 * arm, {0.042, 0.033});
    const int hand = b.limb (side + "hand", wrist, b.at (wrist) + 0.16 * arm, {0.034, 0.042, 0.034});
    const double arm_phase = s > 0 ? M_PI : 0.0;  // arms swing against the legs
    b.bend (shoulder, elbow, lateral, deg (-20), deg (150), deg (0), deg (50));
    b.bend (shoulder, elbow, kForward, deg (-50), deg (160), deg (-28), deg (45), arm_phase);
    b.twist (shoulder, elbow, s, deg (-90), deg (90), deg (-15), deg (15));
    b.bend (elbow, wrist, kForward, deg (0), deg (145), deg (10), deg (100));
    b.bend (wrist, hand, kForward, deg (-70), deg (70), deg (-30), deg (40));
    b.bend (wrist, hand, lateral, deg (-25), deg (25), deg (-12), deg (12));

    const Eigen::Vector3d leg (s * std::sin (deg (3)), -std::cos (deg (3)), 0.0);
    const int hip = b.limb (side + "hip", pelvis, {s * 0.13, 0.87, 0.0}, {0.11, 0.082});
    const int knee = b.limb (side + "knee", hip, b.at (hip) + 0.43 * leg, {0.08, 0.05});
    const int ankle = b.limb (side + "ankle", knee, b.at (knee) + 0.40 * leg, {0.05, 0.036});
    const int foot = b.limb (side + "foot", ankle, b.at (ankle) + Eigen::Vector3d (s * 0.01, -0.015, 0.16),
                             {0.04, 0.038, 0.03});
    const double leg_phase = s > 0 ? 0.0 : M_PI;
    b.bend (hip, knee, kForward, deg (-30), deg (110), deg (-25), deg (38), leg_phase);
    b.bend (hip, knee, lateral, deg (-10), deg (45), deg (-2), deg (22));
    b.bend (knee, ankle, -kForward, deg (0), deg (135), deg (5), deg (70), leg_phase + M_PI / 2.0);
    b.bend (ankle, foot, kUp, deg (-45), deg (30), deg (-20), deg (20));
  }
  BodyModel& body = b.body ();
  body.blend = 0.012;
  body.min_clearance = 0.04;
  body.root_sway = 0.04;
  body.root_turn = deg (20);
  body.contacts.push_back (makeContact (body, "right hand on right hip", "right_hand", "right_shoulder", "chest",
                                        0.12, {-1.0, 0.0, 0.3}));
  body.contacts.push_back (makeContact (body, "left hand on head", "left_hand", "left_shoulder", "head_top", 0.55,
                                        {1.0, 0.0, 0.3}));
  return body;
}

BodyModel
makeQuadrupedBody ()
{
  BodyBuilder b ("quadruped");
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX ();
  const int pelvis = b.root ("pelvis", {0.0, 0.55, -0.32});
  const int chest = b.limb ("chest", pelvis, {0.0, 0.58, 0.3}, {0.14, 0.13, 0.15});
  const int neck_base = b.limb ("neck_base", chest, {0.0, 0.66, 0.42}, {0.12, 0.09});
  const int head = b.limb ("head", neck_base, {0.0, 0.86, 0.56}, {0.085, 0.075});
  const int nose = b.limb ("nose", head, {0.0, 0.8, 0.8}, {0.09, 0.075, 0.045});
  const int tail_base = b.limb ("tail_base", pelvis, {0.0, 0.64, -0.53}, {0.09, 0.05});
  const int tail_1 = b.limb ("tail_1", tail_base, {0.0, 0.66, -0.68}, {0.048, 0.042});
  const int tail_2 = b.limb ("tail_2", tail_1, {0.0, 0.65, -0.83}, {0.042, 0.037});
  const int tail_tip = b.limb ("tail_tip", tail_2, {0.0, 0.61, -0.98}, {0.037, 0.032});
  b.bend (chest, neck_base, kUp, deg (-25), deg (25), deg (-8), deg (12));
  b.bend (chest, neck_base, x, deg (-20), deg (20), deg (-8), deg (8));
  b.bend (neck_base, head, kUp, deg (-60), deg (45), deg (-25), deg (20));
  b.bend (neck_base, head, x, deg (-80), deg (80), deg (-20), deg (20));
  b.bend (head, nose, -kUp, deg (-30), deg (40), deg (-15), deg (25));
  b.bend (head, nose, x, deg (-70), deg (70), 0.0, 0.0);
  // The tail wags: a lateral wave along its three segments.
  b.bend (tail_base, tail_1, kUp, deg (-80), deg (70), deg (-20), deg (25));
  b.bend (tail_base, tail_1, x, deg (-80), deg (80), deg (-30), deg (30), 0.0);
  b.bend (tail_1, tail_2, kUp, deg (-80), deg (80), deg (-15), deg (15));
  b.bend (tail_1, tail_2, x, deg (-80), deg (80), deg (-25), deg (25), deg (-60));
  b.bend (tail_2, tail_tip, kUp, deg (-80), deg (80), deg (-15), deg (15));
  b.bend (tail_2, tail_tip, x, deg (-80), deg (80), deg (-25), deg (25), deg (-120));
  for (const double s : {1.0, -1.0})
  {
    const std::string side = s > 0 ? "left_" : "right_";
    const Eigen::Vector3d lateral (s, 0.0, 0.0);
    // Trot: diagonal legs move together.
    const double front_phase = s > 0 ? 0.0 : M_PI;
    const double hind_phase = s > 0 ? M_PI : 0.0;
    // The scapula runs down and forward from the spine, the pelvis down and back, so that the
    // legs' swing bends them against it.
    const int shoulder = b.limb (side + "front_shoulder", chest, {s * 0.12, 0.44, 0.40}, {0.1, 0.065});
    const int elbow = b.limb (side + "front_elbow", shoulder, {s * 0.12, 0.27, 0.36}, {0.06, 0.045});
    const int wrist = b.limb (side + "front_wrist", elbow, {s * 0.12, 0.10, 0.38}, {0.045, 0.036});
    const int front_paw = b.limb (side + "front_paw", wrist, {s * 0.12, 0.035, 0.46}, {0.04, 0.035});
    b.bend (shoulder, elbow, kForward, deg (-50), deg (50), deg (-25), deg (25), front_phase);
    b.bend (shoulder, elbow, lateral, deg (-10), deg (30), deg (-1), deg (10));
    b.bend (elbow, wrist, -kForward, deg (-20), deg (100), deg (0), deg (45), front_phase + M_PI / 2.0);
    b.bend (wrist, front_paw, kUp, deg (-40), deg (40), deg (-20), deg (20));
    const int hip = b.limb (side + "hind_hip", pelvis, {s * 0.12, 0.45, -0.42}, {0.11, 0.07});
    const int knee = b.limb (side + "hind_knee", hip, {s * 0.12, 0.28, -0.34}, {0.065, 0.045});
    const int hock = b.limb (side + "hind_hock", knee, {s * 0.12, 0.12, -0.45}, {0.045, 0.036});
    const int hind_paw = b.limb (side + "hind_paw", hock, {s * 0.12, 0.035, -0.39}, {0.04, 0.035});
    b.bend (hip, knee, kForward, deg (-50), deg (40), deg (-25), deg (12), hind_phase);  // knees stay off the belly
    b.bend (hip, knee, lateral, deg (-10), deg (30), deg (-1), deg (10));
    b.bend (knee, hock, -kForward, deg (-30), deg (90), deg (-5), deg (40), hind_phase + M_PI / 2.0);
    b.bend (hock, hind_paw, kUp, deg (-40), deg (40), deg (-20), deg (20));
  }
  BodyModel& body = b.body ();
  body.blend = 0.012;
  body.min_clearance = 0.04;
  body.root_sway = 0.03;
  body.root_turn = deg (12);
  // The tail touches the back of the thigh high up, where it reaches without curling round the
  // haunch: at mid-thigh from behind and above, the tail's middle ran into the haunch in most
  // poses, and 13 of 20 seeds of 60 frames found no contact.
  body.contacts.push_back (makeContact (body, "tail on left hind thigh", "tail_tip", "tail_base", "left_hind_knee", 0.35,
                                        {0.3, 0.0, -1.0}));
  return body;
}

BodyModel
makeOctopusBody ()
{
  BodyBuilder b ("octopus");
  const int centre = b.root ("centre", {0.0, 0.5, 0.0});
  b.limb ("mantle_top", centre, {0.0, 1.1, -0.08}, {0.3, 0.33, 0.27, 0.12});
  for (int k = 0; k < 8; ++k)
  {
    const std::string arm = "arm_" + std::to_string (k) + "_";
    const double angle = (k + 0.5) * deg (45);
    const Eigen::Vector3d radial (std::cos (angle), 0.0, std::sin (angle));
    const Eigen::Vector3d tangent (-std::sin (angle), 0.0, std::cos (angle));
    // Arms leave the mantle 15 degrees below the horizontal.
    const Eigen::Vector3d out = (radial * std::cos (deg (15)) - kUp * std::sin (deg (15))).normalized ();
    // The movable arm starts at the mantle's surface, where neighbours are well apart.
    const int base = b.limb (arm + "base", centre, b.at (centre) + 0.32 * radial - 0.06 * kUp, {0.05, 0.065});
    const int j1 = b.limb (arm + "joint_1", base, b.at (base) + 0.33 * out, {0.065, 0.058});
    const int j2 = b.limb (arm + "joint_2", j1, b.at (j1) + 0.30 * out, {0.058, 0.047});
    const int tip = b.limb (arm + "tip", j2, b.at (j2) + 0.27 * out, {0.047, 0.036});
    // The curl travels along each arm and around the body; free motion keeps every arm in its
    // own vertical plane (so neighbours never meet), contacts may swing them sideways.
    const double phase = k * deg (45);
    b.bend (base, j1, -kUp, deg (-50), deg (60), deg (-20), deg (25), phase);
    b.bend (base, j1, tangent, deg (-35), deg (35), 0.0, 0.0);
    b.bend (j1, j2, -kUp, deg (-50), deg (70), deg (-18), deg (30), phase - deg (40));
    b.bend (j1, j2, tangent, deg (-45), deg (45), 0.0, 0.0);
    b.bend (j2, tip, -kUp, deg (-50), deg (80), deg (-18), deg (35), phase - deg (80));
    b.bend (j2, tip, tangent, deg (-45), deg (45), 0.0, 0.0);
  }
  BodyModel& body = b.body ();
  body.blend = 0.012;
  body.min_clearance = 0.04;
  body.root_sway = 0.05;
  body.root_turn = deg (15);
  const double angle1 = 1.5 * deg (45);
  body.contacts.push_back (makeContact (body, "arm 0 touches arm 1", "arm_0_tip", "arm_0_base", "arm_1_joint_2",
                                        0.6, {std::sin (angle1), 0.0, -std::cos (angle1)}));
  return body;
}

BodyModel
makeSnakeBody ()
{
  BodyBuilder b ("snake");
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX ();
  const std::vector<std::vector<double>> radii = {{0.035, 0.045}, {0.045, 0.055}, {0.055, 0.062},
                                                  {0.062, 0.066}, {0.066, 0.066}, {0.066, 0.064},
                                                  {0.064, 0.06},  {0.06, 0.075, 0.045}};
  int previous = b.root ("tail_tip", {0.0, 0.075, -1.0});
  std::vector<int> chain{previous};
  for (int k = 1; k <= 8; ++k)
  {
    const std::string name = k < 8 ? "segment_" + std::to_string (k) : "head_tip";
    previous = b.limb (name, previous, {0.0, 0.075, -1.0 + 0.25 * k}, radii[k - 1]);
    chain.push_back (previous);
  }
  for (int k = 1; k <= 7; ++k)
  {
    // A lateral wave of four segments' length travels from the head to the tail.
    b.bend (chain[k], chain[k + 1], x, deg (-70), deg (70), deg (-24), deg (24), -k * deg (90));
    b.bend (chain[k], chain[k + 1], kUp, deg (-30), deg (30), deg (-6), deg (9));
  }
  BodyModel& body = b.body ();
  body.blend = 0.01;
  body.min_clearance = 0.04;
  body.root_sway = 0.05;
  body.root_turn = deg (10);
  body.contacts.push_back (
      makeContact (body, "head bites tail", "head_tip", "segment_1", "segment_1", 0.5, {1.0, 0.0, 0.0}));
  return body;
}

std::vector<std::string>
presetNames ()
{
  return {"human", "quadruped", "octopus", "snake"};
}

BodyModel
makePresetBody (const std::string& name)
{
  if (name == "human")
    return makeHumanBody ();
  if (name == "quadruped")
    return makeQuadrupedBody ();
  if (name == "octopus")
    return makeOctopusBody ();
  if (name == "snake")
    return makeSnakeBody ();
  throw KinematicsException ("unknown body preset '" + name + "' (known: human, quadruped, octopus, snake)");
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
