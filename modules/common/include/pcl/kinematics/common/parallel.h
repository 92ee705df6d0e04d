#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief The number of threads to use for \a requested: itself when positive, otherwise
  * every hardware thread (at least one).
  */
inline int
resolveThreadCount (int requested)
{
  if (requested > 0)
    return requested;
  return static_cast<int> (std::max (1u, std::thread::hardware_concurrency ()));
}

/** \brief Runs work (i) for every i in [0, count) on up to \a threads threads (0: all hardware
  * threads; the calling thread is one of them), items handed out one at a time. Every thread is
  * joined before it returns; the first exception any item threw is then rethrown, and the items
  * not started yet are skipped.
  */
template <typename Work>
void
parallelFor (int count, int threads, const Work& work)
{
  threads = std::max (1, std::min (resolveThreadCount (threads), count));
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    for (int i = next++; i < count; i = next++)
    {
      try
      {
        work (i);
      }
      catch (...)
      {
        const std::lock_guard<std::mutex> lock (failure_mutex);
        if (!failure)
          failure = std::current_exception ();
        next = count;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k)
    pool.emplace_back (worker);
  worker ();
  for (std::thread& thread : pool)
    thread.join ();
  if (failure)
    std::rethrow_exception (failure);
}

}  // namespace kinematics
}  // namespace pcl
