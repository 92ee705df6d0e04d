#include "mesh_formats.h"

#include <pcl/kinematics/common/exceptions.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {
namespace {

std::string
systemError (int error)
{
  return std::strerror (error);
}

/** Closes a file descriptor when it goes out of scope. */
class FileDescriptor
{
public:
  explicit FileDescriptor (int fd) : fd_ (fd) {}
  FileDescriptor (const FileDescriptor&) = delete;
  FileDescriptor&
  operator= (const FileDescriptor&) = delete;
  ~FileDescriptor ()
  {
    if (fd_ >= 0)
      ::close (fd_);
  }

  int
  get () const { return fd_; }

  /** Closes now and reports whether that worked (a failed close can lose written data). */
  bool
  close ()
  {
    const int fd = fd_;
    fd_ = -1;
    return ::close (fd) == 0;
  }

private:
  int fd_;
};

/** A name for the temporary file beside \a target that no other writer uses at the same
  * time: process id, thread and clock make it unique, O_EXCL makes sure.
  */
std::filesystem::path
temporaryName (const std::filesystem::path& target, unsigned attempt)
{
  const auto ticks = std::chrono::steady_clock::now ().time_since_epoch ().count ();
  const std::size_t thread = std::hash<std::thread::id> () (std::this_thread::get_id ());
  const std::string name = "." + target.filename ().string () + ".tmp-" +
                           std::to_string (::getpid ()) + "-" + std::to_string (thread % 100000) +
                           "-" + std::to_string ((ticks + attempt) % 1000000000);
  return target.parent_path () / name;
}

}  // namespace

std::string_view
FileBuffer::read (const std::string& path)
{
  FileDescriptor file (::open (path.c_str (), O_RDONLY | O_CLOEXEC));
  if (file.get () < 0)
  {
    const int error = errno;
    throw KinematicsException (error == ENOENT ? std::string ("file does not exist")
                                               : "cannot open the file: " + systemError (error));
  }
  struct stat status;
  if (::fstat (file.get (), &status) != 0)
    throw KinematicsException ("cannot inspect the file: " + systemError (errno));
  if (S_ISDIR (status.st_mode))
    throw KinematicsException ("is a directory, not a mesh file");
  if (!S_ISREG (status.st_mode))
    throw KinematicsException ("is not a regular file");
  if (status.st_size == 0)
    throw KinematicsException ("the file is empty");

  const auto size = static_cast<std::size_t> (status.st_size);
  if (size > capacity_)
  {
    data_.reset ();  // release first: the old and the new buffer need not coexist
    data_.reset (new char[size]);  // not zeroed: read() fills it
    capacity_ = size;
  }
  std::size_t done = 0;
  while (done < size)
  {
    const ssize_t got = ::read (file.get (), data_.get () + done, size - done);
    if (got < 0 && errno == EINTR)
      continue;
    if (got < 0)
      throw KinematicsException ("cannot read the file: " + systemError (errno));
    if (got == 0)
      break;  // shrank while we read it
    done += static_cast<std::size_t> (got);
  }
  if (done == 0)
    throw KinematicsException ("the file is empty");
  return std::string_view (data_.get (), done);
}

std::string
readWholeFile (const std::string& path)
{
  FileBuffer buffer;
  return std::string (buffer.read (path));
}

void
writeFileAtomic (const std::string& path, const std::string& content)
{
  const std::filesystem::path target (path);
  if (target.filename ().empty ())
    throw KinematicsException ("cannot write to '" + path + "': it names a folder, not a file",
                               path);
  const std::filesystem::path folder =
      target.parent_path ().empty () ? std::filesystem::path (".") : target.parent_path ();
  std::error_code error;
  if (!std::filesystem::is_directory (folder, error))
    throw KinematicsException ("cannot write: folder '" + folder.string () + "' does not exist",
                               path);

  std::filesystem::path temporary;
  int fd = -1;
  for (unsigned attempt = 0; attempt < 100 && fd < 0; ++attempt)
  {
    temporary = folder / temporaryName (target, attempt).filename ();
    fd = ::open (temporary.c_str (), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST)
      throw KinematicsException ("cannot create a file in '" + folder.string () + "': " +
                                 systemError (errno), path);
  }
  if (fd < 0)
    throw KinematicsException ("cannot find a free temporary name in '" + folder.string () + "'",
                               path);

  FileDescriptor file (fd);
  const auto fail = [&] (const std::string& what, int code) {
    file.close ();
    std::filesystem::remove (temporary, error);
    throw KinematicsException (what + ": " + systemError (code), path);
  };
  std::size_t done = 0;
  while (done < content.size ())
  {
    const ssize_t put = ::write (file.get (), content.data () + done, content.size () - done);
    if (put < 0 && errno == EINTR)
      continue;
    if (put <= 0)
      fail ("cannot write the file", put < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t> (put);
  }
  if (!file.close ())
    fail ("cannot finish writing the file", errno);
  if (std::rename (temporary.c_str (), path.c_str ()) != 0)
  {
    const int code = errno;
    std::filesystem::remove (temporary, error);
    throw KinematicsException ("cannot move the written file into place: " + systemError (code),
                               path);
  }
}

std::string
lowerExtension (const std::string& path)
{
  std::string extension = std::filesystem::path (path).extension ().string ();
  if (!extension.empty ())
    extension.erase (0, 1);
  std::transform (extension.begin (), extension.end (), extension.begin (),
                  [] (unsigned char c) { return static_cast<char> (std::tolower (c)); });
  return extension;
}

bool
isMeshExtension (const std::string& extension)
{
  return extension == "ply" || extension == "obj" || extension == "off" || extension == "stl";
}

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
