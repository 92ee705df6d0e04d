#pragma once

#include <pcl/kinematics/common/progress.h>

#include <chrono>
#include <string>

namespace pcl {
namespace kinematics {
namespace apps {

/** \brief Turns the library's progress reports into a one-line bar on stderr when stderr is a
  * terminal, and into a few plain lines (every 25%) when it is not (logs, CI).
  */
class ProgressBar
{
public:
  /** \brief \a enabled false silences it (--quiet). */
  explicit ProgressBar (bool enabled = true);

  /** \brief The callback to hand to the library. */
  ProgressCallback
  callback ();

  /** \brief Ends the current line, if a bar is drawn. */
  void
  finish ();

private:
  void
  draw (const Progress& progress);

  bool enabled_;
  bool terminal_;
  std::string stage_;
  int last_quarter_ = -1;
  bool line_open_ = false;
  std::chrono::steady_clock::time_point stage_start_;
};

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
