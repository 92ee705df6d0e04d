#include <pcl/kinematics/common/exceptions.h>

namespace pcl {
namespace kinematics {
namespace {

std::string
composeMessage (const std::string& reason, const std::string& file, int frame)
{
  std::string message;
  if (!file.empty ())
    message += file + ": ";
  if (frame >= 0)
    message += "frame " + std::to_string (frame) + ": ";
  return message + reason;
}

}  // namespace

KinematicsException::KinematicsException (const std::string& what, std::string file, int frame)
  : std::runtime_error (composeMessage (what, file, frame))
  , reason_ (what)
  , file_ (std::move (file))
  , frame_ (frame)
{}

KinematicsException
KinematicsException::withContext (const std::string& file, int frame) const
{
  return KinematicsException (reason_, file_.empty () ? file : file_, frame_ < 0 ? frame : frame_);
}

}  // namespace kinematics
}  // namespace pcl
