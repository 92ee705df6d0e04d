#pragma once

#include <pcl/kinematics/common/interval.h>
#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/kinematics/kinematic_cone.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Whether an area came from a kinematic cone (6.1) or a kinematic cylinder (6.2). */
enum class ChainKind
{
  /** \brief Annuli grown from a leaf (Step III.i). */
  Cone,
  /** \brief Annuli grown into the undefined area from the end of a cone or cylinder
    * (Step III.ii). */
  Cylinder
};

/** \brief A rigid or non-rigid area of an interval's reference mesh after Step III.ii. */
struct SurfaceArea
{
  /** \brief Area id, unique within the interval (the per-vertex label). */
  int label = -1;
  /** \brief Rigid part or joint. */
  AreaKind kind = AreaKind::Rigid;
  /** \brief The chain of annuli the area belongs to. */
  ChainKind chain_kind = ChainKind::Cone;
  /** \brief Index of that chain in the interval (cones first, in IntervalCones order, then the
    * cylinders in the order they were grown).
    */
  int chain = -1;
  /** \brief The area's vertices in the reference mesh, ascending. */
  std::vector<int> vertices;
  /** \brief The skeleton joint this non-rigid area became (-1 for a rigid area). */
  int joint = -1;
};

/** \brief One interval's surface segmented into rigid and non-rigid areas (Step III.ii). */
struct IntervalSegmentation
{
  /** \brief The frames covered. */
  Interval interval;
  /** \brief The input frame whose mesh the vertex indices refer to. */
  int reference_frame = 0;
  /** \brief The areas of the cones (cut where they overlap, 6.2.2) and of the cylinders. */
  std::vector<SurfaceArea> areas;
  /** \brief labels[v]: the area (SurfaceArea::label) of reference vertex v; -1 only where the
    * surface had no cone to grow from. A vertex in two areas takes the non-rigid one.
    */
  std::vector<int> labels;
  /** \brief Number of kinematic cylinders grown. */
  int cylinder_count = 0;
};

/** \brief What KinematicEstimator found: the whole of Step III. */
struct KinematicStructure
{
  using Ptr = std::shared_ptr<KinematicStructure>;
  using ConstPtr = std::shared_ptr<const KinematicStructure>;

  /** \brief The joint tree, one position per joint and frame with the bone lengths fixed, the
    * bone lengths and the intervals: the content of skeleton.json. Skeleton::inferred marks
    * the positions that were not measured: those of the fixed-length skeleton of the
    * neighbouring frames (a hidden tip), or carried by the surface (carried_positions).
    */
  Skeleton skeleton;
  /** \brief The same tree before the bone lengths were fixed: each joint where it was measured
    * (the centre of rotation of its non-rigid area, or the leaf vertex of a tip) or, through an
    * interval that did not measure it, where the surface round it carried it
    * (carryJointsThroughUnmeasuredIntervals ()); empty elsewhere.
    */
  Skeleton measured;
  /** \brief Per joint: true for a tip (a leaf of the body), false for a joint measured as the
    * centroid of a non-rigid area.
    */
  std::vector<bool> is_tip;
  /** \brief Step III.i's kinematic cones (and the theta_r used). */
  KinematicConeResult cones;
  /** \brief Per interval, the rigid and non-rigid areas of its reference mesh. */
  std::vector<IntervalSegmentation> segmentations;
  /** \brief Root-mean-square distance of the fixed-length joints from the measured ones. */
  double bone_fit_rms = 0.0;
  /** \brief How many joints of the tree were united with a neighbour less than
    * KinematicEstimator::setMinimumBoneLength () away (uniteShortBones ()). */
  int short_bones_united = 0;
  /** \brief How many joints of the tree were removed as straight
    * (KinematicEstimator::setMinimumArticulation (), removeStraightJoints ()). */
  int straight_joints_removed = 0;
  /** \brief How many of the inferred positions were carried by the surface through an
    * interval that did not measure their joint (carryJointsThroughUnmeasuredIntervals ()). */
  int carried_positions = 0;
  /** \brief Problems met on the way, in words. */
  std::vector<std::string> warnings;
};

}  // namespace kinematics
}  // namespace pcl
