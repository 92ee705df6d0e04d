#pragma once

#include <algorithm>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief The median of \a values (the upper one of the two middle values for an even count),
  * 0 for none. Takes a copy, which it reorders.
  */
inline double
median (std::vector<double> values)
{
  if (values.empty ())
    return 0.0;
  const auto middle = values.begin () + static_cast<std::ptrdiff_t> (values.size () / 2);
  std::nth_element (values.begin (), middle, values.end ());
  return *middle;
}

/** \brief The \a q-quantile of \a values (0: the smallest, 1: the largest; the value at
  * rank floor(q x (n - 1))), 0 for none. Takes a copy, which it reorders.
  */
inline double
percentile (std::vector<double> values, double q)
{
  if (values.empty ())
    return 0.0;
  const auto at = values.begin () + static_cast<std::ptrdiff_t> (q * static_cast<double> (values.size () - 1));
  std::nth_element (values.begin (), at, values.end ());
  return *at;
}

}  // namespace kinematics
}  // namespace pcl
