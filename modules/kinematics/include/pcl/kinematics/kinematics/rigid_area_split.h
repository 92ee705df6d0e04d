#pragma once

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/kinematics/kinematic_structure.h>

namespace pcl {
namespace kinematics {

/** \brief When a rigid area of Step III.ii is really two parts (splitTwoPartAreas). */
struct RigidAreaSplitSettings
{
  /** \brief The two parts must turn against each other by at least this much (radians, the
    * 90th percentile over the frames, as a joint's bend).
    */
  double min_bend = 8.0 * 3.14159265358979323846 / 180.0;
  /** \brief Each part keeps at least this many vertices (fewer do not fix a motion against
    * the alignment noise).
    */
  int min_vertices = 30;
  /** \brief Only an area whose one motion leaves a mean squared residual above this factor
    * times the interval's noise (the median over its rigid areas) is tested: the others are
    * as rigid as the alignment can tell.
    */
  double min_residual_factor = 9.0;
  /** \brief The two motions must leave at most this fraction of the one motion's squared
    * residual: a rigid area split in two gains little more than the noise.
    */
  double max_residual_ratio = 0.5;
};

/** \brief Beyond the paper: splits each rigid area that two rigid motions explain far better
  * than one into two rigid areas and the non-rigid band between them, repeatedly, so that an
  * area with three parts ends as three.
  *
  * Why: the annuli of section 6.2 cut a limb across, and where a ring holds both sides of a
  * joint (a thigh's top ring runs through the pelvis and the other leg's groin) the
  * merge-error clustering keeps the joint inside one rigid area. A human's trunk area then
  * carries the top of a thigh, the hip has no non-rigid area, and the leg hangs from the
  * chest. The test looks at the area's vertices, not at rings: fit one motion, seed a second
  * part at the vertex it explains worst, and alternate assigning every vertex to the motion
  * that explains it better (each part kept connected) with refitting both motions.
  *
  * Only an area whose one motion leaves more than RigidAreaSplitSettings::min_residual_factor
  * times the interval's noise is tried. A split is kept when both parts hold min_vertices,
  * they turn against each other by min_bend (the joint test of section 6.3.1) and the two
  * motions leave at most max_residual_ratio of the one motion's residual.
  * \param[in] interval Step II's interval whose reference mesh \a segmentation labels
  * \param[in,out] segmentation its areas; split areas keep their chain, new areas get new
  *                labels (after the existing ones) and SurfaceArea::joint -1
  * \param[in] settings when to split
  * \return the number of splits made
  */
int
splitTwoPartAreas (const AlignedInterval& interval, IntervalSegmentation& segmentation,
                   const RigidAreaSplitSettings& settings = RigidAreaSplitSettings ());

}  // namespace kinematics
}  // namespace pcl
