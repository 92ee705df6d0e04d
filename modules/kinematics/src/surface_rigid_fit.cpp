#include <pcl/kinematics/kinematics/surface_rigid_fit.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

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

std::vector<RigidMotion>
refineAreaMotionsOnInput (const AlignedInterval& interval, const std::vector<int>& vertices,
                          std::vector<RigidMotion> start, const std::vector<SurfaceProjection>& projections,
                          int iterations, double max_shift)
{
  std::vector<RigidMotion> motions = std::move (start);
  if (!interval.deformed || !interval.input || projections.size () != motions.size ())
    return motions;
  const Vertices& reference = interval.referenceMesh ().vertices ();
  const int reference_index = interval.reference_frame - interval.interval.begin;
  for (std::size_t f = 0; f < motions.size (); ++f)
    if (static_cast<int> (f) != reference_index)
      motions[f] = refineRigidMotionOnSurface (reference, vertices, motions[f],
                                               (*interval.input)[interval.interval.begin + static_cast<int> (f)],
                                               projections[f], iterations, max_shift);
  return motions;
}

}  // namespace kinematics
}  // namespace pcl
