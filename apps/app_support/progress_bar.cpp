#include "progress_bar.h"

#include <cstdio>
#include <unistd.h>

namespace pcl {
namespace kinematics {
namespace apps {

ProgressBar::ProgressBar (bool enabled)
  : enabled_ (enabled), terminal_ (::isatty (STDERR_FILENO) != 0)
{}

ProgressCallback
ProgressBar::callback ()
{
  return [this] (const Progress& progress) { draw (progress); };
}

void
ProgressBar::draw (const Progress& progress)
{
  if (!enabled_)
    return;
  if (progress.stage != stage_)
  {
    finish ();
    stage_ = progress.stage;
    last_quarter_ = -1;
    stage_start_ = std::chrono::steady_clock::now ();
  }
  const double fraction = progress.total ? static_cast<double> (progress.done) / progress.total : 0.0;
  const double seconds =
      std::chrono::duration<double> (std::chrono::steady_clock::now () - stage_start_).count ();
  if (terminal_)
  {
    constexpr int width = 30;
    const int filled = static_cast<int> (fraction * width);
    std::fprintf (stderr, "\r%-10s [%s%s] %zu/%zu  %.1f s", stage_.c_str (),
                  std::string (filled, '#').c_str (), std::string (width - filled, '.').c_str (),
                  progress.done, progress.total, seconds);
    line_open_ = true;
    if (progress.done == progress.total)
      finish ();
  }
  else
  {
    const int quarter = static_cast<int> (fraction * 4.0);
    if (quarter != last_quarter_)
    {
      std::fprintf (stderr, "%s: %zu/%zu (%.1f s)\n", stage_.c_str (), progress.done, progress.total, seconds);
      last_quarter_ = quarter;
    }
  }
  std::fflush (stderr);
}

void
ProgressBar::finish ()
{
  if (line_open_)
  {
    std::fputc ('\n', stderr);
    line_open_ = false;
  }
}

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
