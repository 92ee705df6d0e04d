#pragma once

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/kinematics/kinematic_cone.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Step III.i of Mukasa et al. 2014 (section 6.1.1.1, 6.1.2): per interval and leaf, the
  * cone of annuli on the reference mesh, the annuli's rigid motions between consecutive frames,
  * and the merge-error clustering into a kinematic cone of rigid and non-rigid areas.
  *
  * \code
  * pcl::kinematics::KinematicConeEstimator estimator;
  * estimator.setInputIntervals (aligned);          // Step II's output
  * estimator.setAutoMergeThreshold (true);         // or setMergeThreshold (1.2)
  * pcl::kinematics::KinematicConeResult cones;
  * estimator.estimate (cones);
  * \endcode
  *
  * With several intervals (setIntegrateIntervals, default on), cones are matched between
  * contiguous intervals by their leaves at the boundary frames (6.1.1.2), erroneous cones are
  * rejected (eq. 7, 6.1.1.3, and beyond the paper cones that a contact cut short:
  * setMinimumAnnulusRatio), cones missing from an interval are mapped into it (eq. 8,
  * 6.1.1.4) and the non-rigid annulus labels are shared by all matched cones (6.1.3), by the
  * vote of sharedNonRigidFlags ().
  */
class KinematicConeEstimator
{
public:
  using Ptr = std::shared_ptr<KinematicConeEstimator>;
  using ConstPtr = std::shared_ptr<const KinematicConeEstimator>;

  /** \brief The paper's merge threshold theta_r (section 6.1.2.3, Fig. 11). */
  static constexpr double kDefaultMergeThreshold = 1.2;
  /** \brief The paper's annulus width: 1/25 of the largest geodesic distance from the leaf. */
  static constexpr double kDefaultAnnulusWidthFraction = 1.0 / 25.0;
  /** \brief Default noise floor per vertex, as a fraction of the bounding-box diagonal. */
  static constexpr double kDefaultNoiseFloor = 1e-4;

  /** \brief An estimator with the paper's settings. */
  KinematicConeEstimator () = default;

  /** \brief One interval to process. */
  void
  setInputInterval (const AlignedInterval::ConstPtr& interval) { intervals_ = {interval}; }

  /** \brief The intervals to process (Step II's output), in sequence order. */
  void
  setInputIntervals (const std::vector<AlignedInterval::ConstPtr>& intervals)
  {
    intervals_ = intervals;
  }

  /** \brief The intervals to process, copied. */
  void
  setInputIntervals (const std::vector<AlignedInterval>& intervals);

  /** \brief The intervals to process. */
  const std::vector<AlignedInterval::ConstPtr>&
  getInputIntervals () const { return intervals_; }

  /** \brief A fixed merge threshold theta_r (default 1.2); turns the automatic choice off. */
  void
  setMergeThreshold (double theta_r)
  {
    merge_threshold_ = theta_r;
    automatic_ = false;
  }

  /** \brief The fixed merge threshold theta_r. */
  double
  getMergeThreshold () const { return merge_threshold_; }

  /** \brief Chooses theta_r by sweeping it and keeping the value that maximises the number of
    * clustered sub-surfaces (the paper's criterion, Fig. 11); ties go to the value nearest
    * getMergeThreshold (). Default off.
    */
  void
  setAutoMergeThreshold (bool automatic) { automatic_ = automatic; }

  /** \brief Whether theta_r is chosen automatically. */
  bool
  getAutoMergeThreshold () const { return automatic_; }

  /** \brief The values the automatic choice tries: lowest .. highest by step (default 1.0 ..
    * 2.0 by 0.05).
    */
  void
  setMergeThresholdSweep (double lowest, double highest, double step);

  /** \brief Annulus width as a fraction of the largest geodesic distance from the leaf
    * (default 1/25, the paper's footnote 1).
    */
  void
  setAnnulusWidthFraction (double fraction) { width_fraction_ = fraction; }

  /** \brief Annulus width as a fraction of the largest geodesic distance from the leaf. */
  double
  getAnnulusWidthFraction () const { return width_fraction_; }

  /** \brief The residual per vertex that is no evidence of non-rigidity, as a fraction of the
    * reference mesh's bounding-box diagonal (default 1e-4); see mergeError ().
    */
  void
  setNoiseFloor (double fraction) { noise_floor_ = fraction; }

  /** \brief The noise floor per vertex (fraction of the diagonal). */
  double
  getNoiseFloor () const { return noise_floor_; }

  /** \brief How rigid motions are fitted (default LeastSquares, the closed form; SumOfNorms
    * is the paper's eq. (9) criterion with Ceres, much slower). Measured on six generated
    * bodies (tests/kinematics, seeds 101-106): SumOfNorms put 97 of 108 bending joints in a
    * non-rigid area against 94, and 81 of 98 non-rigid areas within 3% of a joint against 87
    * of 101, at about 130 times the cost (0.14 s against 1.3 ms per frame at 10,000 vertices).
    */
  void
  setRigidFitMethod (RigidFitMethod method) { fit_method_ = method; }

  /** \brief How rigid motions are fitted. */
  RigidFitMethod
  getRigidFitMethod () const { return fit_method_; }

  /** \brief Frames compared by the rigid motions: t and t + step (default 1, the paper's
    * consecutive frames). Wider steps see larger motions against the same per-frame noise;
    * an interval shorter than the step uses its first and last frames.
    */
  void
  setFrameStep (int step) { frame_step_ = step; }

  /** \brief Frames compared by the rigid motions: t and t + step. */
  int
  getFrameStep () const { return frame_step_; }

  /** \brief Whether the rigid motions compare every frame with the interval's reference frame
    * instead of frame t with t + step (default false: the paper's consecutive frames). Beyond
    * the paper: the motion since the reference frame grows with the bend of a joint, while
    * the per-frame jitter of Step II's alignment does not, so a joint stands out of the noise
    * that hides it between consecutive frames. setFrameStep () is then unused.
    */
  void
  setCompareWithReference (bool compare) { compare_with_reference_ = compare; }

  /** \brief Whether every frame is compared with the reference frame. */
  bool
  getCompareWithReference () const { return compare_with_reference_; }

  /** \brief Whether a cluster restarted after a non-rigid annulus (a lone seed) also merges
    * its next annulus when the test passes read backwards, the seed cast by the next annulus'
    * motion (default false: the paper's one-way test). The merge-error divides by the tested
    * annulus' self-error, so the one-way test of a rigid annulus against a lone seed that
    * still lies in a joint's blend zone fails although the two move alike; the backward test
    * divides by the seed's own, larger self-error. Without it, a joint's neighbour annulus
    * starts a chain of one-annulus clusters that fuses two joints into one non-rigid area.
    */
  void
  setSymmetricSeedTest (bool symmetric) { symmetric_seed_ = symmetric; }

  /** \brief Whether a lone seed is tested both ways. */
  bool
  getSymmetricSeedTest () const { return symmetric_seed_; }

  /** \brief Geodesic distances for the annuli (default FastMarching, the smoother rings). */
  void
  setGeodesicMethod (GeodesicMethod method) { geodesic_method_ = method; }

  /** \brief Geodesic method for the annuli. */
  GeodesicMethod
  getGeodesicMethod () const { return geodesic_method_; }

  /** \brief Connected pieces of a ring smaller than this are slivers, not limbs (default 3). */
  void
  setMinPieceVertices (int count) { min_piece_vertices_ = count; }

  /** \brief Smallest piece of a ring that counts as a limb. */
  int
  getMinPieceVertices () const { return min_piece_vertices_; }

  /** \brief Whether cones are matched, rejected, mapped and share labels across contiguous
    * intervals (default true; no effect with one interval).
    */
  void
  setIntegrateIntervals (bool integrate) { integrate_ = integrate; }

  /** \brief Whether cones are integrated across intervals. */
  bool
  getIntegrateIntervals () const { return integrate_; }

  /** \brief The threshold theta of eq. (7), how far a leaf may move between the boundary frames
    * of two intervals, as a fraction of the reference mesh's bounding-box diagonal (default
    * 0.1: the generated 24-frame test motions move a tip by up to 5% of the diagonal per
    * frame); matched leaves farther apart mark one of the two cones as erroneous.
    */
  void
  setLeafMatchDistance (double fraction) { leaf_match_distance_ = fraction; }

  /** \brief The threshold theta of eq. (7) (fraction of the diagonal). */
  double
  getLeafMatchDistance () const { return leaf_match_distance_; }

  /** \brief Beyond the paper: a cone matched across intervals (eq. 7 satisfied) that has fewer
    * than this fraction of its partner's annuli is rejected as cut short, and its partner is
    * mapped into its interval by eq. (8) instead (default 0.5; 0: off, as the paper).
    *
    * Why: a hand that touches the head keeps its leaf, so its cone is matched, but the ring
    * through the contact closes after a few annuli and the cone holds no joint of the arm
    * (3 to 5 annuli against 19 to 21 on the generated contact sequences); the paper's own rule
    * of section 6.1.1.3, that a cone with fewer annuli is the erroneous one, then applies.
    * Without a contact, the same limb's cones differ by at most 20% on those sequences, but by
    * 38% on the real capture tvmc/thomas (10 annuli against 16), hence one half.
    */
  void
  setMinimumAnnulusRatio (double ratio) { minimum_annulus_ratio_ = ratio; }

  /** \brief The fraction of its partner's annuli below which a matched cone is rejected. */
  double
  getMinimumAnnulusRatio () const { return minimum_annulus_ratio_; }

  /** \brief Receives progress reports (stage "cones", intervals done). */
  void
  setProgressCallback (ProgressCallback callback) { progress_ = std::move (callback); }

  /** \brief Builds the kinematic cones of every input interval into \a result.
    * \throws KinematicsException on no input, an interval whose frames do not share one
    * connectivity, a reference frame outside the interval, a leaf vertex out of range, or
    * invalid settings.
    */
  void
  estimate (KinematicConeResult& result) const;

private:
  std::vector<AlignedInterval::ConstPtr> intervals_;
  double merge_threshold_ = kDefaultMergeThreshold;
  bool automatic_ = false;
  double sweep_lowest_ = 1.0;
  double sweep_highest_ = 2.0;
  double sweep_step_ = 0.05;
  double width_fraction_ = kDefaultAnnulusWidthFraction;
  double noise_floor_ = kDefaultNoiseFloor;
  RigidFitMethod fit_method_ = RigidFitMethod::LeastSquares;
  GeodesicMethod geodesic_method_ = GeodesicMethod::FastMarching;
  int min_piece_vertices_ = 3;
  int frame_step_ = 1;
  bool symmetric_seed_ = false;
  bool compare_with_reference_ = false;
  bool integrate_ = true;
  double leaf_match_distance_ = 0.1;
  double minimum_annulus_ratio_ = 0.5;
  ProgressCallback progress_;
};

}  // namespace kinematics
}  // namespace pcl
