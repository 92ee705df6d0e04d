#pragma once

#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/progress.h>

#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {

class PointCloudMesher;

/** \brief The frame files that \a spec names, in frame order.
  *
  * \a spec is a directory (every visible .ply/.obj/.off/.stl mesh or .pcd point cloud in it,
  * not recursive), a glob such as `capture/mesh_*.ply` (POSIX glob(3); only the matches with a
  * mesh or cloud extension), or a single file (taken whatever its extension). Names starting
  * with '.' are skipped in directories and globs. Frames are ordered by the last number in the
  * file name, so `7.obj` comes before `10.obj`, whatever the zero padding and however many
  * digits; names without a number sort after, by name.
  * \throws KinematicsException when the path does not exist, a directory has no mesh or cloud
  *         file, a glob matches none, or they hold both meshes and clouds.
  */
std::vector<std::string>
listSequenceFiles (const std::string& spec);

/** \brief Loads the sequence that \a spec names (see listSequenceFiles()), one frame per file.
  *
  * A point-cloud frame (.pcd), or a mesh file without faces (a scanner's point set), is meshed
  * by a PointCloudMesher with its default settings.
  * Frames that have exactly the triangles of frame 0 share its MeshTopology, computed once.
  * Frames are parsed in parallel (up to the hardware's thread count, at most 8); \a progress is
  * called with stage "load" only from the calling thread, from 0 to the frame count. A
  * callback that throws stops the load and its exception propagates.
  * \throws KinematicsException naming the file and frame (its index in the sequence) of the
  *         first bad frame, whichever thread found it.
  */
MeshSequence
loadMeshSequence (const std::string& spec, const ProgressCallback& progress = {});

/** \brief As above, with point-cloud frames meshed by copies of \a cloud_mesher (its settings;
  * its input is ignored). */
MeshSequence
loadMeshSequence (const std::string& spec, const PointCloudMesher& cloud_mesher, const ProgressCallback& progress = {});

/** \brief Loads \a files, in the order given, as one sequence (see the overload above).
  * \throws KinematicsException when \a files is empty or a frame is bad.
  */
MeshSequence
loadMeshSequence (const std::vector<std::string>& files, const ProgressCallback& progress = {});

/** \brief Loads \a files with point-cloud frames meshed by copies of \a cloud_mesher. */
MeshSequence
loadMeshSequence (const std::vector<std::string>& files, const PointCloudMesher& cloud_mesher,
                  const ProgressCallback& progress = {});

/** \brief Writes every frame as `<directory>/<prefix>NNNN.<extension>` (frame number with at
  * least 4 digits; \a extension with or without its dot), creating the directory. Each file
  * is written atomically with saveMesh() defaults (binary PLY, binary STL).
  * \throws KinematicsException when the extension is unknown or a file cannot be written,
  *         naming the file and frame.
  */
void
saveMeshSequence (const std::string& directory, const MeshSequence& sequence,
                  const std::string& prefix = "frame_", const std::string& extension = "ply");

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
