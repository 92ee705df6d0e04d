#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/text_file.h>

#include "mesh_formats.h"

namespace pcl {
namespace kinematics {
namespace io {

void
writeTextFile (const std::string& path, const std::string& content)
{
  try
  {
    detail::writeFileAtomic (path, content);
  }
  catch (const KinematicsException& e)
  {
    throw e.withContext (path);
  }
}

std::string
readTextFile (const std::string& path)
{
  try
  {
    return detail::readWholeFile (path);
  }
  catch (const KinematicsException& e)
  {
    throw e.withContext (path);
  }
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
