#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A "3D video": surface meshes in frame order, each with its own vertex count and
  * connectivity, and the file each one came from.
  *
  * When every frame has the same triangles the frames share one MeshTopology and
  * sharesConnectivity() is true (a time-coherent sequence, such as the crane capture).
  */
class MeshSequence
{
public:
  using Ptr = std::shared_ptr<MeshSequence>;
  using ConstPtr = std::shared_ptr<const MeshSequence>;

  /** \brief An empty sequence. */
  MeshSequence () = default;

  /** \brief A sequence of \a frames; \a sources names where each came from (may be empty). */
  explicit MeshSequence (std::vector<TriangleMesh> frames, std::vector<std::string> sources = {});

  /** \brief Appends a frame read from \a source (may be empty). */
  void
  addFrame (TriangleMesh frame, std::string source = {});

  /** \brief Number of frames. */
  int
  size () const { return static_cast<int> (frames_.size ()); }

  /** \brief True when there is no frame. */
  bool
  empty () const { return frames_.empty (); }

  /** \brief Frame \a f. */
  const TriangleMesh&
  operator[] (int f) const { return frames_[f]; }

  /** \brief Frame \a f, bounds-checked. \throws KinematicsException when out of range. */
  const TriangleMesh&
  frame (int f) const;

  /** \brief All frames in order. */
  const std::vector<TriangleMesh>&
  frames () const { return frames_; }

  /** \brief Where frame \a f came from (a file name), or empty. */
  const std::string&
  source (int f) const { return sources_[f]; }

  /** \brief True when all frames have the same triangles (and share one topology). */
  bool
  sharesConnectivity () const { return shares_connectivity_; }

private:
  std::vector<TriangleMesh> frames_;
  std::vector<std::string> sources_;
  bool shares_connectivity_ = true;
};

}  // namespace kinematics
}  // namespace pcl
