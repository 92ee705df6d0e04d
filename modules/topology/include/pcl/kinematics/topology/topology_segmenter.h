#pragma once

#include <pcl/kinematics/common/interval.h>
#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/geodesic/mu_function.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief The global topology of one frame, counting only components that matter. */
struct TopologySignature
{
  /** \brief Connected components with at least the minimum area share. */
  int components = 0;
  /** \brief Sum of the genus of those components (holes, i.e. boundary loops, do not count). */
  int genus = 0;

  /** \brief Signatures are equal when both counts are. */
  friend bool
  operator== (const TopologySignature& a, const TopologySignature& b)
  {
    return a.components == b.components && a.genus == b.genus;
  }
};

/** \brief Step I (paper section 4): cuts a mesh sequence into intervals of unchanged global
  * surface topology.
  *
  * For every frame it evaluates mu (Eq. 1) and its normalised histogram, correlates the
  * histograms of consecutive frames (Eq. 2), and cuts where the correlation drops sharply.
  *
  * The mu rule. Let d(t) = 1 - C(H(t), H(t+1)). Local deformation keeps d small and smooth;
  * a topology change makes one isolated spike. A new interval starts at t+1 when
  *  - d(t) > getMinimumDrop () (an absolute floor: tiny drops are never topology), and
  *  - d(t) > getDropRatio () x the median of d over getBaselineWindow () frames on each side
  *    (the spike stands out of the sequence's own motion and noise level), and
  *  - d(t) is the largest candidate within 2 frames (one cut per spike), and
  *  - (beyond the paper) frames t and t+1 do not have the same triangles: such frames are one
  *    surface in two poses, so their topology cannot differ, however far apart the poses are.
  *
  * The signature rule (beyond the paper, on by default). A hand that touches the body adds a
  * handle through which few shortest paths run: on our synthetic contact sequences it lowers
  * the correlation by 0.01-0.05 only, inside the frame-to-frame noise of the sampled mu
  * (doc/topology.md). The frame's own topology tells it exactly: a new interval also starts
  * where the TopologySignature (components above getMinimumComponentArea () of the surface,
  * and their total genus) differs from the previous frame's. Specks below the area share and
  * holes (boundary loops) are left out, so the reconstruction glitches that the paper's mu is
  * meant to ignore are ignored here too.
  *
  * Glitch frames (beyond the paper). A topology that holds for at most
  * getMaximumGlitchFrames () frames is a reconstruction glitch, not a change: Poisson's handles
  * through a noisy point cloud, a limb fused to the body in one frame. Short runs in a row form
  * one stretch, read as the lasting topology beside it:
  *  - between two runs of one topology, as it (a handle in frames 12 and 14 of an otherwise
  *    genus-0 body: both are glitches, and 13 is of the body's topology anyway);
  *  - between two topologies, as the earlier one up to a split and the later one from it, the
  *    split leaving the fewest frames of another topology (of those tied, the earliest), so a
  *    change that flickers (A A A B A B B B) cuts once;
  *  - at either end of the sequence, as the topology beside it;
  *  - with no lasting topology at all (one that changes every frame), as the one of more frames
  *    than any other (with a tie, such as a sphere and then a torus, every change cuts).
  * An interval that short shows no motion for Steps II and III, and cutting it off splits the
  * interval round it in two, so no cut is made there, by either rule; the frames stay in the
  * interval round them (getGlitchFrames ()), and Step II does not take one as its reference.
  *
  * \code
  * pcl::kinematics::TopologySegmenter segmenter;
  * segmenter.setInputSequence (sequence);
  * std::vector<pcl::kinematics::Interval> intervals;
  * segmenter.segment (intervals);
  * \endcode
  */
class TopologySegmenter
{
public:
  using Ptr = std::shared_ptr<TopologySegmenter>;
  using ConstPtr = std::shared_ptr<const TopologySegmenter>;

  /** \brief Sets the sequence to segment. */
  void
  setInputSequence (const MeshSequence::ConstPtr& sequence) { sequence_ = sequence; }

  /** \brief The sequence to segment. */
  const MeshSequence::ConstPtr&
  getInputSequence () const { return sequence_; }

  /** \brief Number of mu histogram bins (default 100, as in the paper). */
  void
  setHistogramBins (int bins) { bins_ = bins; }

  /** \brief Number of mu histogram bins. */
  int
  getHistogramBins () const { return bins_; }

  /** \brief Settings of the mu evaluation (method, samples, geodesic method, weighting);
    * the mesh set on it is ignored. Default: MuFunction's defaults (sampled, 64 bases).
    */
  void
  setMuFunction (const MuFunction& mu_function) { mu_function_ = mu_function; }

  /** \brief Settings of the mu evaluation. */
  const MuFunction&
  getMuFunction () const { return mu_function_; }

  /** \brief Smallest 1 - C that can be a cut (default 0.1). */
  void
  setMinimumDrop (double drop) { minimum_drop_ = drop; }

  /** \brief Smallest 1 - C that can be a cut. */
  double
  getMinimumDrop () const { return minimum_drop_; }

  /** \brief How many times the local median drop a cut must exceed (default 5). */
  void
  setDropRatio (double ratio) { drop_ratio_ = ratio; }

  /** \brief How many times the local median drop a cut must exceed. */
  double
  getDropRatio () const { return drop_ratio_; }

  /** \brief Frames on each side of a drop that form its baseline (default 10). */
  void
  setBaselineWindow (int frames) { baseline_window_ = frames; }

  /** \brief Frames on each side of a drop that form its baseline. */
  int
  getBaselineWindow () const { return baseline_window_; }

  /** \brief Whether a change of TopologySignature cuts too (default true). */
  void
  setUseTopologySignature (bool use) { use_signature_ = use; }

  /** \brief Whether a change of TopologySignature cuts too. */
  bool
  getUseTopologySignature () const { return use_signature_; }

  /** \brief Longest run of frames whose TopologySignature is a glitch (see the class; default
    * 1, 0: every change cuts, the paper's definition). Needs the signature rule. */
  void
  setMaximumGlitchFrames (int frames) { maximum_glitch_frames_ = frames; }

  /** \brief Longest run of frames whose TopologySignature is a glitch. */
  int
  getMaximumGlitchFrames () const { return maximum_glitch_frames_; }

  /** \brief Smallest share of a frame's area that a component needs to count in its
    * TopologySignature (default 0.01).
    */
  void
  setMinimumComponentArea (double share) { minimum_component_area_ = share; }

  /** \brief Smallest share of a frame's area that a component needs to count. */
  double
  getMinimumComponentArea () const { return minimum_component_area_; }

  /** \brief Worker threads over frames (default 0: all hardware threads). */
  void
  setThreads (int threads) { threads_ = threads; }

  /** \brief Worker threads over frames. */
  int
  getThreads () const { return threads_; }

  /** \brief Receives one report per frame (stage "topology"). */
  void
  setProgressCallback (const ProgressCallback& callback) { progress_ = callback; }

  /** \brief Computes mu, histograms and correlations, and cuts the sequence.
    * \param[out] intervals inclusive frame ranges covering the whole sequence in order
    * \throws KinematicsException for an empty sequence, an empty frame (naming it) or
    *         invalid settings.
    */
  void
  segment (std::vector<Interval>& intervals);

  /** \brief C(H(t), H(t+1)) for t = 0 .. F-2, after segment(). */
  const std::vector<double>&
  getCorrelations () const { return correlations_; }

  /** \brief The normalised mu histogram of every frame, after segment(). */
  const std::vector<Eigen::VectorXd>&
  getHistograms () const { return histograms_; }

  /** \brief mu (Eq. 1, not normalised) of every frame, after segment(); Step II reuses it. */
  const std::vector<Eigen::VectorXd>&
  getMu () const { return mu_; }

  /** \brief The TopologySignature of every frame, after segment(). */
  const std::vector<TopologySignature>&
  getSignatures () const { return signatures_; }

  /** \brief Frames that segment() kept inside an interval as glitches (see the class), ascending. */
  const std::vector<int>&
  getGlitchFrames () const { return glitch_frames_; }

  /** \brief Frames at which segment() started a new interval (all but the first interval). */
  std::vector<int>
  getCutFrames () const;

private:
  void
  validateSettings () const;
  void
  computeFrameHistograms ();
  std::vector<int>
  findMuCuts () const;

  MeshSequence::ConstPtr sequence_;
  int bins_ = 100;
  MuFunction mu_function_;
  double minimum_drop_ = 0.1;
  double drop_ratio_ = 5.0;
  int baseline_window_ = 10;
  bool use_signature_ = true;
  int maximum_glitch_frames_ = 1;
  double minimum_component_area_ = 0.01;
  int threads_ = 0;
  ProgressCallback progress_;

  std::vector<double> correlations_;
  std::vector<Eigen::VectorXd> histograms_;
  std::vector<Eigen::VectorXd> mu_;
  std::vector<TopologySignature> signatures_;
  std::vector<int> glitch_frames_;
  std::vector<Interval> intervals_;
};

}  // namespace kinematics
}  // namespace pcl
