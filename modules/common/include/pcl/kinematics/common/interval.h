#pragma once

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A topology-coherent interval of the sequence (Step I): frames begin..end inclusive. */
struct Interval
{
  /** \brief First frame of the interval. */
  int begin = 0;
  /** \brief Last frame of the interval (inclusive). */
  int end = 0;

  /** \brief Number of frames in the interval. */
  int
  size () const { return end - begin + 1; }

  /** \brief True when \a frame lies in the interval. */
  bool
  contains (int frame) const { return frame >= begin && frame <= end; }

  /** \brief Two intervals are equal when they cover the same frames. */
  friend bool
  operator== (const Interval& a, const Interval& b) { return a.begin == b.begin && a.end == b.end; }
};

/** \brief True when \a intervals cover 0..frame_count-1 in order without gaps or overlaps. */
inline bool
coversSequence (const std::vector<Interval>& intervals, int frame_count)
{
  int next = 0;
  for (const Interval& interval : intervals)
  {
    if (interval.begin != next || interval.end < interval.begin)
      return false;
    next = interval.end + 1;
  }
  return next == frame_count;
}

}  // namespace kinematics
}  // namespace pcl
