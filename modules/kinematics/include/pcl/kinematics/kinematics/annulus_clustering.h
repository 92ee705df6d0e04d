#pragma once

#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/kinematics/annulus_partition.h>
#include <pcl/kinematics/kinematics/kinematic_cone.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <map>
#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A run of annuli first .. last (inclusive) that share one cluster. */
struct AnnulusRange
{
  /** \brief First annulus of the run. */
  int first = 0;
  /** \brief Last annulus of the run (inclusive). */
  int last = 0;
};

/** \brief The frame pairs (t, t') whose rigid motions the merge-errors compare: every frame
  * against \a reference when it is a frame index (>= 0), otherwise t and t + frame_step (the
  * paper's consecutive frames for a step of 1; an interval shorter than the step gives its first
  * and last frames).
  */
std::vector<std::pair<int, int>>
motionFramePairs (int frame_count, int frame_step, int reference);

/** \brief The rigid motions of a chain of annuli (a cone of section 6.1 or a cylinder of
  * section 6.2) between pairs of frames, and the averaged merge-error (eq. 12) of
  * annulus k against a cluster of the annuli before it. The clustering asks nothing else, so
  * the answers are memoised and a threshold sweep reuses them.
  *
  * It keeps references to \a frames and \a cone: both must outlive it.
  */
class AnnulusMotion
{
public:
  /** \brief Fits every annulus' own motion (its self-error, eq. 9) for every frame pair.
    * \param[in] frames the interval's aligned frames (one connectivity)
    * \param[in] cone the annuli, as vertex indices of \a frames
    * \param[in] method closed-form least squares or eq. (9)'s sum of norms
    * \param[in] floor_per_vertex the noise floor of eq. (11) per vertex, in the input's units
    * \param[in] frame_pairs the pairs of frame indices compared (motionFramePairs)
    */
  AnnulusMotion (const MeshSequence& frames, const Cone& cone, RigidFitMethod method,
                 double floor_per_vertex, std::vector<std::pair<int, int>> frame_pairs);

  /** \brief Eq. (12): the averaged merge-error of annulus \a k against the cluster of annuli
    * \a first .. k - 1.
    */
  double
  averagedMerge (int first, int k);

  /** \brief Eq. (12) read backwards: annulus k - 1 against annulus \a k alone. */
  double
  averagedMergeBackward (int k);

  /** \brief Number of annuli. */
  int
  annulusCount () const { return cone_.annulusCount (); }

private:
  double
  memoised (std::map<std::pair<int, int>, double>& memo, int key_a, int key_b, int tested,
            int cluster_first, int cluster_end);

  const MeshSequence& frames_;
  const Cone& cone_;
  RigidFitMethod method_;
  double floor_per_vertex_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<std::vector<PointPairMoments>> moments_;
  std::vector<std::vector<double>> self_;
  std::map<std::pair<int, int>, double> forward_;
  std::map<std::pair<int, int>, double> backward_;
};

/** \brief Section 6.1.2.3: from A^0 outward, A^k joins the current cluster while its averaged
  * merge-error is below \a theta_r; otherwise A^k stays alone and clustering restarts at
  * A^(k+1).
  * \param[in] motion the annuli's motions
  * \param[in] theta_r the merge threshold
  * \param[in] symmetric_seed also accept a lone seed's next annulus when the test passes read
  *            backwards (see KinematicConeEstimator::setSymmetricSeedTest)
  * \param[out] merge_errors when given, the merge-error each annulus was tested with (NaN for
  *             the annuli that started a cluster)
  * \return the clusters, in order from A^0
  */
std::vector<AnnulusRange>
clusterAnnuli (AnnulusMotion& motion, double theta_r, bool symmetric_seed,
               std::vector<double>* merge_errors);

/** \brief Number of clusters of two or more annuli (the "clustered sub-surfaces" of Fig. 11). */
int
countClustered (const std::vector<AnnulusRange>& clusters);

/** \brief Per annulus, whether it is non-rigid: the one-annulus clusters other than the first
  * (A^0 is the tip of a limb, or the start of a cylinder, and is never a joint on its own).
  */
std::vector<bool>
nonRigidFlags (const std::vector<AnnulusRange>& clusters, int annuli);

/** \brief Section 6.1.3: the non-rigid flags that all the matched cones of one track (one
  * extremity, in every interval) share. Beyond the paper, which does not say how they combine:
  * annulus k is non-rigid when at least half of the cones that have an annulus k found it
  * non-rigid. Each interval's clustering also cuts where its own alignment noise peaks, and a
  * union of three intervals' cuts turned a whole forearm into one non-rigid run (contact
  * sequences, seeds 501–507: recall 0.53 with the union, 0.66 with this vote). With one or
  * two cones it is their union.
  * \param[in] cone_flags per cone, nonRigidFlags () of its clusters (any annulus counts)
  * \return per annulus up to the longest cone's count, whether it is non-rigid on the track
  */
std::vector<bool>
sharedNonRigidFlags (const std::vector<std::vector<bool>>& cone_flags);

/** \brief Areas from per-annulus non-rigid flags: each run of non-rigid annuli is one
  * non-rigid area (section 6.1.2.3: contiguous non-rigid sub-surfaces form one joint), the runs
  * between them are rigid areas. Labels are numbered from \a next_label, which is advanced.
  */
std::vector<ConeArea>
areasFromFlags (const std::vector<bool>& flags, const Cone& cone, int& next_label);

/** \brief Labels \a vertices with \a label in the per-vertex \a labels (-1: none yet). Areas
  * overlap where cones meet, and a vertex in two areas takes the non-rigid one: the joint
  * between two limbs is what the overlap shows. \a labelled_non_rigid[v] records the kind of
  * v's label; both vectors have one entry per vertex.
  */
void
labelArea (const std::vector<int>& vertices, int label, bool non_rigid, std::vector<int>& labels,
           std::vector<bool>& labelled_non_rigid);

}  // namespace kinematics
}  // namespace pcl
