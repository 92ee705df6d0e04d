#pragma once

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/kinematics/bone_length_optimizer.h>
#include <pcl/kinematics/kinematics/kinematic_cone_estimator.h>
#include <pcl/kinematics/kinematics/kinematic_structure.h>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Step III.i settings that do better than the paper's on every body measured
  * (doc/kinematics.md): annuli of 1/40 of the leaf's extent, every frame compared with the
  * interval's reference frame, a noise floor of 1e-3 of the diagonal, the two-way seed test,
  * and theta_r = auto (the paper's own criterion, Fig. 11: most clustered sub-surfaces).
  * kinematic_estimate uses them by default.
  */
KinematicConeEstimator
recommendedConeSettings ();

/** \brief Step III of Mukasa et al. 2014 as a whole: from Step II's aligned intervals to a
  * tree of joints with one length per bone.
  *
  * - III.i (section 6.1): kinematic cones, by KinematicConeEstimator (configure it with
  *   setConeEstimator, or the merge threshold with setMergeThreshold / setAutoMergeThreshold).
  * - III.ii (section 6.2): kinematic cylinders grown into the undefined area until every vertex
  *   is rigid or non-rigid (growKinematicCylinders).
  * - III.iii (section 6.3): joints at the per-frame centroids of the non-rigid areas; candidate
  *   bones between joints whose areas touch each other or one rigid part; leaf bones from each
  *   tip to the geodesically nearest joint; joints of contiguous intervals identified at their
  *   boundary frames; the redundant bones removed by a minimum spanning tree weighted by length
  *   variation (6.3.2); the bone lengths fixed by BoneLengthOptimizer, which also places the
  *   joints a frame did not measure (a tip hidden by contact) and marks them inferred.
  *
  * \code
  * pcl::kinematics::KinematicEstimator estimator;
  * estimator.setInputIntervals (aligned);          // Step II's output
  * estimator.setAutoMergeThreshold (true);         // or setMergeThreshold (1.2)
  * pcl::kinematics::KinematicStructure structure;
  * estimator.estimate (structure);
  * pcl::kinematics::io::writeSkeleton ("skeleton.json", structure.skeleton);
  * \endcode
  */
class KinematicEstimator
{
public:
  using Ptr = std::shared_ptr<KinematicEstimator>;
  using ConstPtr = std::shared_ptr<const KinematicEstimator>;

  /** \brief Default distance within which joints of contiguous intervals are the same joint,
    * as a fraction of the bounding-box diagonal (EVALUATION.md's matching radius). */
  static constexpr double kDefaultJointMatchDistance = 0.05;
  /** \brief Default distance within which two joints of one interval are one joint: 0, off
    * (setCoincidentJointDistance ()). */
  static constexpr double kDefaultCoincidentJointDistance = 0.0;
  /** \brief Default fraction of a cone's rigid area inside other cones that makes it an
    * overlap (section 6.2.1). */
  static constexpr double kDefaultOverlapFraction = 0.2;
  /** \brief Default smallest bend of a joint over an interval, degrees. */
  static constexpr double kDefaultMinimumBend = 8.0;
  /** \brief Default of setMinimumFitGain () (fraction of the diagonal): off, as 3e-4 raises
    * precision but costs the humans some recall and Step III about 2 s (doc/kinematics.md). */
  static constexpr double kDefaultMinimumFitGain = 0.0;
  /** \brief Default of setMinimumBoneLength () (fraction of the diagonal): a little more than
    * an annulus of recommendedConeSettings () on a human. */
  static constexpr double kDefaultMinimumBoneLength = 0.03;
  /** \brief Default smallest range of a limb joint's bone angle over the sequence, degrees. */
  static constexpr double kDefaultMinimumArticulation = 8.0;
  /** \brief Default smallest number of intervals a joint (not a tip) is measured in. */
  static constexpr int kDefaultMinimumIntervalsSeen = 2;

  /** \brief An estimator with the paper's settings (see recommendedConeSettings () for
    * better ones). */
  KinematicEstimator () = default;

  /** \brief The intervals to process (Step II's output), in sequence order, covering the
    * sequence's frames 0 .. F-1.
    */
  void
  setInputIntervals (const std::vector<AlignedInterval::ConstPtr>& intervals) { intervals_ = intervals; }

  /** \brief The intervals to process, copied. */
  void
  setInputIntervals (const std::vector<AlignedInterval>& intervals);

  /** \brief The intervals to process. */
  const std::vector<AlignedInterval::ConstPtr>&
  getInputIntervals () const { return intervals_; }

  /** \brief Step III.i's settings (annulus width, frame step, noise floor, theta_r, ...); its
    * own input intervals are ignored. Step III.ii clusters its cylinders with the same settings.
    */
  void
  setConeEstimator (const KinematicConeEstimator& estimator) { cones_ = estimator; }

  /** \brief Step III.i's settings. */
  const KinematicConeEstimator&
  getConeEstimator () const { return cones_; }

  /** \brief A fixed merge threshold theta_r (default 1.2, section 6.1.2.3). */
  void
  setMergeThreshold (double theta_r) { cones_.setMergeThreshold (theta_r); }

  /** \brief The fixed merge threshold theta_r. */
  double
  getMergeThreshold () const { return cones_.getMergeThreshold (); }

  /** \brief Chooses theta_r by the paper's criterion (most clustered sub-surfaces, Fig. 11). */
  void
  setAutoMergeThreshold (bool automatic) { cones_.setAutoMergeThreshold (automatic); }

  /** \brief Whether theta_r is chosen automatically. */
  bool
  getAutoMergeThreshold () const { return cones_.getAutoMergeThreshold (); }

  /** \brief Fraction of a cone's rigid area inside other cones above which it is cut off as an
    * overlap (default 0.2; section 6.2.1).
    */
  void
  setOverlapFraction (double fraction) { overlap_fraction_ = fraction; }

  /** \brief The overlap fraction. */
  double
  getOverlapFraction () const { return overlap_fraction_; }

  /** \brief Distance within which a joint of one interval, at its first frame, is the joint of
    * the previous intervals at their last known position, as a fraction of the bounding-box
    * diagonal (default 0.05).
    */
  void
  setJointMatchDistance (double fraction) { joint_match_distance_ = fraction; }

  /** \brief The joint match distance (fraction of the diagonal). */
  double
  getJointMatchDistance () const { return joint_match_distance_; }

  /** \brief Two joints of one interval whose positions stay within this distance of each
    * other on average are one joint, at the mean of the two (fraction of the bounding-box
    * diagonal; default 0: off, as the paper). Beyond the paper: where cones overlap, one joint
    * gets a non-rigid area in each, a little apart, and the tree then has it twice. At 0.035
    * (half the smallest distance between two bending joints of the generated bodies) precision
    * rises and the mean joint error rises a little (doc/kinematics.md has the figures); keep it
    * below half the distance between the body's closest joints.
    */
  void
  setCoincidentJointDistance (double fraction) { coincident_joint_distance_ = fraction; }

  /** \brief The coincident joint distance (fraction of the diagonal). */
  double
  getCoincidentJointDistance () const { return coincident_joint_distance_; }

  /** \brief The two ends of a bone of the tree shorter than this on average, neither a tip,
    * are one joint, at the mean of the two (uniteShortBones (); fraction of the bounding-box
    * diagonal; default kDefaultMinimumBoneLength; 0: off, as the paper). Beyond the paper: Step
    * III cannot place two joints nearer than about an annulus, and one measured twice (by
    * overlapping cones, or by two intervals) leaves a false joint beside the true one. Keep it
    * below the shortest bone of the body that Step III can resolve.
    */
  void
  setMinimumBoneLength (double fraction) { minimum_bone_length_ = fraction; }

  /** \brief The minimum bone length (fraction of the diagonal). */
  double
  getMinimumBoneLength () const { return minimum_bone_length_; }

  /** \brief A joint whose neighbouring rigid areas turn against each other by less than this
    * over an interval (degrees; the 90th percentile over its frames after Step II, the largest
    * turn where the frames came with one connectivity and are exact) is dropped there: its areas
    * become rigid and its bones are contracted (default 8; 0: keep every joint). A merge-error
    * cluster boundary inside a rigid segment is alignment noise, and a joint that bends less
    * than a few degrees cannot be told from a rigid segment. Where every joint of an interval
    * bends less (a capture too short or too still), all are kept, with a warning.
    */
  void
  setMinimumBend (double degrees) { minimum_bend_ = degrees; }

  /** \brief The minimum bend (degrees). */
  double
  getMinimumBend () const { return minimum_bend_; }

  /** \brief A joint of an interval whose neighbouring rigid areas, fitted to the input surfaces
    * as one rigid body, lie on them within this of how they lie with their own motions
    * (separateFitGain (), the RMS misfit left by ignoring the joint, fraction of the diagonal;
    * default 0: off) is dropped there as setMinimumBend () drops a stiff one. Beyond the
    * paper: between Step II's aligned frames a piece of one rigid segment can seem to turn by
    * tens of degrees (the alignment bends a limb where the input does not), and a blend area of
    * the trunk can seem to bend against its neighbours; the input surfaces tell. Only where
    * joints are placed on the input (setFitPartsToInput ()) and Step II deformed the interval.
    */
  void
  setMinimumFitGain (double fraction) { minimum_fit_gain_ = fraction; }

  /** \brief The minimum fit gain (fraction of the diagonal). */
  double
  getMinimumFitGain () const { return minimum_fit_gain_; }

  /** \brief A joint of two bones, inside one limb or in line with its neighbours, whose bone
    * angle varies by less than this over the sequence is removed from the tree and its bones
    * become one (removeStraightJoints (), degrees; default 8: EVALUATION.md's 10 degrees of a
    * joint that bends, read on the 5th to 95th percentile, or on the whole range where no
    * interval was deformed by Step II; 0: keep every joint). Nothing is removed where every
    * joint of every interval is stiff (setMinimumBend ()): there a cut cannot be told from a
    * joint by its bend. Beyond the paper: a mid-segment non-rigid area left by alignment noise
    * can pass setMinimumBend () against a neighbouring area that reaches across the real joint,
    * yet the joints on either side of it stay in line.
    */
  void
  setMinimumArticulation (double degrees) { minimum_articulation_ = degrees; }

  /** \brief The minimum articulation (degrees). */
  double
  getMinimumArticulation () const { return minimum_articulation_; }

  /** \brief Whether a rigid area of Step III.ii that two rigid motions explain far better than
    * one is split into two rigid areas and a non-rigid band between them (splitTwoPartAreas ();
    * default true; false: the paper's areas). Beyond the paper: where one ring of the annuli
    * holds both sides of a joint (the groin, the armpit), the merge-error clustering cannot
    * cut there, and the hip or shoulder had no joint of its own. The two parts must turn
    * against each other by setMinimumBend ().
    */
  void
  setSplitTwoPartAreas (bool split) { split_two_part_areas_ = split; }

  /** \brief Whether two-part rigid areas are split. */
  bool
  getSplitTwoPartAreas () const { return split_two_part_areas_; }

  /** \brief Whether a non-rigid area of Step III.ii that holds two joints is split into two
    * non-rigid areas and the rigid middle between them (splitCompoundJointAreas (); default
    * true; false: one joint per area, as in the paper). Beyond the paper: where the bone between
    * two joints is short (a quadruped's upper arm), their skin blends meet and the clustering
    * makes one non-rigid area of both; the split is made where the area's two sides share no
    * pivot and each shares one with the middle. Both joints must bend by setMinimumBend ().
    */
  void
  setSplitJointAreas (bool split) { split_joint_areas_ = split; }

  /** \brief Whether non-rigid areas holding two joints are split. */
  bool
  getSplitJointAreas () const { return split_joint_areas_; }

  /** \brief Whether each joint is placed by its neighbouring rigid areas' motions fitted to the
    * input surfaces (default true) rather than to Step II's aligned frames. Beyond the paper:
    * Step II lets a limb slide along its own axis (its geodesic coordinates change as its
    * joints bend), and the joint's pivot moves with the slide; the area itself is rigid, and
    * point-to-plane ICP of its reference vertices onto each input frame
    * (refineRigidMotionOnSurface ()) puts it where its own shape fits. The bend test
    * (setMinimumBend ()) still reads Step II's motions. No effect on intervals that Step II did
    * not deform.
    */
  void
  setFitPartsToInput (bool fit) { fit_parts_to_input_ = fit; }

  /** \brief Whether joints are placed by rigid areas fitted to the input surfaces. */
  bool
  getFitPartsToInput () const { return fit_parts_to_input_; }

  /** \brief A joint (not a tip) measured in fewer intervals than this is dropped, its bones
    * contracted (default 2, capped at the number of intervals; 1: keep every joint). Contact
    * cuts a sequence into short intervals whose own non-rigid areas, unpaired with any other
    * interval's, are mostly noise, while a joint the body really has is found in most of them.
    * When no joint but the tips would be left, every joint is kept.
    */
  void
  setMinimumIntervalsSeen (int intervals) { minimum_intervals_seen_ = intervals; }

  /** \brief The minimum number of intervals a joint is measured in. */
  int
  getMinimumIntervalsSeen () const { return minimum_intervals_seen_; }

  /** \brief The bone-length optimisation's settings (smoothness, iterations); its input is
    * ignored.
    */
  void
  setBoneLengthOptimizer (const BoneLengthOptimizer& optimizer) { bones_ = optimizer; }

  /** \brief The bone-length optimisation's settings. */
  const BoneLengthOptimizer&
  getBoneLengthOptimizer () const { return bones_; }

  /** \brief Receives progress reports (stages "cones", "cylinders", "skeleton"). */
  void
  setProgressCallback (ProgressCallback callback) { progress_ = std::move (callback); }

  /** \brief Runs Step III.
    * \param[out] structure the joint tree with fixed bone lengths and per-frame positions, the
    *             cones, and every interval's rigid and non-rigid areas
    * \throws KinematicsException on no input, intervals that do not cover the frames in order,
    *         invalid settings, or when no joint is found at all (nothing bent in any interval),
    *         saying which.
    */
  void
  estimate (KinematicStructure& structure) const;

private:
  std::vector<AlignedInterval::ConstPtr> intervals_;
  KinematicConeEstimator cones_;
  BoneLengthOptimizer bones_;
  double overlap_fraction_ = kDefaultOverlapFraction;
  double joint_match_distance_ = kDefaultJointMatchDistance;
  double coincident_joint_distance_ = kDefaultCoincidentJointDistance;
  double minimum_bend_ = kDefaultMinimumBend;
  double minimum_fit_gain_ = kDefaultMinimumFitGain;
  double minimum_articulation_ = kDefaultMinimumArticulation;
  double minimum_bone_length_ = kDefaultMinimumBoneLength;
  int minimum_intervals_seen_ = kDefaultMinimumIntervalsSeen;
  bool split_two_part_areas_ = true;
  bool split_joint_areas_ = true;
  bool fit_parts_to_input_ = true;
  ProgressCallback progress_;
};

}  // namespace kinematics
}  // namespace pcl
