#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/parallel.h>
#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/common/surface_denoiser.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

namespace pcl {
namespace kinematics {

namespace {

/** The umbrella Laplacian of \a vertices on \a topology: for each vertex, the mean of its
  * neighbours minus itself (zero for an isolated vertex). */
Vertices
umbrellaLaplacian (const MeshTopology& topology, const Vertices& vertices)
{
  const std::vector<int>& offsets = topology.neighborOffsets ();
  const std::vector<int>& neighbors = topology.neighbors ();
  Vertices laplacian = Vertices::Zero (vertices.rows (), 3);
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
  {
    const int begin = offsets[v], end = offsets[v + 1];
    if (begin == end)
      continue;
    for (int k = begin; k < end; ++k)
      laplacian.row (v) += vertices.row (neighbors[k]);
    laplacian.row (v) = laplacian.row (v) / (end - begin) - vertices.row (v);
  }
  return laplacian;
}

}  // namespace

double
surfaceRoughness (const TriangleMesh& mesh)
{
  if (mesh.edgeLengths ().size () == 0)
    return 0.0;
  const std::vector<int>& offsets = mesh.topology ().neighborOffsets ();
  const std::vector<int>& neighbors = mesh.topology ().neighbors ();
  const Eigen::VectorXd normal_laplacian =
      umbrellaLaplacian (mesh.topology (), mesh.vertices ()).cwiseProduct (mesh.vertexNormals ()).rowwise ().sum ();
  std::vector<double> second_difference;
  second_difference.reserve (static_cast<std::size_t> (mesh.vertexCount ()));
  for (int v = 0; v < mesh.vertexCount (); ++v)
  {
    const int begin = offsets[v], end = offsets[v + 1];
    if (begin == end)
      continue;
    double neighbour_mean = 0.0;
    for (int k = begin; k < end; ++k)
      neighbour_mean += normal_laplacian[neighbors[k]];
    second_difference.push_back (std::abs (normal_laplacian[v] - neighbour_mean / (end - begin)));
  }
  return percentile (std::move (second_difference), 0.5) / mesh.edgeLengths ().mean ();
}

TriangleMesh
taubinSmoothingStep (const TriangleMesh& mesh, double lambda, double mu)
{
  const Vertices shrunk = mesh.vertices () + lambda * umbrellaLaplacian (mesh.topology (), mesh.vertices ());
  return mesh.withVertices (shrunk + mu * umbrellaLaplacian (mesh.topology (), shrunk));
}

void
SurfaceDenoiser::checkSettings () const
{
  if (!input_)
    throw KinematicsException ("SurfaceDenoiser: no input sequence (setInputSequence)");
  if (!(target_roughness_ > 0.0) || !std::isfinite (target_roughness_))
    throw KinematicsException ("SurfaceDenoiser: the target roughness must be a finite number > 0, got " +
                               std::to_string (target_roughness_));
  if (max_iterations_ < 0)
    throw KinematicsException ("SurfaceDenoiser: the maximum number of iterations must be >= 0, got " +
                               std::to_string (max_iterations_));
}

int
SurfaceDenoiser::measure ()
{
  checkSettings ();
  const int count = input_->size ();
  input_roughness_.assign (static_cast<std::size_t> (count), 0.0);
  iterations_.assign (static_cast<std::size_t> (count), 0);
  parallelFor (count, threads_, [&] (int f) { input_roughness_[f] = surfaceRoughness ((*input_)[f]); });
  if (max_iterations_ == 0)
    return 0;
  return static_cast<int> (std::count_if (input_roughness_.begin (), input_roughness_.end (),
                                          [this] (double roughness) { return roughness > target_roughness_; }));
}

void
SurfaceDenoiser::denoise (MeshSequence& output)
{
  measure ();
  const int count = input_->size ();
  std::vector<TriangleMesh> frames = input_->frames ();
  std::mutex progress_mutex;
  int done = 0;
  parallelFor (count, threads_, [&] (int f) {
    for (double roughness = input_roughness_[f]; iterations_[f] < max_iterations_ && roughness > target_roughness_;
         ++iterations_[f])
    {
      frames[f] = taubinSmoothingStep (frames[f]);
      roughness = surfaceRoughness (frames[f]);
    }
    const std::lock_guard<std::mutex> lock (progress_mutex);
    reportProgress (progress_, "denoise", static_cast<std::size_t> (++done), static_cast<std::size_t> (count));
  });

  std::vector<std::string> sources;
  for (int f = 0; f < count; ++f)
    sources.push_back (input_->source (f));
  output = MeshSequence (std::move (frames), std::move (sources));
}

}  // namespace kinematics
}  // namespace pcl
