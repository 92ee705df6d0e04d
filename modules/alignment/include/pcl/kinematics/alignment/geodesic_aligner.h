#pragma once

#include <pcl/kinematics/alignment/geodesic_correspondence.h>
#include <pcl/kinematics/alignment/leaf_detection.h>
#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/interval.h>
#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/geodesic/mu_function.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Default over-relaxation of GeodesicAligner's closest-point rounds: 1, plain rounds.
  * 1.8 lowers Step II's correspondence error by 6-15%, but end to end its effect was mixed
  * (doc/alignment.md, doc/kinematics.md). */
constexpr double kDefaultRefinementRelaxation = 1.0;

/** \brief Step II of Mukasa et al. (2014, section 5): time-coherent meshes per interval.
  *
  * For every interval: leaves (local maxima of mu, LeafDetector) in every frame, tracked from
  * the first frame by eq. (3) (trackLeaves); the interval keeps the leaves tracked through all
  * of its frames (bridged, beyond the paper, over up to getMaxBridgedFrames () frames in a row
  * where no candidate matches them). Geodesic coordinates of every vertex of every frame (eq. (4),
  * geodesicCoordinates: one fast-marching solve per leaf and frame). The middle frame is the
  * reference (5.3); each reference vertex is matched to the vertex of every other frame with
  * the nearest geodesic coordinates (eqs. (5)-(6), GeodesicCorrespondence), and the reference
  * mesh is deformed onto the frame by ARAP (ArapDeformation) with the matches as soft
  * constraints.
  *
  * What makes the result accurate, beyond the paper:
  * - frames are deformed outward from the reference, each starting from its neighbour's
  *   result moved on by that frame's own motion (the frame rate is high, section 5.1, and
  *   motion smooth: a fast limb's guess does not lag a frame behind);
  * - the match of eq. (5) is the target vertex nearest in geodesic coordinates and in space to
  *   the vertex's position in the neighbouring frame together (getGuessWeight ()), found by
  *   one exact k-d tree search in R^(L+3): the points of a torso's or a limb's cross-section
  *   lie at almost the same distances from every leaf, and nearest coordinates alone let the
  *   surface twist and slide round the body (on a 40-frame human sweep, 4-5% of the diagonal
  *   on the torso);
  * - each frame's coordinates are scaled so that its leaf-to-leaf distances sum to the
  *   reference's (the surface stretches a little where limbs bend);
  * - a match is rejected when its geodesic-coordinate distance exceeds
  *   getRejectionFactor () x the frame's median, or when its displacement from the starting
  *   guess disagrees with the median displacement of its 1-ring by more than
  *   getRejectionFactor () x the median disagreement (a fast limb moves as a whole and keeps
  *   its matches); a rejected vertex is pulled to the closest point of the target surface
  *   instead (every vertex keeps a constraint, so the factorisation is computed once per
  *   interval);
  * - getRefinementRounds () ICP-like rounds follow: the targets become the closest points of
  *   the target surface to the current result (SurfaceProjection::projectFrom, warm-started
  *   from the previous round), and ARAP runs again from it, its rotations warm-started from
  *   the last round's; many short rounds (16 of one iteration) do better than a few long ones
  *   at the same cost; with getRefinementRelaxation () above 1 (beyond the paper; 1 by default)
  *   each round but the last steps that many times as far as its ARAP iteration went;
  * - a rigidity pass (getRigidityPasses ()): the interval is aligned again with the ARAP
  *   edges softened where the first alignment bent the surface (softenedBendScales ()), so
  *   that the reference bends at its joints rather than all along its limbs;
  * - lambda is small (0.03): the reference's rigidity averages the scatter of the matches.
  *   The best value depends on the body (a stiffer reference lets a bent limb slide along its
  *   axis, a softer one lets a trunk slide round): kinematic_estimate --constraint-weight auto
  *   aligns with 0.03, 0.05 and 0.1 and keeps the one whose Step III skeleton fits its fixed
  *   bone lengths best (doc/kinematics.md).
  *
  * Measured (tests/alignment, seeds not used for tuning): correspondence error after
  * re-triangulation on 16-frame windows of 60-frame generated motions, mean 0.09-0.27% and
  * median 0.07-0.19% of the bounding-box diagonal (human, quadruped, octopus); over whole
  * 40-frame sweeps, mean 0.16-0.58% and median 0.13-0.49% (nearest coordinates alone: 2.0% and
  * 1.1% on the human). Distance of the deformed reference to the target surface 0.06-0.10% at
  * noise 0, about 0.35% at noise 0.005. Bodies with only two leaves (the snake) leave the
  * rotation about the body's axis undetermined (mean error about 1%).
  *
  * An interval whose frames already share the reference's connectivity is passed through
  * unchanged (AlignedInterval::deformed false, residuals 0). Problems that still allow a
  * result are reported in AlignedInterval::warnings: fewer than two leaves (the frames are
  * then tracked by the closest-point rounds alone), leaves lost mid-interval, frames in
  * several pieces.
  *
  * \code
  * pcl::kinematics::GeodesicAligner aligner;
  * aligner.setInputSequence (sequence);
  * aligner.setIntervals (intervals);
  * aligner.setGlitchFrames (segmenter.getGlitchFrames ());  // Step I's glitches are no reference
  * aligner.setMu (segmenter.getMu ());   // optional: reuse Step I's mu
  * std::vector<pcl::kinematics::AlignedInterval> aligned;
  * aligner.align (aligned);
  * \endcode
  */
class GeodesicAligner
{
public:
  using Ptr = std::shared_ptr<GeodesicAligner>;
  using ConstPtr = std::shared_ptr<const GeodesicAligner>;

  /** \brief Sets the sequence to align. */
  void
  setInputSequence (const MeshSequence::ConstPtr& sequence) { sequence_ = sequence; }

  /** \brief The sequence to align. */
  const MeshSequence::ConstPtr&
  getInputSequence () const { return sequence_; }

  /** \brief Sets the topology-coherent intervals (Step I); empty (default): the whole
    * sequence is one interval.
    */
  void
  setIntervals (std::vector<Interval> intervals) { intervals_ = std::move (intervals); }

  /** \brief The intervals. */
  const std::vector<Interval>&
  getIntervals () const { return intervals_; }

  /** \brief Frames whose topology is a glitch inside their interval
    * (TopologySegmenter::getGlitchFrames ()): never an interval's reference, which is the
    * frame nearest the interval's middle that is not one (default: none). */
  void
  setGlitchFrames (std::vector<int> frames) { glitch_frames_ = std::move (frames); }

  /** \brief Frames that are never a reference. */
  const std::vector<int>&
  getGlitchFrames () const { return glitch_frames_; }

  /** \brief Sets mu of every frame (Eq. 1, e.g. TopologySegmenter::getMu ()); empty (default):
    * computed with getMuFunction ().
    */
  void
  setMu (std::vector<Eigen::VectorXd> mu) { mu_ = std::move (mu); }

  /** \brief The mu set with setMu () (empty when it is computed). */
  const std::vector<Eigen::VectorXd>&
  getMu () const { return mu_; }

  /** \brief The mu evaluation used when no mu was set (default MuFunction's: sampled, 64 bases). */
  void
  setMuFunction (const MuFunction& mu_function) { mu_function_ = mu_function; }

  /** \brief The mu evaluation used when no mu was set. */
  const MuFunction&
  getMuFunction () const { return mu_function_; }

  /** \brief The leaf detector (its radius and prominence, see LeafDetector). */
  void
  setLeafDetector (const LeafDetector& detector) { detector_ = detector; }

  /** \brief The leaf detector. */
  const LeafDetector&
  getLeafDetector () const { return detector_; }

  /** \brief Leaf neighbourhood radius, fraction of sqrt (area) (default 0.1, LeafDetector). */
  void
  setLeafRadius (double fraction) { detector_.setRadius (fraction); }

  /** \brief Leaf neighbourhood radius, fraction of sqrt (area). */
  double
  getLeafRadius () const { return detector_.getRadius (); }

  /** \brief Smallest leaf prominence in normalised mu (default 0.03, LeafDetector). */
  void
  setLeafProminence (double prominence) { detector_.setMinimumProminence (prominence); }

  /** \brief Smallest leaf prominence in normalised mu. */
  double
  getLeafProminence () const { return detector_.getMinimumProminence (); }

  /** \brief Fraction of the leaf prominence that a leaf candidate needs to continue a track
    * (default 0.25): a leaf found in the first frame is followed through frames where its
    * tip is a little flatter, rather than lost.
    * \throws KinematicsException unless in (0, 1].
    */
  void
  setTrackingProminenceRatio (double ratio);

  /** \brief Fraction of the leaf prominence that continues a track (default 0.25). */
  double
  getTrackingProminenceRatio () const { return tracking_ratio_; }

  /** \brief Longest run of frames a leaf is bridged over where eq. (3) finds no match for it
    * (default 6; 0: the paper's tracking, which drops the leaf from the interval at the first
    * such frame). See trackLeaves; the report says which leaves were bridged.
    * \throws KinematicsException when negative.
    */
  void
  setMaxBridgedFrames (int frames);

  /** \brief Longest run of bridged frames (default 6). */
  int
  getMaxBridgedFrames () const { return max_bridged_; }

  /** \brief ARAP local/global iterations per frame with the geodesic matches (default 10).
    * \throws KinematicsException when below 1.
    */
  void
  setArapIterations (int iterations);

  /** \brief ARAP iterations with the geodesic matches (default 10). */
  int
  getArapIterations () const { return arap_iterations_; }

  /** \brief The ARAP constraint weight lambda (default 0.03, see ArapDeformation): with every
    * vertex constrained, a small lambda lets the rigidity of the reference average out the
    * scatter of the geodesic matches (a match is only as precise as the target's vertex
    * spacing and the near-isometry of the motion) instead of copying it, while the
    * closest-point rounds still bring the surface onto the target.
    * \throws KinematicsException unless positive and finite.
    */
  void
  setConstraintWeight (double weight);

  /** \brief The ARAP constraint weight lambda (default 0.03). */
  double
  getConstraintWeight () const { return constraint_weight_; }

  /** \brief Closest-point refinement rounds after the geodesic one (default 16; 0: none).
    * \throws KinematicsException when negative.
    */
  void
  setRefinementRounds (int rounds);

  /** \brief Closest-point refinement rounds (default 16). */
  int
  getRefinementRounds () const { return refinement_rounds_; }

  /** \brief Over-relaxation of the closest-point rounds (default kDefaultRefinementRelaxation):
    * each round but the last moves the surface this many times as far as its ARAP iteration
    * did (1: plain rounds). The rounds converge linearly, so longer steps reach in 16 rounds
    * what plain ones reach in more (doc/alignment.md).
    * \throws KinematicsException unless in (0, 2).
    */
  void
  setRefinementRelaxation (double factor);

  /** \brief Over-relaxation of the closest-point rounds. */
  double
  getRefinementRelaxation () const { return relaxation_; }

  /** \brief ARAP iterations of each refinement round (default 1).
    * \throws KinematicsException when below 1.
    */
  void
  setRefinementIterations (int iterations);

  /** \brief ARAP iterations of each refinement round (default 1). */
  int
  getRefinementIterations () const { return refinement_iterations_; }

  /** \brief Matches farther than this many medians are rejected (default 3, see the class
    * description). \throws KinematicsException unless > 0 (infinity: no rejection).
    */
  void
  setRejectionFactor (double factor);

  /** \brief Rejection factor (default 3). */
  double
  getRejectionFactor () const { return rejection_factor_; }

  /** \brief Weight of the distance from the neighbouring frame's position in the match of
    * eq. (5) (default 1; 0: nearest geodesic coordinates alone, as the paper). The match
    * minimises squared coordinate distance per leaf + this weight x squared distance from the
    * vertex's position in the neighbouring frame, over every target vertex: coordinates fix
    * where along the limbs a vertex lies, the small motion between frames fixes where round
    * them (see the class description).
    * \throws KinematicsException when negative or not finite.
    */
  void
  setGuessWeight (double weight);

  /** \brief Weight of the distance from the neighbouring frame's position (default 1). */
  double
  getGuessWeight () const { return guess_weight_; }

  /** \brief Compression of the geodesic coordinates in the match, as a fraction of the
    * reference's bounding-box diagonal (default 0: none, as the paper). With c this fraction
    * of the diagonal, each coordinate x becomes c log (1 + x / c), so that a vertex's near
    * leaves weigh more than its far ones: the path to a far leaf crosses more joints, and its
    * length changes as they bend (beyond the paper; doc/alignment.md has the figures).
    * \throws KinematicsException when negative or not finite.
    */
  void
  setCoordinateCompression (double fraction);

  /** \brief Compression of the geodesic coordinates (default 0: none). */
  double
  getCoordinateCompression () const { return compression_; }

  /** \brief Passes of rigidity reweighting after the first alignment of an interval (default
    * 1; 0: none, as the paper). Each pass measures, per edge, the RMS angle between its two
    * vertices' ARAP rotations over the interval's frames, scales the edge's weight by
    * softenedBendScales () of it and aligns the interval again: the reference becomes soft where
    * it bent and stays stiff elsewhere, so that it bends at its joints rather than all along
    * its limbs (an iteratively reweighted fit of a piecewise-rigid deformation). Each pass
    * costs one more alignment. Intervals of fewer than kRigidityPassMinimumFrames frames are
    * aligned once.
    * \throws KinematicsException when negative.
    */
  void
  setRigidityPasses (int passes);

  /** \brief Passes of rigidity reweighting (default 1). */
  int
  getRigidityPasses () const { return rigidity_passes_; }

  /** \brief Threads (default 0: all hardware threads; 1: none besides the caller). The two
    * chains of frames on either side of the reference run in parallel, and so do the frames'
    * leaf detection (and mu, when it is computed here); results do not depend on it.
    * \throws KinematicsException when negative.
    */
  void
  setThreads (int threads);

  /** \brief Threads (default 0: all hardware threads). */
  int
  getThreads () const { return threads_; }

  /** \brief Receives progress reports (stage "alignment", frames done). */
  void
  setProgressCallback (ProgressCallback callback) { progress_ = std::move (callback); }

  /** \brief Aligns every interval into \a output (one AlignedInterval per interval).
    * \throws KinematicsException when there is no sequence, the intervals do not lie inside
    * it, the mu given has the wrong size, or a frame has no vertex.
    */
  void
  align (std::vector<AlignedInterval>& output);

  /** \brief Per input frame, the number of leaves detected there (after align ()). */
  const std::vector<int>&
  getLeafCounts () const { return leaf_counts_; }

  /** \brief Per input frame, the leaves detected there (after align ()). */
  const std::vector<std::vector<LeafCandidate>>&
  getDetectedLeaves () const { return detected_; }

private:
  void
  alignInterval (const Interval& interval, AlignedInterval& result, std::size_t& done);
  /** The rigidity passes \a interval gets: none below kRigidityPassMinimumFrames frames. */
  int
  rigidityPassesOf (const Interval& interval) const;
  /** Eq. (4) for every frame of the interval (its leaves' tracks in \a result), each frame
    * scaled so that its leaf-to-leaf distances sum to the reference's, and compressed. */
  std::vector<GeodesicCoordinates>
  intervalCoordinates (const Interval& interval, const AlignedInterval& result) const;
  /** Deforms the reference onto the interval's frames, matching by \a coordinates (from
    * intervalCoordinates (); empty: closest points alone), with the ARAP edge weights scaled
    * by \a edge_scales (empty: unscaled); returns the RMS bend of every edge over the frames.
    * Only the \a final alignment stores its frames and their residuals in \a result: a
    * rigidity pass reads nothing but the bends. */
  Eigen::VectorXd
  deformInterval (const Interval& interval, AlignedInterval& result, std::size_t& done,
                  const std::vector<GeodesicCoordinates>& coordinates, const Eigen::VectorXd& edge_scales,
                  bool final);

  MeshSequence::ConstPtr sequence_;
  std::vector<Interval> intervals_;
  std::vector<int> glitch_frames_;
  std::vector<Eigen::VectorXd> mu_;
  MuFunction mu_function_;
  LeafDetector detector_;
  double tracking_ratio_ = 0.25;
  int max_bridged_ = 6;
  int arap_iterations_ = 10;
  double constraint_weight_ = 0.03;
  int refinement_rounds_ = 16;
  int refinement_iterations_ = 1;
  double relaxation_ = kDefaultRefinementRelaxation;
  double rejection_factor_ = 3.0;
  double guess_weight_ = 1.0;
  double compression_ = 0.0;
  int rigidity_passes_ = 1;
  int threads_ = 0;
  ProgressCallback progress_;
  std::vector<int> leaf_counts_;
  std::vector<std::vector<LeafCandidate>> detected_;
  std::vector<std::vector<LeafCandidate>> relaxed_;
  std::size_t progress_total_ = 0;
};

/** \brief Intervals shorter than this many frames are aligned once whatever
  * GeodesicAligner::getRigidityPasses () says: over a few frames the bends that the pass reads
  * are the first alignment's noise (TVMC thomas, intervals of 3 frames, doc/alignment.md). */
constexpr int kRigidityPassMinimumFrames = 5;

/** \brief The smallest factor softenedBendScales () gives an edge: the reference is at most
  * ten times softer at its joints than along its rigid parts. */
constexpr double kSmallestBendScale = 0.1;

/** \brief Per edge, the factor of its ARAP weight for the next rigidity pass of
  * GeodesicAligner, from its RMS \a bend (radians) in the last: (typical / bend)^2 where the
  * bend exceeds typical, the median over the edges (the bend of the rigid surface, which
  * covers most of a body), 1 elsewhere, never below kSmallestBendScale. These are the weights
  * of an iteratively reweighted least-squares step for a penalty that grows like the logarithm
  * of the bend: it favours deformations that bend at a few places (joints) and keep the rest
  * rigid, where the quadratic ARAP energy spreads every bend along the limb.
  */
Eigen::VectorXd
softenedBendScales (const Eigen::VectorXd& bend);

/** \brief Eq. (4): the geodesic coordinates of every vertex of \a mesh, its distances to the
  * \a leaves (one single-source solve per leaf with \a geodesic, set to \a mesh). A vertex
  * that a leaf cannot reach (another connected component) gets \a unreachable in that column.
  */
GeodesicCoordinates
geodesicCoordinates (GeodesicDistance& geodesic, const std::vector<int>& leaves, double unreachable);

}  // namespace kinematics
}  // namespace pcl
