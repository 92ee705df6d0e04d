#pragma once

#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/synthetic/body_model.h>
#include <pcl/kinematics/synthetic/motion_generator.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief The global topology of one generated surface. */
struct FrameTopology
{
  /** \brief Number of connected components. */
  int components = 0;
  /** \brief Euler characteristic V - E + F. */
  int euler_characteristic = 0;
  /** \brief Sum of the components' genus. */
  int genus = 0;
  /** \brief Number of boundary loops (0 for a closed surface). */
  int boundary_loops = 0;
};

/** \brief A generated sequence and everything known about it. */
struct SyntheticSequence
{
  using Ptr = std::shared_ptr<SyntheticSequence>;
  using ConstPtr = std::shared_ptr<const SyntheticSequence>;

  /** \brief The surfaces, one per frame. */
  MeshSequence frames;
  /** \brief labels[f][v]: the limb (bone index, = joint index - 1) nearest vertex v of frame f. */
  std::vector<std::vector<int>> labels;
  /** \brief The ground truth: joints, bones, positions, intervals, topology changes,
    * articulated flags, height and bounding-box diagonal (skeleton-json.md).
    */
  Skeleton ground_truth;
  /** \brief The body as generated (after the seeded proportion variation). */
  BodyModel body;
  /** \brief The motion (poses per frame, contact schedule). */
  BodyMotion motion;
  /** \brief Topology of every frame's surface. */
  std::vector<FrameTopology> topology;
  /** \brief Grid cell size the surfaces were extracted at. */
  double cell_size = 0.0;
};

/** \brief Generates an articulated body moving over a sequence of frames, as surfaces with the
  * varying vertex counts, connectivity and (with contact) global topology of real 3D video,
  * with the ground truth of its kinematic structure.
  *
  * Each frame's surface is the zero level set of the smooth union of the limbs' signed distance
  * fields (BodyField), sampled on a grid whose cells are the rest pose's longest bounding-box
  * side divided by the resolution, and extracted by flying edges (extractIsoSurface). Grids of
  * all frames lie on one lattice. With fixed connectivity, one surface made in the rest pose is
  * skinned to every frame instead (LinearBlendSkinning). Noise moves every vertex along its
  * normal by a Gaussian of standard deviation noise x the first frame's bounding-box diagonal.
  *
  * The generator checks what it made: without contact every frame must have the rest surface's
  * topology (one closed component of genus 0 for a tree of limbs); during a contact the genus
  * must be one more. A motion that fails is replaced by the next random one.
  *
  * \code
  * pcl::kinematics::synthetic::ArticulatedBodyGenerator generator;
  * generator.setPreset ("human");
  * generator.setFrameCount (60);
  * generator.setSeed (3);
  * generator.setContact (true);
  * pcl::kinematics::synthetic::SyntheticSequence sequence;
  * generator.generate (sequence);
  * \endcode
  */
class ArticulatedBodyGenerator
{
public:
  using Ptr = std::shared_ptr<ArticulatedBodyGenerator>;
  using ConstPtr = std::shared_ptr<const ArticulatedBodyGenerator>;

  /** \brief Default grid resolution: about 8,000 vertices per frame for the human. */
  static constexpr int kDefaultResolution = 100;

  /** \brief A generator of the human preset, 60 frames, seed 0, default resolution. */
  ArticulatedBodyGenerator ();

  /** \brief The body to generate (copied). */
  void
  setBody (const BodyModel& body) { body_ = body; }

  /** \brief The body to generate, before the proportion variation. */
  const BodyModel&
  getBody () const { return body_; }

  /** \brief Uses the preset body \a name (see presetNames ()).
    * \throws KinematicsException for an unknown name.
    */
  void
  setPreset (const std::string& name);

  /** \brief Number of frames (default 60). */
  void
  setFrameCount (int frames) { frames_ = frames; }

  /** \brief Number of frames. */
  int
  getFrameCount () const { return frames_; }

  /** \brief Seed of proportions, motion, contact and noise (default 0). */
  void
  setSeed (std::uint64_t seed) { seed_ = seed; }

  /** \brief Seed of proportions, motion, contact and noise. */
  std::uint64_t
  getSeed () const { return seed_; }

  /** \brief Whether a limb touches another part for a span of frames (default false). */
  void
  setContact (bool contact) { contact_ = contact; }

  /** \brief Whether a limb touches another part for a span of frames. */
  bool
  getContact () const { return contact_; }

  /** \brief Which of the body's contacts to make; -1 (default) lets the seed choose. */
  void
  setContactTarget (int index) { contact_target_ = index; }

  /** \brief Which of the body's contacts to make (-1: the seed chooses). */
  int
  getContactTarget () const { return contact_target_; }

  /** \brief Standard deviation of the vertex noise as a fraction of the first frame's
    * bounding-box diagonal (default 0: no noise).
    */
  void
  setNoise (double noise) { noise_ = noise; }

  /** \brief Standard deviation of the vertex noise (fraction of the diagonal). */
  double
  getNoise () const { return noise_; }

  /** \brief Skin one rest-pose surface instead of extracting a new one per frame (default false). */
  void
  setFixedConnectivity (bool fixed) { fixed_connectivity_ = fixed; }

  /** \brief Whether one skinned surface serves all frames. */
  bool
  getFixedConnectivity () const { return fixed_connectivity_; }

  /** \brief Grid cells along the longest side of the rest pose's bounding box (default 100). */
  void
  setResolution (int resolution) { resolution_ = resolution; }

  /** \brief Grid cells along the longest side of the rest pose's bounding box. */
  int
  getResolution () const { return resolution_; }

  /** \brief Seeded variation of limb lengths and radii, a fraction in [0, 0.2] (default 0.05). */
  void
  setProportionVariation (double amount) { variation_ = amount; }

  /** \brief Seeded variation of limb lengths and radii. */
  double
  getProportionVariation () const { return variation_; }

  /** \brief Number of threads that extract surfaces (default 2); results do not depend on it. */
  void
  setThreads (int threads) { threads_ = threads; }

  /** \brief Number of threads that extract surfaces. */
  int
  getThreads () const { return threads_; }

  /** \brief Receives progress reports (stage "synthetic", frames done). */
  void
  setProgressCallback (ProgressCallback callback) { progress_ = std::move (callback); }

  /** \brief Generates the sequence into \a output.
    * \throws KinematicsException on invalid settings, a resolution too coarse for the body's
    * thinnest limb, or when no motion gave clean surfaces.
    */
  void
  generate (SyntheticSequence& output) const;

  /** \brief Draws the motion generate () starts from (the poses and the contact schedule of the
    * body after its proportion variation) without making any surface: a quick check that a
    * body, seed and contact make a motion at all. generate () draws further motions only when
    * the surfaces of one fail its topology check.
    * \throws KinematicsException as generate () does before it makes surfaces.
    */
  void
  generateMotion (BodyMotion& motion) const;

private:
  /** What generate () and generateMotion () share: the body after the proportion variation,
    * the grid cell, and a motion generator set up for both. */
  struct Setup
  {
    BodyModel body;
    double cell = 0.0;
    MotionGenerator motion;
  };

  /** Checks the settings and makes the Setup. */
  Setup
  setUp () const;

  BodyModel body_;
  int frames_ = 60;
  std::uint64_t seed_ = 0;
  bool contact_ = false;
  int contact_target_ = -1;
  double noise_ = 0.0;
  bool fixed_connectivity_ = false;
  int resolution_ = kDefaultResolution;
  double variation_ = 0.05;
  int threads_ = 2;
  ProgressCallback progress_;
};

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
