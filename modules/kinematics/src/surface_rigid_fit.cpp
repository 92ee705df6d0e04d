#include <pcl/kinematics/kinematics/surface_rigid_fit.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

namespace pcl {
namespace kinematics {

RigidMotion
refineRigidMotionOnSurface (const Vertices& reference, const std::vector<int>& part, const RigidMotion& start,
                            const TriangleMesh& target, const SurfaceProjection& projection, int iterations,
                            double max_shift)
{
  const Eigen::Index n = static_cast<Eigen::Index> (part.size ());
  if (n < 6)
    return start;
  Vertices from (n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    from.row (i) = reference.row (part[i]);
  const Eigen::Vector3d centroid = from.colwise ().mean ().transpose ();
  RigidMotion motion = start;
  std::vector<int> hints (static_cast<std::size_t> (n), -1);
  Vertices moved (n, 3);
  Vertices closest;
  for (int k = 0; k < iterations; ++k)
  {
    for (Eigen::Index i = 0; i < n; ++i)
      moved.row (i) = motion.apply (from.row (i).transpose ()).transpose ();
    projection.projectFrom (moved, hints, closest);
    // Gauss-Newton on sum (n . (x + w x x + t - y))^2 over the small rotation w and shift t.
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero ();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero ();
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const Eigen::Vector3d x = moved.row (i).transpose ();
      const Eigen::Vector3d normal_at = target.vertexNormals ().row (hints[i]).transpose ();
      Eigen::Matrix<double, 6, 1> a;
      a << x.cross (normal_at), normal_at;
      const double b = normal_at.dot (closest.row (i).transpose () - x);
      normal += a * a.transpose ();
      rhs += a * b;
    }
    const Eigen::Matrix<double, 6, 1> step = normal.ldlt ().solve (rhs);
    if (!step.allFinite ())
      return start;
    const Eigen::Vector3d w = step.head<3> ();
    const double angle = w.norm ();
    const Eigen::Matrix3d turn =
        angle > 1e-15 ? Eigen::AngleAxisd (angle, w / angle).toRotationMatrix () : Eigen::Matrix3d::Identity ();
    motion.rotation = turn * motion.rotation;
    motion.translation = turn * motion.translation + step.tail<3> ();
  }
  if ((motion.apply (centroid) - start.apply (centroid)).norm () > max_shift)
    return start;
  return motion;
}

namespace {

/** The frames fitted and read, every \a frame_step-th: all but the reference frame, which is
  * the aligned surface itself, not an input fitted to. */
bool
isFittedFrame (const AlignedInterval& interval, std::size_t f, int frame_step)
{
  return static_cast<int> (f) != interval.reference_frame - interval.interval.begin && f % frame_step == 0;
}

/** The sum over the frames read of the squared distances from the area's reference vertices,
  * moved by motions[f], to the input surface of frame f, with their count. */
std::pair<double, Eigen::Index>
sumOfSquaredSurfaceDistances (const AlignedInterval& interval, const std::vector<int>& vertices,
                              const std::vector<RigidMotion>& motions, const std::vector<SurfaceProjection>& projections,
                              int frame_step)
{
  if (!interval.input || projections.size () != motions.size ())
    return {0.0, 0};
  const Vertices& reference = interval.referenceMesh ().vertices ();
  Vertices moved (static_cast<Eigen::Index> (vertices.size ()), 3);
  Vertices closest;
  Eigen::VectorXd distances;
  double sum = 0.0;
  Eigen::Index count = 0;
  for (std::size_t f = 0; f < motions.size (); ++f)
  {
    if (!isFittedFrame (interval, f, frame_step))
      continue;
    for (std::size_t i = 0; i < vertices.size (); ++i)
      moved.row (static_cast<Eigen::Index> (i)) = motions[f].apply (reference.row (vertices[i]).transpose ()).transpose ();
    projections[f].project (moved, closest, &distances);
    sum += distances.squaredNorm ();
    count += distances.size ();
  }
  return {sum, count};
}

}  // namespace

std::vector<RigidMotion>
refineAreaMotionsOnInput (const AlignedInterval& interval, const std::vector<int>& vertices,
                          std::vector<RigidMotion> start, const std::vector<SurfaceProjection>& projections,
                          int iterations, double max_shift, int frame_step)
{
  std::vector<RigidMotion> motions = std::move (start);
  if (!interval.deformed || !interval.input || projections.size () != motions.size ())
    return motions;
  const Vertices& reference = interval.referenceMesh ().vertices ();
  for (std::size_t f = 0; f < motions.size (); ++f)
    if (isFittedFrame (interval, f, frame_step))
      motions[f] = refineRigidMotionOnSurface (reference, vertices, motions[f],
                                               (*interval.input)[interval.interval.begin + static_cast<int> (f)],
                                               projections[f], iterations, max_shift);
  return motions;
}

double
separateFitGain (const AlignedInterval& interval, const std::vector<int>& first,
                 const std::vector<RigidMotion>& first_motions, const std::vector<int>& second,
                 const std::vector<RigidMotion>& second_motions, const std::vector<SurfaceProjection>& projections,
                 int iterations, double max_shift, int frame_step)
{
  if (!interval.input || projections.size () != first_motions.size ())
    return 0.0;
  std::vector<int> both = first;
  both.insert (both.end (), second.begin (), second.end ());
  const std::vector<RigidMotion> one =
      refineAreaMotionsOnInput (interval, both, areaMotions (interval, both), projections, iterations, max_shift, frame_step);
  const double own = sumOfSquaredSurfaceDistances (interval, first, first_motions, projections, frame_step).first
                     + sumOfSquaredSurfaceDistances (interval, second, second_motions, projections, frame_step).first;
  const auto [as_one, count] = sumOfSquaredSurfaceDistances (interval, both, one, projections, frame_step);
  if (count == 0)
    return 0.0;
  return std::sqrt (std::max (0.0, (as_one - own) / static_cast<double> (count)));
}

}  // namespace kinematics
}  // namespace pcl
