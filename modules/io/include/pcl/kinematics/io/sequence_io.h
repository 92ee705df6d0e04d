#pragma once

#include <pcl/kinematics/common/mesh_sequence.h>
#include <pcl/kinematics/common/progress.h>

#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief The frame files that \a spec names, in frame order.
  *
  * \a spec is a directory (every mesh file in it), a glob such as `capture/mesh_*.ply`, or a
  * single file. Frames are ordered by the last number in the file name, so `7.obj` comes
  * before `10.obj`, whatever the zero padding; names without a number sort after, by name.
  * \throws KinematicsException when nothing matches or the path does not exist.
  */
std::vector<std::string>
listSequenceFiles (const std::string& spec);

/** \brief Loads the sequence that \a spec names (see listSequenceFiles()), one frame per file.
  * Frames that share their triangles share one topology. Reports progress as stage "load".
  * \throws KinematicsException naming the file and frame of the first bad frame.
  */
MeshSequence
loadMeshSequence (const std::string& spec, const ProgressCallback& progress = {});

/** \brief Loads \a files, in the order given, as one sequence. */
MeshSequence
loadMeshSequence (const std::vector<std::string>& files, const ProgressCallback& progress = {});

/** \brief Writes every frame as `<directory>/<prefix>NNNN.<extension>` (4-digit frame number),
  * creating the directory. \throws KinematicsException when a file cannot be written.
  */
void
saveMeshSequence (const std::string& directory, const MeshSequence& sequence,
                  const std::string& prefix = "frame_", const std::string& extension = "ply");

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
