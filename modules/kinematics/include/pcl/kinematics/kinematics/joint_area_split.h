#pragma once

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/kinematics/kinematic_structure.h>

namespace pcl {
namespace kinematics {

/** \brief When a non-rigid area of Step III.ii holds two joints (splitCompoundJointAreas). */
struct JointAreaSplitSettings
{
  /** \brief Only an area whose worst pair of rigid neighbours leaves a pivot residual
    * (pivotResidual at their least-squares pivot) above this factor times the interval's
    * typical one (the median over its non-rigid areas) is tried: the others turn about one
    * point as well as the alignment can tell.
    */
  double min_residual_factor = 3.0;
  /** \brief Each of the two joints must leave at most this fraction of the one joint's pivot
    * residual (0.5 also split single joints whose sides Step II bends, see doc/kinematics.md).
    */
  double max_residual_ratio = 0.35;
  /** \brief The rigid middle keeps at least this many vertices (fewer do not fix a motion
    * against the alignment noise).
    */
  int min_vertices = 15;
  /** \brief Every new joint must bend by at least this much (radians, as relativeTurn and a
    * joint's bend).
    */
  double min_bend = 8.0 * 3.14159265358979323846 / 180.0;
  /** \brief The most joints one area is split into: 3 (a tail's joints 7% of the diagonal
    * apart share one area) or 2 (the version before).
    */
  int max_joints = 3;
};

/** \brief Beyond the paper: splits each non-rigid area that holds two or three joints into
  * non-rigid and rigid bands in turn, one non-rigid band per joint.
  *
  * Why: where the bone between two joints is short (a quadruped's upper arm, a tail segment),
  * the skin blends of the two joints meet, no annulus between them is rigid, and the
  * merge-error clustering makes one non-rigid area of both. Its joint
  * then sits at a pivot that neither side's motion supports, and one of the two joints is
  * missing from the skeleton.
  *
  * The test is the pivot itself: the two rigid neighbours that one point serves worst (the
  * largest pivotResidual) are taken as the two sides; the area's vertices are ordered by
  * t = d_a / (d_a + d_b), their distances to either side in the reference. For n joints the
  * range of t is cut into 2n - 1 equal bands, and each odd band (the middle third for two
  * joints; the second and fourth fifths for three) is fitted with one motion. The area is
  * split when each of these motions shares a pivot with its neighbours in the chain far better
  * than the two sides do (JointAreaSplitSettings), and every new joint bends. Three joints are
  * tried first (up to max_joints): an area of three also passes as two, with a rigid middle
  * where the middle joint is. More joints are taken only where a bone of the split into one
  * fewer bends between its halves (for three: the middle third), as an area of two hinges
  * can pass as three.
  * \param[in] interval Step II's interval whose reference mesh \a segmentation labels
  * \param[in,out] segmentation its areas; a split area keeps the band next to its first
  *                neighbour, the other bands become new areas (labels after the existing
  *                ones, the same chain, SurfaceArea::joint -1)
  * \param[in] settings when to split
  * \return the number of areas split
  */
int
splitCompoundJointAreas (const AlignedInterval& interval, IntervalSegmentation& segmentation,
                         const JointAreaSplitSettings& settings = JointAreaSplitSettings ());

}  // namespace kinematics
}  // namespace pcl
