#pragma once

#include <filesystem>
#include <string>

namespace pcl {
namespace kinematics {
namespace apps {

/** \brief The file name of frame \a f in a sequence folder that a program writes:
  * frame_0000.ply, frame_0001.ply, ... (or another \a extension, without its dot).
  */
std::string
sequenceFrameName (int f, const std::string& extension = "ply");

/** \brief Removes what an earlier run left in the sequence folder \a dir: its ground_truth.json
  * first, so that an interrupted run never leaves a ground truth beside frames it does not
  * describe, then its frame_NNNN.ply and frame_NNNN.pcd files. Other files are left alone.
  */
void
removeEarlierSequence (const std::filesystem::path& dir);

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
