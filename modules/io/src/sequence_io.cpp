#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/point_cloud_io.h>
#include <pcl/kinematics/io/point_cloud_mesher.h>
#include <pcl/kinematics/io/sequence_io.h>

#include "mesh_formats.h"

#include <pcl/kinematics/common/exceptions.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>

#include <glob.h>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

namespace fs = std::filesystem;

/** More threads than this only queue on the disk. */
constexpr unsigned kMaxLoadThreads = 8;

bool
hasGlobCharacters (const std::string& spec)
{
  return spec.find_first_of ("*?[") != std::string::npos;
}

/** Whether \a path is a regular, visible mesh or point-cloud file (temporary files of writers
  * start with '.'). */
bool
isVisibleFrameFile (const fs::path& path)
{
  std::error_code error;
  const std::string name = path.filename ().string ();
  return !name.empty () && name[0] != '.' && fs::is_regular_file (path, error) &&
         (detail::isMeshExtension (detail::lowerExtension (name)) || isPointCloudFile (name));
}

/** Frames of one sequence are all meshes or all clouds: a folder holding both is most likely
  * clouds beside the meshes made of them, and mixing them would double the frames. */
void
checkOneKind (const std::vector<std::string>& files, const std::string& spec)
{
  const auto clouds = std::count_if (files.begin (), files.end (), [] (const std::string& f) { return isPointCloudFile (f); });
  if (clouds > 0 && clouds < static_cast<std::ptrdiff_t> (files.size ()))
    throw KinematicsException ("holds " + std::to_string (clouds) + " point clouds and " +
                                   std::to_string (files.size () - clouds) +
                                   " mesh files; name one kind with a pattern such as 'DIR/*.pcd'",
                               spec);
}

/** How frames sort: by the last number in the file name (as a number of any length), files
  * without a number after those with one, then by name and path.
  */
struct FrameOrderKey
{
  bool has_number = false;
  std::string digits;  // the last run of digits without leading zeros
  std::string name;
  std::string path;

  explicit FrameOrderKey (const std::string& file)
    : name (fs::path (file).filename ().string ()), path (file)
  {
    const std::string stem = fs::path (file).stem ().string ();
    std::size_t end = stem.size ();
    while (end > 0 && !std::isdigit (static_cast<unsigned char> (stem[end - 1])))
      --end;
    std::size_t begin = end;
    while (begin > 0 && std::isdigit (static_cast<unsigned char> (stem[begin - 1])))
      --begin;
    has_number = end > begin;
    while (begin + 1 < end && stem[begin] == '0')
      ++begin;
    digits = stem.substr (begin, end - begin);
  }

  bool
  operator< (const FrameOrderKey& other) const
  {
    // Numbers without leading zeros compare by length first, then digit by digit: no overflow.
    return std::make_tuple (!has_number, digits.size (), std::cref (digits), std::cref (name), std::cref (path)) <
           std::make_tuple (!other.has_number, other.digits.size (), std::cref (other.digits),
                            std::cref (other.name), std::cref (other.path));
  }
};

void
sortByFrameNumber (std::vector<std::string>& files)
{
  std::vector<std::pair<FrameOrderKey, std::string>> keyed;
  keyed.reserve (files.size ());
  for (std::string& file : files)
    keyed.emplace_back (FrameOrderKey (file), std::move (file));
  std::sort (keyed.begin (), keyed.end (),
             [] (const auto& a, const auto& b) { return a.first < b.first; });
  files.clear ();
  for (auto& entry : keyed)
    files.push_back (std::move (entry.second));
}

std::vector<std::string>
listDirectory (const std::string& directory)
{
  std::vector<std::string> files;
  std::error_code error;
  for (fs::directory_iterator it (directory, error), end; !error && it != end; it.increment (error))
    if (isVisibleFrameFile (it->path ()))
      files.push_back (it->path ().string ());
  if (error)
    throw KinematicsException ("cannot list the directory: " + error.message (), directory);
  if (files.empty ())
    throw KinematicsException ("the directory contains no mesh files (.ply, .obj, .off, .stl) or point clouds (.pcd)",
                               directory);
  return files;
}

std::vector<std::string>
expandGlob (const std::string& pattern)
{
  glob_t matches;
  const int status = ::glob (pattern.c_str (), 0, nullptr, &matches);
  std::vector<std::string> all;
  if (status == 0)
    for (std::size_t i = 0; i < matches.gl_pathc; ++i)
      all.emplace_back (matches.gl_pathv[i]);
  ::globfree (&matches);
  if (status == GLOB_NOMATCH || (status == 0 && all.empty ()))
    throw KinematicsException ("no file matches the pattern (and no such path exists)", pattern);
  if (status != 0)
    throw KinematicsException ("cannot expand the pattern (a folder is unreadable or memory ran out)",
                               pattern);
  std::vector<std::string> files;
  for (const std::string& path : all)
    if (isVisibleFrameFile (path))
      files.push_back (path);
  if (files.empty ())
    throw KinematicsException ("the pattern matches " + std::to_string (all.size ()) +
                                   " paths but none is a mesh file (.ply, .obj, .off, .stl) or point cloud (.pcd)",
                               pattern);
  return files;
}

/** Reads frame \a f, meshing a point cloud (or a mesh file without faces) with \a cloud_mesher;
  * shares \a shared when the frame has exactly its triangles. */
TriangleMesh
loadFrame (const std::string& file, const MeshTopology::ConstPtr& shared, const PointCloudMesher& cloud_mesher,
           detail::FileBuffer& buffer)
{
  if (isPointCloudFile (file))
    return loadMeshedPointCloud (file, cloud_mesher);
  detail::RawMesh raw = detail::loadRawMesh (file, buffer);
  Vertices vertices = detail::verticesOf (raw);
  if (raw.triangles.empty () && vertices.rows () > 0)  // a point set, as scanners write PLY
    return meshPointSet (vertices, cloud_mesher);
  Faces faces = detail::facesOf (raw);
  if (shared && shared->vertexCount () == vertices.rows () && shared->faces ().rows () == faces.rows () &&
      shared->faces () == faces)
    return TriangleMesh (std::move (vertices), shared);
  return TriangleMesh (std::move (vertices), std::move (faces));
}

/** Loads frames 1..n-1 on worker threads while this thread reports progress, so that the
  * caller's callback is only ever called from the caller's thread.
  */
class ParallelFrameLoader
{
public:
  ParallelFrameLoader (const std::vector<std::string>& files, MeshTopology::ConstPtr shared,
                       const PointCloudMesher& cloud_mesher, std::vector<std::optional<TriangleMesh>>& frames)
    : files_ (files), shared_ (std::move (shared)), cloud_mesher_ (cloud_mesher), frames_ (frames), errors_ (files.size ()),
      first_error_ (static_cast<int> (files.size ()))
  {}

  /** Loads every frame from 1 on; rethrows the error of the lowest bad frame. */
  void
  run (const ProgressCallback& progress)
  {
    const int n = static_cast<int> (files_.size ());
    const unsigned hardware = std::max (1u, std::thread::hardware_concurrency ());
    const unsigned thread_count = std::min ({hardware, kMaxLoadThreads, static_cast<unsigned> (n - 1)});
    std::vector<std::thread> threads;
    try
    {
      for (unsigned t = 0; t < thread_count; ++t)
        threads.emplace_back ([this] { work (); });
      reportUntilFinished (progress, static_cast<int> (threads.size ()));
    }
    catch (...)
    {
      // A callback that throws (the user cancelled) or a thread that could not start: stop
      // the workers before leaving, they use our state.
      cancelled_ = true;
      for (std::thread& thread : threads)
        thread.join ();
      throw;
    }
    for (std::thread& thread : threads)
      thread.join ();
    if (first_error_ < n)
      std::rethrow_exception (errors_[first_error_]);
  }

private:
  void
  work ()
  {
    const int n = static_cast<int> (files_.size ());
    detail::FileBuffer buffer;  // one per thread, reused for every frame it reads
    for (;;)
    {
      // Frames are taken in increasing order, so when frame e fails every frame below e has
      // already been taken and will finish: the lowest error is the first bad frame.
      const int f = next_.fetch_add (1);
      if (f >= n || f > first_error_.load () || cancelled_)
        break;
      try
      {
        frames_[f] = loadFrame (files_[f], shared_, cloud_mesher_, buffer);
      }
      catch (const KinematicsException& error)
      {
        recordError (f, std::make_exception_ptr (error.withContext (files_[f], f)));
      }
      catch (...)
      {
        recordError (f, std::current_exception ());
      }
      {
        std::lock_guard<std::mutex> lock (mutex_);
        ++done_;
      }
      changed_.notify_one ();
    }
    {
      std::lock_guard<std::mutex> lock (mutex_);
      ++finished_workers_;
    }
    changed_.notify_one ();
  }

  void
  recordError (int f, std::exception_ptr error)
  {
    errors_[f] = std::move (error);
    int current = first_error_.load ();
    while (f < current && !first_error_.compare_exchange_weak (current, f))
    {}
  }

  void
  reportUntilFinished (const ProgressCallback& progress, int workers)
  {
    const auto total = files_.size ();
    int reported = 1;
    std::unique_lock<std::mutex> lock (mutex_);
    for (;;)
    {
      changed_.wait (lock, [&] { return done_ > reported || finished_workers_ == workers; });
      const bool finished = finished_workers_ == workers;
      if (done_ > reported)
      {
        reported = done_;
        if (first_error_ == static_cast<int> (total))  // after an error, only the error matters
        {
          lock.unlock ();
          reportProgress (progress, "load", static_cast<std::size_t> (reported), total);
          lock.lock ();
        }
      }
      if (finished)
        return;
    }
  }

  const std::vector<std::string>& files_;
  const MeshTopology::ConstPtr shared_;
  const PointCloudMesher& cloud_mesher_;
  std::vector<std::optional<TriangleMesh>>& frames_;
  std::vector<std::exception_ptr> errors_;
  std::atomic<int> next_{1};
  std::atomic<int> first_error_;
  std::atomic<bool> cancelled_{false};
  std::mutex mutex_;
  std::condition_variable changed_;
  int done_ = 1;
  int finished_workers_ = 0;
};

}  // namespace

std::vector<std::string>
listSequenceFiles (const std::string& spec)
{
  if (spec.empty ())
    throw KinematicsException ("no sequence path given (empty string)");
  std::error_code error;
  const fs::file_status status = fs::status (spec, error);
  std::vector<std::string> files;
  if (fs::is_directory (status))
    files = listDirectory (spec);
  else if (fs::is_regular_file (status))
    return {spec};
  else if (fs::exists (status))
    throw KinematicsException ("is neither a file nor a directory", spec);
  else if (hasGlobCharacters (spec))
    files = expandGlob (spec);
  else
    throw KinematicsException ("path does not exist", spec);
  checkOneKind (files, spec);
  sortByFrameNumber (files);
  return files;
}

MeshSequence
loadMeshSequence (const std::string& spec, const ProgressCallback& progress)
{
  return loadMeshSequence (spec, PointCloudMesher (), progress);
}

MeshSequence
loadMeshSequence (const std::string& spec, const PointCloudMesher& cloud_mesher, const ProgressCallback& progress)
{
  return loadMeshSequence (listSequenceFiles (spec), cloud_mesher, progress);
}

MeshSequence
loadMeshSequence (const std::vector<std::string>& files, const ProgressCallback& progress)
{
  return loadMeshSequence (files, PointCloudMesher (), progress);
}

MeshSequence
loadMeshSequence (const std::vector<std::string>& files, const PointCloudMesher& cloud_mesher,
                  const ProgressCallback& progress)
{
  if (files.empty ())
    throw KinematicsException ("no frame files given");
  const auto total = files.size ();
  reportProgress (progress, "load", 0, total);

  // Frame 0 first: every later frame with the same triangles shares its topology, which is
  // then computed once for the whole sequence.
  std::vector<std::optional<TriangleMesh>> frames (total);
  try
  {
    detail::FileBuffer buffer;
    frames[0] = loadFrame (files[0], nullptr, cloud_mesher, buffer);
  }
  catch (const KinematicsException& error)
  {
    throw error.withContext (files[0], 0);
  }
  reportProgress (progress, "load", 1, total);
  if (total > 1)
  {
    ParallelFrameLoader loader (files, frames[0]->topologyPtr (), cloud_mesher, frames);
    loader.run (progress);
  }

  MeshSequence sequence;
  for (std::size_t f = 0; f < total; ++f)
    sequence.addFrame (std::move (*frames[f]), files[f]);
  return sequence;
}

void
saveMeshSequence (const std::string& directory, const MeshSequence& sequence, const std::string& prefix,
                  const std::string& extension)
{
  const std::string suffix = !extension.empty () && extension[0] == '.' ? extension.substr (1) : extension;
  if (!detail::isMeshExtension (detail::lowerExtension ("x." + suffix)))
    throw KinematicsException ("cannot write the mesh format '" + extension +
                               "' (expected ply, obj, off or stl)", directory);
  std::error_code error;
  fs::create_directories (directory, error);
  if (error)
    throw KinematicsException ("cannot create the directory: " + error.message (), directory);
  for (int f = 0; f < sequence.size (); ++f)
  {
    char number[16];
    std::snprintf (number, sizeof (number), "%04d", f);
    const std::string path = (fs::path (directory) / (prefix + number + "." + suffix)).string ();
    try
    {
      saveMesh (path, sequence[f]);
    }
    catch (const KinematicsException& failure)
    {
      throw failure.withContext (path, f);
    }
  }
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
