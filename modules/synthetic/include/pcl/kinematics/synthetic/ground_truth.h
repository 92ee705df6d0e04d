#pragma once

#include <pcl/kinematics/common/interval.h>
#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/skeleton.h>

#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief Angle in degrees at joint \a joint between the directions to its parent and to its
  * child \a child in frame \a frame; NaN when a position is unknown or coincides.
  */
double
jointAngle (const Skeleton& skeleton, int frame, int joint, int child);

/** \brief How much joint \a joint bends during the sequence: over its children, the largest
  * (max - min) over the frames of jointAngle, in degrees; 0 for the root and for tips.
  */
double
jointBendRange (const Skeleton& skeleton, int joint);

/** \brief Per joint, whether it is an interior joint that bends by more than
  * \a min_bend_degrees during the sequence (the rule of EVALUATION.md, item 1).
  */
std::vector<bool>
articulatedJoints (const Skeleton& skeleton, double min_bend_degrees = 10.0);

/** \brief Frames f >= 1 whose surface has a different number of connected components or a
  * different Euler characteristic than frame f - 1 (its global topology changed).
  */
std::vector<int>
topologyChanges (const MeshSequence& frames);

/** \brief The intervals between topology changes: [0, c1 - 1], [c1, c2 - 1], ..., [ck, F - 1]. */
std::vector<Interval>
intervalsFromChanges (const std::vector<int>& changes, int frame_count);

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
