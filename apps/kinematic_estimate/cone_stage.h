#pragma once

#include "run_report.h"

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/progress.h>
#include <pcl/kinematics/kinematics/kinematic_cone.h>

#include <optional>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace apps {

/** \brief The settings of Step III.i that kinematic_estimate exposes. */
struct ConeStageOptions
{
  /** \brief The merge threshold theta_r as a number, or "auto" (sweep, paper's criterion). */
  std::string theta_r = "1.2";
  /** \brief Annulus width as a fraction of the largest leaf distance (paper: 1/25). */
  double annulus_width = 1.0 / 25.0;
};

/** \brief theta_r from its option text: a positive number, or empty for "auto".
  * \throws KinematicsException for anything else.
  */
std::optional<double>
parseMergeThreshold (const std::string& text);

/** \brief Runs Step III.i (KinematicConeEstimator) on Step II's intervals, writes each
  * interval's reference mesh coloured by area as DIR/labels/interval_NN.ply (int vertex
  * property `label`: -1 undefined, otherwise the area id) and fills report.json's "theta_r"
  * and per-interval "cones".
  */
KinematicConeResult
runConeStage (const std::vector<AlignedInterval>& aligned, const ConeStageOptions& options,
              const std::string& output_dir, const ProgressCallback& progress, RunReport& report);

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
