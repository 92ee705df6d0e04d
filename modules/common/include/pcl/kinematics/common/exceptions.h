#pragma once

#include <stdexcept>
#include <string>

namespace pcl {
namespace kinematics {

/** \brief The one exception type that pcl_kinematics throws for bad input or bad settings.
  *
  * The message says what was wrong and where: the file, the frame and the vertex or face
  * when they are known, e.g. `"capture/0007.ply: frame 7: vertex 12 has a NaN coordinate"`.
  */
class KinematicsException : public std::runtime_error
{
public:
  /** \brief Creates the exception.
    * \param[in] what the reason, without the location
    * \param[in] file the file that was being read, or empty
    * \param[in] frame the frame index, or -1 when it does not apply
    */
  explicit KinematicsException (const std::string& what, std::string file = {}, int frame = -1);

  /** \brief The reason alone, without file and frame. */
  const std::string&
  reason () const { return reason_; }

  /** \brief The file that was being read, or empty. */
  const std::string&
  file () const { return file_; }

  /** \brief The frame index, or -1. */
  int
  frame () const { return frame_; }

  /** \brief The same reason with a file and frame added where they were not known yet. */
  KinematicsException
  withContext (const std::string& file, int frame = -1) const;

private:
  std::string reason_;
  std::string file_;
  int frame_;
};

}  // namespace kinematics
}  // namespace pcl
