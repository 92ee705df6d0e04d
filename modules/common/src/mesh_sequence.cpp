#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/mesh_sequence.h>

namespace pcl {
namespace kinematics {

MeshSequence::MeshSequence (std::vector<TriangleMesh> frames, std::vector<std::string> sources)
{
  if (!sources.empty () && sources.size () != frames.size ())
    throw KinematicsException ("a mesh sequence needs one source name per frame");
  sources.resize (frames.size ());
  frames_.reserve (frames.size ());
  for (std::size_t f = 0; f < frames.size (); ++f)
    addFrame (std::move (frames[f]), std::move (sources[f]));
}

void
MeshSequence::addFrame (TriangleMesh frame, std::string source)
{
  if (!frames_.empty () && shares_connectivity_)
  {
    const TriangleMesh& first = frames_.front ();
    if (frame.topologyPtr () == first.topologyPtr ())
    {}
    else if (frame.vertexCount () == first.vertexCount () && frame.faces () == first.faces ())
      frame = TriangleMesh (frame.vertices (), first.topologyPtr ());  // share, don't duplicate
    else
      shares_connectivity_ = false;
  }
  frames_.push_back (std::move (frame));
  sources_.push_back (std::move (source));
}

const TriangleMesh&
MeshSequence::frame (int f) const
{
  if (f < 0 || f >= size ())
    throw KinematicsException ("frame " + std::to_string (f) + " requested from a sequence of " +
                               std::to_string (size ()) + " frames");
  return frames_[f];
}

}  // namespace kinematics
}  // namespace pcl
