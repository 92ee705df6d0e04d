#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/synthetic/body_field.h>
#include <pcl/kinematics/synthetic/body_presets.h>
#include <pcl/kinematics/synthetic/ground_truth.h>
#include <pcl/kinematics/synthetic/iso_surface.h>
#include <pcl/kinematics/synthetic/primitives.h>
#include <pcl/kinematics/synthetic/skinning.h>

#include "random.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <sstream>
#include <thread>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace {

FrameTopology
topologyOf (const TriangleMesh& mesh)
{
  const MeshTopology& topology = mesh.topology ();
  FrameTopology result;
  result.components = topology.componentCount ();
  result.euler_characteristic = topology.eulerCharacteristic ();
  for (int g : topology.componentGenus ())
    result.genus += g;
  result.boundary_loops = static_cast<int> (topology.boundaryLoops ().size ());
  return result;
}

std::string
describe (const FrameTopology& t)
{
  return std::to_string (t.components) + " component(s), genus " + std::to_string (t.genus) + ", " +
         std::to_string (t.boundary_loops) + " boundary loop(s)";
}

/** The iso-surface of \a field on the lattice of spacing \a cell. */
TriangleMesh
surfaceOf (const BodyField& field, double cell, double band)
{
  ScalarGrid grid = makeLatticeGrid (field.bounds (), cell, 2, static_cast<float> (band));
  field.sample (grid, band);
  return extractIsoSurface (grid, 0.0);
}

/** Runs task (i) for every i in [0, count) on up to \a threads threads. The calling thread
  * works too and is the only one that calls \a done, so progress callbacks stay on it.
  */
void
parallelFor (int count, int threads, const std::function<void (int)>& task, const std::function<void (int)>& done)
{
  std::atomic<int> next{0};
  std::atomic<int> finished{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] (bool reports) {
    for (;;)
    {
      if (failed)
        return;
      const int i = next++;
      if (i >= count)
        return;
      try
      {
        task (i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock (error_mutex);
        if (!error)
          error = std::current_exception ();
        failed = true;
        return;
      }
      const int finished_now = ++finished;
      if (reports)
        done (finished_now);
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < std::min (threads, count); ++t)
    workers.emplace_back (work, false);
  work (true);
  for (std::thread& worker : workers)
    worker.join ();
  if (error)
    std::rethrow_exception (error);
}

std::vector<int>
nearestBones (const BodyField& field, const Vertices& vertices)
{
  std::vector<int> labels (static_cast<std::size_t> (vertices.rows ()));
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
    labels[static_cast<std::size_t> (v)] = field.nearestBone (vertices.row (v).transpose ());
  return labels;
}

Skeleton
makeGroundTruth (const BodyModel& body, const std::vector<PosedBody>& posed, const MeshSequence& frames,
                 const std::string& source)
{
  Skeleton skeleton;
  skeleton.source = source;
  for (int j = 0; j < body.jointCount (); ++j)
    skeleton.joints.push_back ({j, body.joints[j].name, body.joints[j].parent});
  for (int j = 1; j < body.jointCount (); ++j)
    skeleton.bones.push_back ({body.joints[j].parent, j, body.boneLength (j)});
  for (const PosedBody& pose : posed)
  {
    std::vector<Skeleton::Position> positions;
    for (const Eigen::Vector3d& p : pose.positions)
      positions.emplace_back (p);
    skeleton.positions.push_back (std::move (positions));
  }
  // Measured, not scripted: topology from the surfaces, bending from the joint positions.
  skeleton.topology_changes = topologyChanges (frames);
  skeleton.intervals = intervalsFromChanges (skeleton.topology_changes, frames.size ());
  skeleton.articulated = articulatedJoints (skeleton);
  const TriangleMesh& first = frames[0];
  skeleton.bbox_diagonal = first.boundingBoxDiagonal ();
  const Eigen::VectorXd heights = first.vertices () * body.up.normalized ();
  skeleton.height = heights.maxCoeff () - heights.minCoeff ();
  skeleton.validate ();
  return skeleton;
}

}  // namespace

ArticulatedBodyGenerator::ArticulatedBodyGenerator () : body_ (makeHumanBody ()) {}

void
ArticulatedBodyGenerator::setPreset (const std::string& name)
{
  body_ = makePresetBody (name);
}

ArticulatedBodyGenerator::Setup
ArticulatedBodyGenerator::setUp () const
{
  if (frames_ < 1)
    throw KinematicsException ("the generator needs at least one frame, not " + std::to_string (frames_));
  if (resolution_ < 8 || resolution_ > 2000)
    throw KinematicsException ("the resolution must lie in [8, 2000], not " + std::to_string (resolution_));
  if (!(noise_ >= 0.0) || !std::isfinite (noise_))
    throw KinematicsException ("the noise must be a finite fraction >= 0");
  if (threads_ < 1)
    throw KinematicsException ("the generator needs at least one thread");

  Setup setup;
  setup.body = variation_ > 0.0 ? varyProportions (body_, seed_, variation_) : body_;
  const BodyModel& body = setup.body;
  body.validate ();
  const double longest = BodyField (body, poseBody (body, restPose (body))).bounds ().sizes ().maxCoeff ();
  setup.cell = longest / resolution_;
  // A limb thinner than a cell may fall between the samples and break off the surface.
  if (body.minimumRadius () < 0.9 * setup.cell)
  {
    const int needed = static_cast<int> (std::ceil (0.9 * longest / body.minimumRadius ()));
    throw KinematicsException ("resolution " + std::to_string (resolution_) + " is too coarse for body '" +
                               body.name + "': its thinnest limb is under a grid cell; use " +
                               std::to_string (needed) + " or more");
  }
  // Limbs must stay apart by two cells plus what the smooth union adds between them.
  const double clearance = std::max (body.min_clearance, 2.0 * setup.cell + 1.5 * body.blend);

  setup.motion.setBody (body);
  setup.motion.setFrameCount (frames_);
  setup.motion.setSeed (seed_);
  setup.motion.setContact (contact_);
  setup.motion.setContactTarget (contact_target_);
  setup.motion.setClearance (clearance);
  setup.motion.setCellSize (setup.cell);
  return setup;
}

void
ArticulatedBodyGenerator::generateMotion (BodyMotion& motion) const
{
  setUp ().motion.generate (motion);
}

void
ArticulatedBodyGenerator::generate (SyntheticSequence& output) const
{
  Setup setup = setUp ();
  const BodyModel& body = setup.body;
  const double cell = setup.cell;
  MotionGenerator& motion_generator = setup.motion;
  const double band = std::max (3.0 * cell, 6.0 * body.blend);
  const TriangleMesh rest_surface = surfaceOf (BodyField (body, poseBody (body, restPose (body))), cell, band);
  const FrameTopology baseline = topologyOf (rest_surface);
  if (baseline.boundary_loops != 0 || rest_surface.topology ().diagnostics ().non_manifold_edges != 0)
    throw KinematicsException ("body '" + body.name + "': the rest-pose surface is not closed (" +
                               describe (baseline) + ")");

  constexpr int kSurfaceTries = 4;
  int first_attempt = 0;
  BodyMotion motion;
  std::vector<PosedBody> posed (frames_);
  std::vector<TriangleMesh> meshes (frames_);
  std::vector<std::vector<int>> labels (frames_);
  std::vector<FrameTopology> topology (frames_);
  for (int attempt = 0;; ++attempt)
  {
    motion_generator.setFirstAttempt (first_attempt);
    motion_generator.generate (motion);
    first_attempt += motion.attempts;
    for (int f = 0; f < frames_; ++f)
      posed[f] = poseBody (body, motion.poses[f]);

    if (fixed_connectivity_)
    {
      const LinearBlendSkinning skinning (body, rest_surface.vertices ());
      for (int f = 0; f < frames_; ++f)
      {
        meshes[f] = rest_surface.withVertices (skinning.deform (posed[f]));
        labels[f] = skinning.dominantBones ();
        topology[f] = baseline;
        reportProgress (progress_, "synthetic", static_cast<std::size_t> (f + 1), static_cast<std::size_t> (frames_));
      }
      break;
    }

    parallelFor (
        frames_, threads_,
        [&] (int f) {
          const BodyField field (body, posed[f]);
          meshes[f] = surfaceOf (field, cell, band);
          labels[f] = nearestBones (field, meshes[f].vertices ());
          topology[f] = topologyOf (meshes[f]);
        },
        [&] (int done) {
          reportProgress (progress_, "synthetic", static_cast<std::size_t> (done), static_cast<std::size_t> (frames_));
        });

    // Without contact every frame must look like the rest pose; while touching, one handle more.
    std::string problem;
    for (int f = 0; f < frames_ && problem.empty (); ++f)
    {
      const FrameTopology& t = topology[f];
      const bool touching = motion.contact && motion.contact->holds (f);
      const bool free = !motion.contact || motion.contact->weight (f) == 0.0;
      const bool manifold = t.boundary_loops == 0 && meshes[f].topology ().diagnostics ().non_manifold_edges == 0;
      const bool expected = t.components == baseline.components &&
                            ((free && t.genus == baseline.genus) || (touching && t.genus == baseline.genus + 1) ||
                             (!free && !touching));
      if (!manifold || !expected)
        problem = "frame " + std::to_string (f) + " has " + describe (t) + " where " +
                  (touching ? "the contact should add one handle to " : "it should match ") + "the rest pose's " +
                  describe (baseline);
      // The handle appears once on the way in and vanishes once on the way out, no flicker.
      if (problem.empty () && motion.contact && f > 0)
      {
        const ContactSchedule& c = *motion.contact;
        const bool approaching = f > c.approach_begin && f <= c.hold_begin;
        const bool releasing = f > c.hold_end && f <= c.release_end;
        if ((approaching && t.genus < topology[f - 1].genus) || (releasing && t.genus > topology[f - 1].genus))
          problem = "the handle of the contact flickers at frame " + std::to_string (f);
      }
    }
    if (problem.empty ())
      break;
    if (attempt + 1 >= kSurfaceTries)
      throw KinematicsException ("body '" + body.name + "': " + problem + ", in " + std::to_string (kSurfaceTries) +
                                 " motions; try a finer resolution");
  }

  if (noise_ > 0.0)
  {
    // Along the normal, so that the displacement's standard deviation and RMS are both sigma.
    const double sigma = noise_ * meshes[0].boundingBoxDiagonal ();
    for (int f = 0; f < frames_; ++f)
    {
      detail::Random random (seed_, "noise", static_cast<std::uint64_t> (f));
      meshes[f] = withNormalNoise (meshes[f], sigma, [&random] { return random.normal (); });
    }
  }

  std::ostringstream source;
  source << "kinematic_synth body=" << body.name << " seed=" << seed_ << " frames=" << frames_
         << " resolution=" << resolution_ << (fixed_connectivity_ ? " fixed-connectivity" : "");
  if (motion.contact)
    source << " contact='" << body.contacts[motion.contact->target].name << "'";
  if (noise_ > 0.0)
    source << " noise=" << noise_;

  output.frames = MeshSequence (std::move (meshes));
  output.labels = std::move (labels);
  output.ground_truth = makeGroundTruth (body, posed, output.frames, source.str ());
  output.body = body;
  motion.attempts = first_attempt;  // every motion drawn, including those whose surfaces were rejected
  output.motion = std::move (motion);
  output.topology = std::move (topology);
  output.cell_size = cell;
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
