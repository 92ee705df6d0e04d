#pragma once

#include <pcl/kinematics/synthetic/body_model.h>
#include <pcl/kinematics/synthetic/body_pose.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief When a contact happens: the effector approaches over [approach_begin, hold_begin],
  * touches during [hold_begin, hold_end] and leaves over [hold_end, release_end].
  */
struct ContactSchedule
{
  /** \brief Index of the contact in BodyModel::contacts. */
  int target = -1;
  /** \brief Last frame of free motion before the approach (weight 0). */
  int approach_begin = 0;
  /** \brief First frame of the contact (weight 1). */
  int hold_begin = 0;
  /** \brief Last frame of the contact (weight 1). */
  int hold_end = 0;
  /** \brief First frame of free motion after the release (weight 0). */
  int release_end = 0;

  /** \brief How far frame \a f has moved from free motion (0) to the contact pose (1),
    * a smoothstep during approach and release.
    */
  double
  weight (int f) const;

  /** \brief True while the effector touches the target. */
  bool
  holds (int f) const { return f >= hold_begin && f <= hold_end; }
};

/** \brief The poses of a generated motion, one per frame. */
struct BodyMotion
{
  /** \brief One pose per frame. */
  std::vector<BodyPose> poses;
  /** \brief The contact, when one was asked for. */
  std::optional<ContactSchedule> contact;
  /** \brief How many random motions were drawn until one was kept (1 = the first). */
  int attempts = 0;
  /** \brief The gap kept between limbs that are apart in the rest pose. */
  double clearance = 0.0;
};

/** \brief Smooth, reproducible joint-angle curves for a body, within its limits, with an
  * optional contact solved by inverse kinematics.
  *
  * Every degree of freedom follows a sum of three sinusoids (frequencies of 0.5 to 3 cycles per
  * sequence, random phases; degrees of freedom with a wave phase share the body's main rhythm),
  * rescaled so that it sweeps its motion range from end to end during the sequence. The root
  * sways and turns about the body's up direction. A drawn motion is kept only when limbs that
  * are apart in the rest pose stay at least the clearance apart in every frame; otherwise the
  * next one is drawn. With contact, the chain of the effector is blended from its free motion
  * into an inverse-kinematics pose that sinks the effector's end sphere into the target limb
  * and back out again (ContactSchedule).
  */
class MotionGenerator
{
public:
  using Ptr = std::shared_ptr<MotionGenerator>;
  using ConstPtr = std::shared_ptr<const MotionGenerator>;

  /** \brief A generator of 60 frames, seed 0, no contact. */
  MotionGenerator () = default;

  /** \brief The body to animate (copied). */
  void
  setBody (const BodyModel& body) { body_ = body; }

  /** \brief The body to animate. */
  const BodyModel&
  getBody () const { return body_; }

  /** \brief Number of frames (default 60). */
  void
  setFrameCount (int frames) { frames_ = frames; }

  /** \brief Number of frames. */
  int
  getFrameCount () const { return frames_; }

  /** \brief Seed of every random choice (default 0). */
  void
  setSeed (std::uint64_t seed) { seed_ = seed; }

  /** \brief Seed of every random choice. */
  std::uint64_t
  getSeed () const { return seed_; }

  /** \brief Whether a contact happens (default false); needs 8 or more frames. */
  void
  setContact (bool contact) { contact_ = contact; }

  /** \brief Whether a contact happens. */
  bool
  getContact () const { return contact_; }

  /** \brief Which of BodyModel::contacts to make; -1 (default) lets the seed choose. */
  void
  setContactTarget (int index) { contact_target_ = index; }

  /** \brief Which contact is made; -1 when the seed chooses. */
  int
  getContactTarget () const { return contact_target_; }

  /** \brief Gap to keep between limbs that are apart at rest; the default 0 uses the body's
    * min_clearance. The larger of the two is kept.
    */
  void
  setClearance (double clearance) { clearance_ = clearance; }

  /** \brief Gap to keep between limbs that are apart at rest (0: the body's min_clearance). */
  double
  getClearance () const { return clearance_; }

  /** \brief Grid cell size the surfaces will be extracted at (default 0: unknown). A contact
    * then sinks the effector at least half a cell deep, so that the surfaces really join.
    */
  void
  setCellSize (double cell) { cell_ = cell; }

  /** \brief Grid cell size the surfaces will be extracted at. */
  double
  getCellSize () const { return cell_; }

  /** \brief Index of the first random motion to draw (default 0); a caller that rejects a
    * motion for its own reasons asks for the next ones with a larger index.
    */
  void
  setFirstAttempt (int attempt) { first_attempt_ = attempt; }

  /** \brief Index of the first random motion to draw. */
  int
  getFirstAttempt () const { return first_attempt_; }

  /** \brief How many random motions to draw before giving up (default 24). */
  void
  setMaxAttempts (int attempts) { max_attempts_ = attempts; }

  /** \brief How many random motions to draw before giving up. */
  int
  getMaxAttempts () const { return max_attempts_; }

  /** \brief Generates the motion.
    * \throws KinematicsException on invalid settings or body, when the contact cannot be
    * reached, or when no drawn motion kept the clearance.
    */
  void
  generate (BodyMotion& motion) const;

private:
  BodyModel body_;
  int frames_ = 60;
  std::uint64_t seed_ = 0;
  bool contact_ = false;
  int contact_target_ = -1;
  double clearance_ = 0.0;
  double cell_ = 0.0;
  int first_attempt_ = 0;
  int max_attempts_ = 24;
};

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
