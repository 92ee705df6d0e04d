#pragma once

#include <pcl/kinematics/common/interval.h>
#include <pcl/kinematics/common/mesh_sequence.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A leaf (paper section 5.1): the tip of an extremity, a local maximum of mu, tracked
  * through every frame of an interval.
  */
struct Leaf
{
  /** \brief Vertex of the leaf in the interval's reference mesh (AlignedInterval::frames). */
  int reference_vertex = -1;
  /** \brief track[i]: the leaf's vertex in input frame interval.begin + i (that frame's own
    * vertex numbering).
    */
  std::vector<int> track;
};

/** \brief Step II's result for one interval: the reference mesh deformed onto every frame, so
  * that all frames of the interval share one connectivity (a time-coherent mesh sequence).
  */
struct AlignedInterval
{
  using Ptr = std::shared_ptr<AlignedInterval>;
  using ConstPtr = std::shared_ptr<const AlignedInterval>;

  /** \brief The frames of the input sequence this covers. */
  Interval interval;
  /** \brief Input frame whose mesh is the reference (the middle of the interval, section 5.3, or
    * the frame nearest it that is not a topology glitch, GeodesicAligner::setGlitchFrames ()). */
  int reference_frame = 0;
  /** \brief frames[i]: the reference mesh at its position in input frame interval.begin + i;
    * all frames share the reference topology (frames.sharesConnectivity () is true).
    */
  MeshSequence frames;
  /** \brief The reference frame's mesh, frames[reference_frame - interval.begin], whose vertex
    * indices every per-vertex result of the interval refers to.
    */
  const TriangleMesh&
  referenceMesh () const { return frames[reference_frame - interval.begin]; }
  /** \brief The interval's leaves, tracked through all of its frames. */
  std::vector<Leaf> leaves;
  /** \brief residuals[i]: mean distance from frames[i] to the input surface of that frame
    * (0 where the input already had the reference connectivity).
    */
  std::vector<double> residuals;
  /** \brief The input sequence the frames were aligned to (its frames interval.begin to
    * interval.end), or null; Step III fits rigid parts to it.
    */
  MeshSequence::ConstPtr input;
  /** \brief False when the input frames already shared one connectivity and were used as
    * they are, without deformation.
    */
  bool deformed = true;
  /** \brief Problems found on the way (too few leaves, a leaf lost mid-interval, ...). */
  std::vector<std::string> warnings;
};

}  // namespace kinematics
}  // namespace pcl
