#pragma once

#include <pcl/kinematics/common/interval.h>
#include <pcl/kinematics/kinematics/annulus_partition.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Whether an area of a kinematic cone moves as one rigid part or is a joint. */
enum class AreaKind
{
  /** A cluster of two or more annuli that share one rigid motion. */
  Rigid,
  /** One or more contiguous one-annulus clusters: a joint. */
  NonRigid
};

/** \brief "rigid" or "non_rigid", the spelling of report.json. */
inline const char*
toString (AreaKind kind)
{
  return kind == AreaKind::Rigid ? "rigid" : "non_rigid";
}

/** \brief A rigid or non-rigid area of a kinematic cone: the annuli first_annulus ..
  * last_annulus (inclusive).
  */
struct ConeArea
{
  /** \brief Area id, unique within the interval (the per-vertex label). */
  int label = -1;
  /** \brief Rigid part or joint. */
  AreaKind kind = AreaKind::Rigid;
  /** \brief First annulus (nearest the leaf). */
  int first_annulus = 0;
  /** \brief Last annulus (inclusive). */
  int last_annulus = 0;
  /** \brief The area's vertices in the reference mesh, ascending. */
  std::vector<int> vertices;
};

/** \brief A kinematic cone (section 6.1.2.3): a leaf's cone clustered into rigid and
  * non-rigid areas.
  */
struct KinematicCone
{
  /** \brief Index of the leaf in AlignedInterval::leaves; -1 for a mapped cone. */
  int leaf = -1;
  /** \brief True when the interval has no leaf for this cone and it was mapped from a
    * contiguous interval (eq. 8, section 6.1.1.4), e.g. a hand hidden by contact.
    */
  bool mapped = false;
  /** \brief Id shared by the matched cones of one extremity across intervals. */
  int track = -1;
  /** \brief The leaf vertex in the reference mesh (for a mapped cone, the vertex nearest the
    * mapped leaf). */
  int leaf_vertex = -1;
  /** \brief The leaf's position in the reference mesh. */
  Eigen::Vector3d leaf_position = Eigen::Vector3d::Zero ();
  /** \brief The annuli (cone.annuli[k] = A^k) and the annulus width. */
  Cone cone;
  /** \brief merge_errors[k]: the averaged merge-error (eq. 12) of A^k against the cluster it
    * was tested against; NaN for the annuli that started a cluster (A^0 and each restart).
    */
  std::vector<double> merge_errors;
  /** \brief cluster_of_annulus[k]: the cluster A^k ended up in (0, 1, ... from the leaf). */
  std::vector<int> cluster_of_annulus;
  /** \brief The areas, in order from the leaf, after the label transfer across intervals
    * (section 6.1.3): an annulus is non-rigid when it is in any matched cone.
    */
  std::vector<ConeArea> areas;

  /** \brief Number of clusters of two or more annuli (the "clustered sub-surfaces" that the
    * automatic threshold maximises).
    */
  int
  clusteredSubSurfaces () const;
};

/** \brief The kinematic cones of one interval. */
struct IntervalCones
{
  /** \brief The frames covered. */
  Interval interval;
  /** \brief The input frame whose mesh the vertex indices refer to. */
  int reference_frame = 0;
  /** \brief One kinematic cone per leaf not rejected, in leaf order, then the cones mapped from
    * contiguous intervals. Cones overlap where limbs meet.
    */
  std::vector<KinematicCone> cones;
  /** \brief Leaves whose cone was rejected as erroneous (eq. 7, section 6.1.1.3). */
  std::vector<int> rejected_leaves;
  /** \brief labels[v]: the area id (ConeArea::label) of reference vertex v, -1 for undefined
    * (in no cone). A vertex in several cones (an overlap) takes a non-rigid area before a rigid
    * one, and otherwise the area of the first cone in leaf order.
    */
  std::vector<int> labels;
};

/** \brief One point of the automatic threshold sweep. */
struct ThresholdScore
{
  /** \brief The threshold theta_r tried. */
  double theta_r = 0.0;
  /** \brief Clustered sub-surfaces (clusters of >= 2 annuli) over all cones and intervals. */
  int clustered_sub_surfaces = 0;
};

/** \brief What KinematicConeEstimator found (Step III.i). */
struct KinematicConeResult
{
  using Ptr = std::shared_ptr<KinematicConeResult>;
  using ConstPtr = std::shared_ptr<const KinematicConeResult>;

  /** \brief Per input interval, in input order. */
  std::vector<IntervalCones> intervals;
  /** \brief The merge threshold theta_r used (the chosen one when automatic). */
  double theta_r = 0.0;
  /** \brief True when theta_r was chosen by the sweep. */
  bool automatic_theta_r = false;
  /** \brief The sweep, when automatic (empty otherwise). */
  std::vector<ThresholdScore> sweep;
};

}  // namespace kinematics
}  // namespace pcl
