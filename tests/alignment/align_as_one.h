#pragma once

// Runs a GeodesicAligner (by default with its defaults) on a whole sequence, as most alignment
// tests do.

#include <pcl/kinematics/alignment/geodesic_aligner.h>

#include <cstdio>
#include <vector>

namespace pcl {
namespace kinematics {
namespace test {

/** \brief \a aligner's result for \a input taken as one interval; its warnings are printed so
  * that a failing test shows them.
  */
inline std::vector<AlignedInterval>
alignAsOneInterval (const MeshSequence::ConstPtr& input, GeodesicAligner aligner = GeodesicAligner ())
{
  aligner.setInputSequence (input);
  std::vector<AlignedInterval> aligned;
  aligner.align (aligned);
  for (const AlignedInterval& result : aligned)
    for (const std::string& warning : result.warnings)
      std::printf ("[ warning  ] %s\n", warning.c_str ());
  return aligned;
}

}  // namespace test
}  // namespace kinematics
}  // namespace pcl
