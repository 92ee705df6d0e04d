#pragma once

#include <pcl/kinematics/common/skeleton.h>

#include <string>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief Reads a `skeleton.json` file (../shared/spec/skeleton-json.md), ground-truth fields
  * included, and validates it. Unknown fields are ignored.
  * \throws KinematicsException naming the file and the first problem.
  */
Skeleton
readSkeleton (const std::string& path);

/** \brief Parses skeleton JSON text; \a origin names it in error messages. */
Skeleton
parseSkeleton (const std::string& text, const std::string& origin = "<string>");

/** \brief Writes \a skeleton as `skeleton.json`; optional ground-truth fields only when set.
  * The file appears whole or not at all. \throws KinematicsException when it is invalid or
  * cannot be written.
  */
void
writeSkeleton (const std::string& path, const Skeleton& skeleton);

/** \brief The JSON text writeSkeleton() would write. */
std::string
formatSkeleton (const Skeleton& skeleton);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
