#pragma once

#include "run_report.h"

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/kinematics/kinematic_estimator.h>

#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace apps {

/** \brief The settings of Step III that kinematic_estimate exposes. */
struct KinematicsStageOptions
{
  /** \brief The merge threshold theta_r as a number (paper: 1.2), or "auto" (sweep, the
    * paper's criterion). */
  std::string theta_r = recommendedConeSettings ().getAutoMergeThreshold ()
                            ? "auto"
                            : std::to_string (recommendedConeSettings ().getMergeThreshold ());
  /** \brief Annulus width as a fraction of the largest leaf distance (paper: 1/25). */
  double annulus_width = recommendedConeSettings ().getAnnulusWidthFraction ();
  /** \brief Rigid motions compare frames t and t + frame_step (paper: 1). */
  int frame_step = recommendedConeSettings ().getFrameStep ();
  /** \brief Compare every frame with the reference frame instead of t with t + frame_step. */
  bool compare_with_reference = recommendedConeSettings ().getCompareWithReference ();
  /** \brief Noise floor of eq. (11) per vertex, fraction of the diagonal. */
  double noise_floor = recommendedConeSettings ().getNoiseFloor ();
  /** \brief Whether a lone seed annulus is also tested backwards. */
  bool symmetric_seed = recommendedConeSettings ().getSymmetricSeedTest ();
  /** \brief A matched cone with fewer than this fraction of its partner's annuli is rejected
    * and its partner mapped in its place (0: off). */
  double minimum_annulus_ratio = recommendedConeSettings ().getMinimumAnnulusRatio ();
  /** \brief Joints that bend less than this over an interval are dropped, degrees. */
  double minimum_bend = KinematicEstimator::kDefaultMinimumBend;
  /** \brief Joints whose rigid neighbours fit the input surfaces as one within this of how
    * they fit apart are dropped, fraction of the diagonal. */
  double minimum_fit_gain = KinematicEstimator::kDefaultMinimumFitGain;
  /** \brief Joints of one interval closer than this on average are one joint, fraction of the
    * diagonal (0: off). */
  double coincident_joint_distance = KinematicEstimator::kDefaultCoincidentJointDistance;
  /** \brief Limb joints whose bone angle varies less than this over the sequence are removed,
    * degrees. */
  double minimum_articulation = KinematicEstimator::kDefaultMinimumArticulation;
  /** \brief The two ends of a tree bone shorter than this on average, neither a tip, are one
    * joint, fraction of the diagonal (0: off). */
  double minimum_bone_length = KinematicEstimator::kDefaultMinimumBoneLength;
  /** \brief Whether rigid areas that two motions explain far better than one are split. */
  bool split_areas = true;
  /** \brief Whether non-rigid areas that hold two joints are split. */
  bool split_joint_areas = true;
  /** \brief Whether joints are placed by rigid areas fitted to the input surfaces. */
  bool fit_parts_to_input = true;
  /** \brief Joints measured in fewer intervals than this are dropped (capped at the count). */
  int minimum_intervals = KinematicEstimator::kDefaultMinimumIntervalsSeen;
  /** \brief Frames per second of the capture: the frame time of skeleton.bvh and rig.gltf is its inverse. */
  double frames_per_second = 30.0;
};

/** \brief theta_r from its option text: a positive number, or empty for "auto".
  * \throws KinematicsException for anything else.
  */
std::optional<double>
parseMergeThreshold (const std::string& text);

/** \brief Runs Step III.i only (KinematicConeEstimator) on Step II's intervals, writes each
  * interval's reference mesh coloured by cone area as DIR/labels/interval_NN.ply (int vertex
  * property `label`: -1 undefined, otherwise the area id) and fills report.json's "theta_r"
  * and per-interval "cones".
  */
void
runConeStage (const std::vector<AlignedInterval>& aligned, const KinematicsStageOptions& options,
              const std::string& output_dir, const ProgressCallback& progress, RunReport& report);

/** \brief Runs the whole of Step III (KinematicEstimator) on Step II's intervals with the
  * settings of \a options.
  */
KinematicStructure
estimateStructure (const std::vector<AlignedInterval>& aligned, const KinematicsStageOptions& options,
                   const ProgressCallback& progress);

/** \brief Writes what estimateStructure () found: like runConeStage's label meshes, but
  * showing the areas of the cones and cylinders (every vertex labelled); report.json gains the
  * "segmentation" and "skeleton" sections, and the structure is written, last, to
  * DIR/skeleton.json (and the unfixed joints to DIR/measured_skeleton.json, the animation to
  * DIR/skeleton.bvh, the surface skinned to it to DIR/rig.gltf) with \a source as its source.
  */
void
writeSkeletonStage (const std::vector<AlignedInterval>& aligned, KinematicStructure structure,
                    const KinematicsStageOptions& options, const std::string& source, const std::string& output_dir,
                    RunReport& report);

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
