#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace apps {

/** \brief report.json of kinematic_estimate: parameters, per-stage results, wall seconds and
  * warnings, written once at the end so that a failed run leaves no report behind.
  */
class RunReport
{
public:
  RunReport ();

  /** \brief The JSON object, for the stages to fill. */
  nlohmann::json&
  json () { return json_; }

  /** \brief Adds a warning line. */
  void
  warn (const std::string& message);

  /** \brief Starts timing \a stage (ends the previous one). */
  void
  beginStage (const std::string& stage);

  /** \brief Ends timing of the current stage and records it as completed; a stage timed more
    * than once (Step II and III once per candidate constraint weight) adds up its seconds. */
  void
  endStage ();

  /** \brief Writes the report to \a path (atomically) with the total wall time. */
  void
  write (const std::string& path);

private:
  nlohmann::json json_;
  std::string stage_;
  std::chrono::steady_clock::time_point stage_start_;
  std::chrono::steady_clock::time_point run_start_;
};

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
