#pragma once

#include <pcl/kinematics/common/skeleton.h>

#include <string>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief Reads a `skeleton.json` file (../shared/spec/skeleton-json.md), ground-truth fields
  * included, and validates it with Skeleton::validate().
  *
  * Required: `format` ("pcl_kinematics/skeleton"), `version` (1), `frame_count`, `joints`
  * (`id`, `parent`; `name` optional), `bones` (`parent`, `child`, `length`) and `positions`
  * (`frame_count` rows of one `[x, y, z]` or null per joint). Optional: `source`, `intervals`,
  * `topology_changes`, `articulated`, `height`, `bbox_diagonal` (absent or null = unset).
  * Unknown fields are ignored.
  * \throws KinematicsException naming the file and the first problem: the JSON syntax error
  *         with its line and column, or the field (e.g. `joints[2].parent`) and what is wrong.
  */
Skeleton
readSkeleton (const std::string& path);

/** \brief Parses skeleton JSON text; \a origin names it in error messages. */
Skeleton
parseSkeleton (const std::string& text, const std::string& origin = "<string>");

/** \brief Writes \a skeleton as `skeleton.json`, one joint, bone and frame of positions per
  * line; the optional ground-truth fields only when set (non-empty vectors, present optionals).
  * Numbers are printed so that they read back exactly. The file appears whole or not at all.
  * \throws KinematicsException when the skeleton is invalid (validate(), or a non-finite
  *         height / bbox_diagonal) or the file cannot be written.
  */
void
writeSkeleton (const std::string& path, const Skeleton& skeleton);

/** \brief The JSON text writeSkeleton() would write. \throws KinematicsException when invalid. */
std::string
formatSkeleton (const Skeleton& skeleton);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
