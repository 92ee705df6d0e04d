#include "run_report.h"

#include <pcl/kinematics/io/text_file.h>

namespace pcl {
namespace kinematics {
namespace apps {

RunReport::RunReport ()
  : run_start_ (std::chrono::steady_clock::now ())
{
  json_["format"] = "pcl_kinematics/report";
  json_["version"] = 1;
  json_["stages_completed"] = nlohmann::json::array ();
  json_["timings"] = nlohmann::json::object ();
  json_["warnings"] = nlohmann::json::array ();
}

void
RunReport::warn (const std::string& message)
{
  json_["warnings"].push_back (message);
}

void
RunReport::beginStage (const std::string& stage)
{
  if (!stage_.empty ())
    endStage ();
  stage_ = stage;
  stage_start_ = std::chrono::steady_clock::now ();
}

void
RunReport::endStage ()
{
  if (stage_.empty ())
    return;
  const double seconds =
      std::chrono::duration<double> (std::chrono::steady_clock::now () - stage_start_).count ();
  // A stage run more than once (one per candidate constraint weight) adds up.
  nlohmann::json& timing = json_["timings"][stage_];
  if (timing.is_number ())
    timing = timing.get<double> () + seconds;
  else
  {
    timing = seconds;
    json_["stages_completed"].push_back (stage_);
  }
  stage_.clear ();
}

void
RunReport::write (const std::string& path)
{
  endStage ();
  json_["timings"]["total"] =
      std::chrono::duration<double> (std::chrono::steady_clock::now () - run_start_).count ();
  io::writeTextFile (path, json_.dump (2) + "\n");
}

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
