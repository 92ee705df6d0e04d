#pragma once

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/kinematics/kinematic_cone.h>
#include <pcl/kinematics/kinematics/kinematic_structure.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

namespace pcl {
namespace kinematics {

/** \brief How Step III.ii clusters the annuli of its cylinders: Step III.i's settings (see
  * KinematicConeEstimator), plus how much a cone's rigid area may overlap other cones before it
  * counts as part of the undefined area.
  */
struct CylinderSettings
{
  /** \brief The merge threshold theta_r (eq. 12). */
  double theta_r = 1.2;
  /** \brief How rigid motions are fitted. */
  RigidFitMethod fit_method = RigidFitMethod::LeastSquares;
  /** \brief Noise floor per vertex, as a fraction of the reference's bounding-box diagonal. */
  double noise_floor = 1e-4;
  /** \brief Frames t and t + frame_step are compared. */
  int frame_step = 1;
  /** \brief Every frame is compared with the reference frame instead (frame_step unused). */
  bool compare_with_reference = false;
  /** \brief Whether a lone seed is tested both ways. */
  bool symmetric_seed = false;
  /** \brief Pieces of a ring smaller than this are slivers. */
  int min_piece_vertices = 3;
  /** \brief A cone's rigid area of which more than this fraction of vertices lies in other
    * cones is an overlap (section 6.2.1): it and everything beyond it are cut off.
    */
  double overlap_fraction = 0.2;
};

/** \brief Step III.ii (section 6.2) on one interval: the kinematic cones are cut where their
  * rigid areas overlap (6.2.2); then, as long as some of the surface is undefined, every cone
  * and cylinder is extended into it with annuli grown from its outermost area, the extension of
  * widest geodesic range is clustered like a cone (6.2.3) and becomes a kinematic cylinder, and
  * the loop repeats (6.2.4). What no extension can reach (slivers, pieces cut off by the
  * cylinders) joins the nearest area, so every vertex is labelled whenever the interval has a
  * cone.
  * \param[in] interval Step II's interval (aligned frames, one connectivity)
  * \param[in] cones Step III.i's cones of that interval
  * \param[in] settings the clustering settings
  * \return the areas (cones first, then cylinders) and the label of every reference vertex
  */
IntervalSegmentation
growKinematicCylinders (const AlignedInterval& interval, const IntervalCones& cones,
                        const CylinderSettings& settings);

}  // namespace kinematics
}  // namespace pcl
