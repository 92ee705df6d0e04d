#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace pcl {
namespace kinematics {

/** \brief One progress report of a long computation. */
struct Progress
{
  /** \brief Which stage reports, e.g. "topology" or "load". */
  std::string stage;
  /** \brief Units of work finished so far (frames, usually). */
  std::size_t done = 0;
  /** \brief Units of work in all; 0 when unknown. */
  std::size_t total = 0;
};

/** \brief Receives progress reports. The library never prints; the apps turn these into a
  * progress bar. May be empty, in which case nothing is reported.
  *
  * A stage that works on several threads may call it from any of them, but never from two at
  * once. An exception thrown by the callback cancels the computation and reaches the caller of
  * the stage's verb (segment, align, estimate, ...).
  */
using ProgressCallback = std::function<void (const Progress&)>;

/** \brief Calls \a callback when it is set. */
inline void
reportProgress (const ProgressCallback& callback, const std::string& stage, std::size_t done,
                std::size_t total)
{
  if (callback)
    callback (Progress{stage, done, total});
}

}  // namespace kinematics
}  // namespace pcl
