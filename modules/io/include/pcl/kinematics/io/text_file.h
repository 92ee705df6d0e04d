#pragma once

#include <string>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief Writes \a content to \a path so that the file appears whole or not at all (written
  * to a temporary file in the same folder, then renamed over \a path); for reports and other
  * results that tools outside the project read.
  * \throws KinematicsException naming the file when it cannot be written.
  */
void
writeTextFile (const std::string& path, const std::string& content);

/** \brief The whole content of \a path. \throws KinematicsException naming the file. */
std::string
readTextFile (const std::string& path);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
