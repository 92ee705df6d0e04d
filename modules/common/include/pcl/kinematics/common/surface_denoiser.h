#pragma once

#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief How rough \a mesh is, in units of its mean edge length: the median over its vertices
  * of |h_v|, where h_v is the normal component of the umbrella Laplacian at v (n_v . (mean of
  * v's neighbours - v)) minus the mean of the same over v's neighbours.
  *
  * The normal Laplacian alone grows with curvature (a coarse mesh of thin limbs is "rough"); its
  * second difference hardly does, because curvature changes slowly from vertex to vertex and
  * measurement noise does not. Clean reconstructions measure 0.01-0.05 (synthetic bodies from
  * 2,000 to 32,000 vertices, the crane, the horse, the cow, TVMC mitch and thomas; the coarsest
  * meshes measure most); Gaussian noise along the normals of 0.1% of the diagonal on an
  * 8,000-vertex human measures 0.12, of 0.5% 0.39.
  * 0 for a mesh without edges.
  */
double
surfaceRoughness (const TriangleMesh& mesh);

/** \brief One step of Taubin's lambda|mu smoothing (Taubin 1995) with the umbrella Laplacian:
  * v += lambda L(v), then v += mu L(v). A negative \a mu a little larger in magnitude than
  * \a lambda cancels the shrinking that Laplacian smoothing alone causes, so the step removes
  * high frequencies (noise) and keeps the shape. Isolated vertices stay where they are.
  */
TriangleMesh
taubinSmoothingStep (const TriangleMesh& mesh, double lambda = 0.5, double mu = -0.53);

/** \brief Removes measurement noise from every frame of a sequence before Step I (beyond the
  * paper, which worked on clean studio reconstructions).
  *
  * Every step of the pipeline reads the surface through small neighbourhoods: the rigid motion
  * of an annulus a few edges wide, the nearest-point fit of a rigid area, the pivot between two
  * areas. Noise along the normals of 0.5% of the diagonal (a Kinect-style depth error) doubled
  * the joint error on the synthetic human. Each frame whose surfaceRoughness () is above the
  * target is smoothed with taubinSmoothingStep () until it is not, or for at most
  * getMaxIterations () steps; a clean frame is left exactly as it is, so exact sequences (one
  * connectivity, known correspondence) stay exact.
  *
  * \code
  * pcl::kinematics::SurfaceDenoiser denoiser;
  * denoiser.setInputSequence (sequence);
  * if (denoiser.measure () > 0)  // some frame is noisy; a clean sequence is used as it is
  * {
  *   auto denoised = std::make_shared<pcl::kinematics::MeshSequence> ();
  *   denoiser.denoise (*denoised);
  *   sequence = denoised;
  * }
  * \endcode
  */
class SurfaceDenoiser
{
public:
  using Ptr = std::shared_ptr<SurfaceDenoiser>;
  using ConstPtr = std::shared_ptr<const SurfaceDenoiser>;

  /** \brief Default target roughness: a margin above every clean surface measured (0.05),
    * below the mildest noise tried (0.12). */
  static constexpr double kDefaultTargetRoughness = 0.08;
  /** \brief Default cap on the smoothing steps per frame. */
  static constexpr int kDefaultMaxIterations = 20;

  /** \brief The sequence to denoise. */
  void
  setInputSequence (const MeshSequence::ConstPtr& sequence) { input_ = sequence; }

  /** \brief Frames rougher than \a roughness (surfaceRoughness ()) are smoothed down to it
    * (> 0; default kDefaultTargetRoughness). */
  void
  setTargetRoughness (double roughness) { target_roughness_ = roughness; }

  /** \brief The target roughness. */
  double
  getTargetRoughness () const { return target_roughness_; }

  /** \brief At most \a iterations smoothing steps per frame (>= 0; 0 turns denoising off;
    * default kDefaultMaxIterations). */
  void
  setMaxIterations (int iterations) { max_iterations_ = iterations; }

  /** \brief The cap on the smoothing steps per frame. */
  int
  getMaxIterations () const { return max_iterations_; }

  /** \brief Threads to use (0: all hardware threads, the default). */
  void
  setThreads (int threads) { threads_ = threads; }

  /** \brief Progress, one report per frame, stage "denoise". */
  void
  setProgressCallback (ProgressCallback callback) { progress_ = std::move (callback); }

  /** \brief Measures every input frame (getInputRoughness ()) and smooths nothing; returns how
    * many frames are rougher than the target, the ones denoise () would smooth. Cheap (0.2 ms
    * per frame of 10,000 vertices), so a caller can keep a clean sequence without copying it.
    * \throws KinematicsException without an input sequence or with a bad setting. */
  int
  measure ();

  /** \brief Writes the denoised sequence (same vertices, faces and sources; smoothed
    * positions) to \a output.
    * \throws KinematicsException without an input sequence or with a bad setting. */
  void
  denoise (MeshSequence& output);

  /** \brief surfaceRoughness () of every input frame, after measure () or denoise (). */
  const std::vector<double>&
  getInputRoughness () const { return input_roughness_; }

  /** \brief The smoothing steps given to every frame (0: left as it was), after denoise ();
    * all 0 after measure (). */
  const std::vector<int>&
  getIterations () const { return iterations_; }

private:
  /** \throws KinematicsException without an input sequence or with a bad setting. */
  void
  checkSettings () const;

  MeshSequence::ConstPtr input_;
  double target_roughness_ = kDefaultTargetRoughness;
  int max_iterations_ = kDefaultMaxIterations;
  int threads_ = 0;
  ProgressCallback progress_;
  std::vector<double> input_roughness_;
  std::vector<int> iterations_;
};

}  // namespace kinematics
}  // namespace pcl
