#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/motion_generator.h>

#include "clearance.h"
#include "random.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double
smoothstep (double x)
{
  x = std::clamp (x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

/** One sinusoid of a joint-angle curve; frequency in cycles per sequence. */
struct Oscillator
{
  double amplitude;
  double frequency;
  double phase;
};

double
evaluate (const std::vector<Oscillator>& terms, double tau)
{
  double value = 0.0;
  for (const Oscillator& term : terms)
    value += term.amplitude * std::sin (kTwoPi * term.frequency * tau + term.phase);
  return value;
}

double
sequenceTime (int f, int frames)
{
  return frames > 1 ? static_cast<double> (f) / (frames - 1) : 0.0;
}

/** Sum of sinusoids divided by the sum of amplitudes: a smooth curve in [-1, 1]. */
std::vector<double>
boundedCurve (detail::Random& random, int frames)
{
  const std::vector<Oscillator> terms = {{1.0, random.uniform (0.5, 1.5), random.uniform (0.0, kTwoPi)},
                                         {0.4, random.uniform (1.0, 3.0), random.uniform (0.0, kTwoPi)}};
  std::vector<double> curve (frames);
  for (int f = 0; f < frames; ++f)
    curve[f] = evaluate (terms, sequenceTime (f, frames)) / 1.4;
  return curve;
}

/** Free motion: every degree of freedom sweeps its motion range end to end, the root sways and
  * turns a little.
  */
std::vector<BodyPose>
freeMotion (const BodyModel& body, int frames, detail::Random& random)
{
  std::vector<BodyPose> poses (frames, restPose (body));
  const double wave_frequency = random.uniform (1.0, 2.0);
  const double wave_phase = random.uniform (0.0, kTwoPi);
  for (int j = 0; j < body.jointCount (); ++j)
    for (std::size_t k = 0; k < body.joints[j].dofs.size (); ++k)
    {
      const JointDof& dof = body.joints[j].dofs[k];
      std::vector<Oscillator> terms;
      if (dof.wave_phase)
        terms.push_back ({1.0, wave_frequency, wave_phase + *dof.wave_phase});
      else
        terms.push_back ({1.0, random.uniform (1.0, 2.0), random.uniform (0.0, kTwoPi)});
      for (int extra = 0; extra < 2; ++extra)
        terms.push_back ({random.uniform (0.15, 0.35), random.uniform (0.5, 3.0), random.uniform (0.0, kTwoPi)});
      std::vector<double> curve (frames);
      for (int f = 0; f < frames; ++f)
        curve[f] = evaluate (terms, sequenceTime (f, frames));
      const auto [lo, hi] = std::minmax_element (curve.begin (), curve.end ());
      const double low = *lo;
      const double range = *hi - *lo;
      for (int f = 0; f < frames; ++f)
      {
        // Rescaled so that the range is swept from end to end: every joint bends fully.
        const double u = range > 1e-12 ? (curve[f] - low) / range : 0.5;
        poses[f].angles[j][k] = dof.motion_lower + u * (dof.motion_upper - dof.motion_lower);
      }
    }
  const Eigen::Vector3d up = body.up.normalized ();
  const Eigen::Vector3d e1 = up.unitOrthogonal ();
  const Eigen::Vector3d e2 = up.cross (e1);
  const std::vector<double> sway1 = boundedCurve (random, frames);
  const std::vector<double> sway2 = boundedCurve (random, frames);
  const std::vector<double> bob = boundedCurve (random, frames);
  const std::vector<double> turn = boundedCurve (random, frames);
  for (int f = 0; f < frames; ++f)
  {
    poses[f].root_translation = body.root_sway * (sway1[f] * e1 + sway2[f] * e2 + 0.3 * bob[f] * up);
    poses[f].root_rotation = Eigen::AngleAxisd (body.root_turn * turn[f], up).toRotationMatrix ();
  }
  return poses;
}

/** A degree of freedom that inverse kinematics may move. */
struct ChainDof
{
  int joint;
  int dof;
  double lower;
  double upper;
};

std::vector<ChainDof>
chainDofs (const BodyModel& body, const ContactTarget& contact)
{
  std::vector<ChainDof> chain;
  for (int j = body.joints[contact.effector].parent; j >= 0; j = body.joints[j].parent)
  {
    for (std::size_t k = 0; k < body.joints[j].dofs.size (); ++k)
      chain.push_back ({j, static_cast<int> (k), body.joints[j].dofs[k].lower, body.joints[j].dofs[k].upper});
    if (j == contact.chain_root)
      break;
  }
  return chain;
}

Eigen::VectorXd
chainAngles (const BodyPose& pose, const std::vector<ChainDof>& chain)
{
  Eigen::VectorXd angles (static_cast<Eigen::Index> (chain.size ()));
  for (std::size_t i = 0; i < chain.size (); ++i)
    angles[static_cast<Eigen::Index> (i)] = pose.angles[chain[i].joint][chain[i].dof];
  return angles;
}

void
setChainAngles (BodyPose& pose, const std::vector<ChainDof>& chain, const Eigen::VectorXd& angles)
{
  for (std::size_t i = 0; i < chain.size (); ++i)
    pose.angles[chain[i].joint][chain[i].dof] =
        std::clamp (angles[static_cast<Eigen::Index> (i)], chain[i].lower, chain[i].upper);
}

/** Where the effector's end-sphere centre must be in \a posed, and the contact zone. */
struct ContactGoal
{
  Eigen::Vector3d target;
  detail::ClearanceChecker::Zone zone;
};

ContactGoal
contactGoal (const BodyModel& body, const ContactTarget& contact, const PosedBody& posed, double cell,
             double clearance)
{
  const int b = contact.target_bone;
  const int p = body.joints[b].parent;
  const Eigen::Vector3d a = body.joints[p].rest_position;
  const Eigen::Vector3d axis = body.joints[b].rest_position - a;
  Eigen::Vector3d side = contact.target_direction - contact.target_direction.dot (axis.normalized ()) * axis.normalized ();
  if (side.norm () < 1e-9)
    side = axis.unitOrthogonal ();
  side.normalize ();
  const double t = contact.target_position;
  const double target_radius = body.boneRadius (b, t);
  const double effector_radius = body.joints[contact.effector].radii.back ();
  // Sink the end sphere so that its centre is inside the touched limb, by at least half a cell.
  const double overlap = std::max (contact.overlap * effector_radius, effector_radius + 0.5 * cell);
  const Eigen::Vector3d rest_target = a + t * axis + side * (target_radius + effector_radius - overlap);
  ContactGoal goal;
  goal.target = posed.transforms[p] * rest_target;
  goal.zone.center = goal.target;
  goal.zone.radius = 1.5 * (effector_radius + target_radius) + clearance;
  return goal;
}

/** Damped least squares (Levenberg-Marquardt) on the chain's angles within their limits, from
  * the angles in \a pose. Returns the remaining distance of the effector to \a target.
  */
double
solveInverseKinematics (const BodyModel& body, BodyPose& pose, const std::vector<ChainDof>& chain,
                        int effector, const Eigen::Vector3d& target, double tolerance, double reach)
{
  const auto effectorAt = [&] (const BodyPose& p) { return poseBody (body, p).positions[effector]; };
  Eigen::VectorXd angles = chainAngles (pose, chain);
  Eigen::Vector3d error = target - effectorAt (pose);
  double lambda = 0.05 * reach;
  const Eigen::Index n = angles.size ();
  for (int iteration = 0; iteration < 120 && error.norm () > tolerance; ++iteration)
  {
    Eigen::MatrixXd jacobian (3, n);
    const Eigen::Vector3d current = target - error;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      BodyPose probe = pose;
      Eigen::VectorXd shifted = angles;
      const double step = angles[i] + 1e-6 <= chain[i].upper ? 1e-6 : -1e-6;
      shifted[i] += step;
      setChainAngles (probe, chain, shifted);
      jacobian.col (i) = (effectorAt (probe) - current) / step;
    }
    const Eigen::Matrix3d system = jacobian * jacobian.transpose () + lambda * lambda * Eigen::Matrix3d::Identity ();
    Eigen::VectorXd delta = jacobian.transpose () * system.ldlt ().solve (error);
    const double largest = delta.cwiseAbs ().maxCoeff ();
    if (largest > 0.3)
      delta *= 0.3 / largest;
    BodyPose trial = pose;
    setChainAngles (trial, chain, angles + delta);
    const Eigen::Vector3d trial_error = target - effectorAt (trial);
    if (trial_error.norm () < error.norm ())
    {
      pose = trial;
      angles = chainAngles (pose, chain);
      error = trial_error;
      lambda = std::max (0.5 * lambda, 1e-4 * reach);
    }
    else
    {
      lambda *= 4.0;
      if (lambda > 100.0 * reach)
        break;
    }
  }
  return error.norm ();
}

/** Total length of the chain from its root to the effector: the scale of the IK problem. */
double
chainReach (const BodyModel& body, const ContactTarget& contact)
{
  double reach = 0.0;
  for (int j = contact.effector; j != contact.chain_root; j = body.joints[j].parent)
    reach += body.boneLength (j);
  return reach;
}

ContactSchedule
drawSchedule (int frames, detail::Random& random)
{
  const int ramp = std::max (2, static_cast<int> (std::lround (0.12 * frames)));
  const int hold = std::max (2, static_cast<int> (std::lround (0.25 * frames)));
  const int span = 2 * ramp + hold - 1;  // approach_begin .. release_end
  const int latest = frames - 2 - span;  // keep free frames at both ends
  const int centre = latest / 2 + 1;
  const int jitter = static_cast<int> (std::lround (random.uniform (-0.1, 0.1) * frames));
  ContactSchedule schedule;
  schedule.approach_begin = std::clamp (centre + jitter, 1, std::max (1, latest + 1));
  schedule.hold_begin = schedule.approach_begin + ramp;
  schedule.hold_end = schedule.hold_begin + hold - 1;
  schedule.release_end = schedule.hold_end + ramp;
  return schedule;
}

/** The degrees of freedom that move the target limb but not the effector's chain: those of the
  * joints from the target limb's parent up to, not including, the first joint above both.
  */
std::vector<ChainDof>
targetCarriers (const BodyModel& body, const ContactTarget& contact)
{
  std::vector<ChainDof> carriers;
  for (int j = body.joints[contact.target_bone].parent; j >= 0 && !body.isInSubtree (contact.chain_root, j);
       j = body.joints[j].parent)
    for (std::size_t k = 0; k < body.joints[j].dofs.size (); ++k)
      carriers.push_back ({j, static_cast<int> (k), body.joints[j].dofs[k].lower, body.joints[j].dofs[k].upper});
  return carriers;
}

/** Blends the chain from \a free into \a contact by \a weight. */
BodyPose
blendChain (const BodyPose& free, const BodyPose& contact, const std::vector<ChainDof>& chain, double weight)
{
  BodyPose pose = free;
  for (const ChainDof& c : chain)
    pose.angles[c.joint][c.dof] = (1.0 - weight) * free.angles[c.joint][c.dof] + weight * contact.angles[c.joint][c.dof];
  return pose;
}

/** Adds the contact to \a poses; returns why it failed, or an empty string. */
std::string
addContact (const BodyModel& body, const ContactTarget& contact, const ContactSchedule& schedule,
            const detail::ClearanceChecker& checker, double cell, std::vector<BodyPose>& poses,
            detail::Random& random)
{
  const std::vector<ChainDof> chain = chainDofs (body, contact);
  if (chain.empty ())
    return "the contact's chain has no degree of freedom";
  // The limbs that carry the target hold still while they are touched (a leg stops swinging
  // while the tail rests on it): the target chain is blended towards its pose at the first
  // contact frame, the same way the effector's chain is blended into contact.
  const std::vector<ChainDof> carriers = targetCarriers (body, contact);
  const BodyPose held = poses[schedule.hold_begin];
  for (int f = schedule.approach_begin + 1; f < schedule.release_end; ++f)
    poses[f] = blendChain (poses[f], held, carriers, schedule.weight (f));

  const double reach = chainReach (body, contact);
  const double effector_radius = body.joints[contact.effector].radii.back ();
  const double tolerance = 0.02 * effector_radius;
  const auto goalAt = [&] (int f) {
    return contactGoal (body, contact, poseBody (body, poses[f]), cell, checker.clearance ());
  };

  // The first contact frame: several starting points, keep the reached pose with the most room.
  const int first = schedule.hold_begin;
  const ContactGoal goal = goalAt (first);
  std::vector<BodyPose> starts;
  if (!contact.hint.empty ())
  {
    BodyPose hinted = poses[first];
    for (const ChainDof& c : chain)
      if (!contact.hint[c.joint].empty ())
        hinted.angles[c.joint][c.dof] = std::clamp (contact.hint[c.joint][c.dof], c.lower, c.upper);
    starts.push_back (hinted);
  }
  starts.push_back (poses[first]);
  for (int s = 0; s < 40; ++s)
  {
    BodyPose start = poses[first];
    for (const ChainDof& c : chain)
      start.angles[c.joint][c.dof] = random.uniform (c.lower, c.upper);
    starts.push_back (start);
  }
  const Eigen::VectorXd free_angles = chainAngles (poses[first], chain);
  bool found = false;
  BodyPose best;
  double best_room = -std::numeric_limits<double>::infinity ();
  double best_distance = std::numeric_limits<double>::infinity ();
  for (BodyPose& start : starts)
  {
    if (solveInverseKinematics (body, start, chain, contact.effector, goal.target, tolerance, reach) > tolerance)
      continue;
    const double margin = checker.margin (poseBody (body, start), &goal.zone);
    if (margin < 0.0)
      continue;
    // More room is better up to one clearance; beyond that, the pose nearest the free one.
    const double room = std::min (margin, checker.clearance ());
    const double distance = (chainAngles (start, chain) - free_angles).norm ();
    if (room > best_room + 1e-12 || (room >= best_room - 1e-12 && distance < best_distance))
    {
      found = true;
      best = start;
      best_room = room;
      best_distance = distance;
    }
  }
  if (!found)
    return "no pose of the chain reached the target without touching other limbs in frame " + std::to_string (first);

  // Follow the moving target frame by frame, from the first contact frame outwards.
  std::vector<BodyPose> solved (poses.size ());
  solved[first] = best;
  const auto track = [&] (int f, const BodyPose& previous) {
    BodyPose pose = poses[f];
    for (const ChainDof& c : chain)
      pose.angles[c.joint][c.dof] = previous.angles[c.joint][c.dof];
    const double residual =
        solveInverseKinematics (body, pose, chain, contact.effector, goalAt (f).target, tolerance, reach);
    solved[f] = pose;
    return residual;
  };
  for (int f = first + 1; f < schedule.release_end; ++f)
    if (track (f, solved[f - 1]) > tolerance && schedule.holds (f))
      return "the chain lost the moving target in frame " + std::to_string (f);
  for (int f = first - 1; f > schedule.approach_begin; --f)
    track (f, solved[f + 1]);
  for (int f = schedule.approach_begin + 1; f < schedule.release_end; ++f)
    poses[f] = blendChain (poses[f], solved[f], chain, schedule.weight (f));
  return std::string ();
}

}  // namespace

double
ContactSchedule::weight (int f) const
{
  if (f <= approach_begin || f >= release_end)
    return 0.0;
  if (f < hold_begin)
    return smoothstep (static_cast<double> (f - approach_begin) / (hold_begin - approach_begin));
  if (f <= hold_end)
    return 1.0;
  return smoothstep (static_cast<double> (release_end - f) / (release_end - hold_end));
}

void
MotionGenerator::generate (BodyMotion& motion) const
{
  body_.validate ();
  if (frames_ < 1)
    throw KinematicsException ("the motion needs at least one frame, not " + std::to_string (frames_));
  if (contact_ && frames_ < 8)
    throw KinematicsException ("a contact needs at least 8 frames (approach, touch, release), not " +
                               std::to_string (frames_));
  if (contact_ && body_.contacts.empty ())
    throw KinematicsException ("body '" + body_.name + "' defines no contact");
  if (contact_target_ < -1 || contact_target_ >= static_cast<int> (body_.contacts.size ()))
    throw KinematicsException ("body '" + body_.name + "' has no contact " + std::to_string (contact_target_));
  if (max_attempts_ < 1 || first_attempt_ < 0)
    throw KinematicsException ("the motion generator needs max attempts >= 1 and a first attempt >= 0");

  const double clearance = std::max (clearance_, body_.min_clearance);
  const detail::ClearanceChecker checker (body_, clearance);
  int target = contact_target_;
  if (contact_ && target < 0)
  {
    detail::Random choose (seed_, "contact-target");
    target = choose.index (static_cast<int> (body_.contacts.size ()));
  }

  std::string problem;
  for (int attempt = first_attempt_; attempt < first_attempt_ + max_attempts_; ++attempt)
  {
    detail::Random random (seed_, "motion", static_cast<std::uint64_t> (attempt));
    std::vector<BodyPose> poses = freeMotion (body_, frames_, random);
    std::optional<ContactSchedule> schedule;
    if (contact_)
    {
      schedule = drawSchedule (frames_, random);
      schedule->target = target;
      problem = addContact (body_, body_.contacts[target], *schedule, checker, cell_, poses, random);
      if (!problem.empty ())
        continue;
    }
    bool clear = true;
    for (int f = 0; f < frames_ && clear; ++f)
    {
      const PosedBody posed = poseBody (body_, poses[f]);
      detail::ClearanceChecker::Closest closest;
      if (schedule && schedule->weight (f) > 0.0)
      {
        const ContactGoal goal = contactGoal (body_, body_.contacts[target], posed, cell_, clearance);
        closest = checker.closest (posed, &goal.zone);
      }
      else
        closest = checker.closest (posed);
      clear = closest.margin >= 0.0;
      if (!clear)
        problem = "e.g. limbs '" + body_.joints[closest.limb_a].name + "' and '" + body_.joints[closest.limb_b].name +
                  "' came " + std::to_string (closest.margin + clearance) + " close in frame " + std::to_string (f);
    }
    if (!clear)
      continue;
    motion.poses = std::move (poses);
    motion.contact = schedule;
    motion.attempts = attempt - first_attempt_ + 1;
    motion.clearance = clearance;
    return;
  }
  throw KinematicsException ("body '" + body_.name + "': no motion out of " + std::to_string (max_attempts_) +
                             " kept its limbs " + std::to_string (clearance) + " apart" +
                             (contact_ ? " while making contact '" + body_.contacts[target].name + "'" : std::string ()) +
                             " (" + problem + "); widen the body's limb spacing or narrow its motion ranges");
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
