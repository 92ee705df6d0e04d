#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/body_field.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace {

double
signOf (double x)
{
  return static_cast<double> ((x > 0.0) - (x < 0.0));
}

}  // namespace

RoundCone::RoundCone (const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ra, double rb)
  : a_ (a), b_ (b), ba_ (b - a), ra_ (ra), rb_ (rb)
{
  l2_ = ba_.squaredNorm ();
  rr_ = ra_ - rb_;
  a2_ = l2_ - rr_ * rr_;
  // When one sphere holds the other (|ra - rb| >= |b - a|) the hull is the bigger sphere.
  sphere_only_ = !(a2_ > 1e-12 * std::max (l2_, 1e-300));
  if (sphere_only_ && rb_ > ra_)
  {
    std::swap (a_, b_);
    std::swap (ra_, rb_);
  }
  il2_ = l2_ > 0.0 ? 1.0 / l2_ : 0.0;
}

double
RoundCone::distance (const Eigen::Vector3d& p) const
{
  if (sphere_only_)
    return (p - a_).norm () - ra_;
  // Exact distance to the convex hull of two spheres (after I. Quilez, "round cone").
  const Eigen::Vector3d pa = p - a_;
  const double y = pa.dot (ba_);
  const double z = y - l2_;
  const double x2 = (pa * l2_ - ba_ * y).squaredNorm ();
  const double y2 = y * y * l2_;
  const double z2 = z * z * l2_;
  const double k = signOf (rr_) * rr_ * rr_ * x2;
  if (signOf (z) * a2_ * z2 > k)
    return std::sqrt (x2 + z2) * il2_ - rb_;
  if (signOf (y) * a2_ * y2 < k)
    return std::sqrt (x2 + y2) * il2_ - ra_;
  return (std::sqrt (x2 * a2_ * il2_) + y * rr_) * il2_ - ra_;
}

Eigen::AlignedBox3d
RoundCone::bounds () const
{
  Eigen::AlignedBox3d box (a_.array () - ra_, a_.array () + ra_);
  if (!sphere_only_)
    box.extend (Eigen::AlignedBox3d (b_.array () - rb_, b_.array () + rb_));
  return box;
}

BodyField::BodyField (const BodyModel& body, const PosedBody& posed) : blend_ (body.blend)
{
  if (static_cast<int> (posed.positions.size ()) != body.jointCount ())
    throw KinematicsException ("the posed body does not match body '" + body.name + "'");
  for (int j = 1; j < body.jointCount (); ++j)
  {
    const BodyJoint& joint = body.joints[j];
    const Eigen::Vector3d a = posed.positions[joint.parent];
    const Eigen::Vector3d b = posed.positions[j];
    const int samples = static_cast<int> (joint.radii.size ());
    std::vector<RoundCone> cones;
    Eigen::AlignedBox3d box;
    for (int s = 0; s + 1 < samples; ++s)
    {
      const double t0 = static_cast<double> (s) / (samples - 1);
      const double t1 = static_cast<double> (s + 1) / (samples - 1);
      cones.emplace_back (a + t0 * (b - a), a + t1 * (b - a), joint.radii[s], joint.radii[s + 1]);
      box.extend (cones.back ().bounds ());
    }
    bones_.push_back (std::move (cones));
    bone_bounds_.push_back (box);
  }
}

double
BodyField::boneDistance (int bone, const Eigen::Vector3d& p) const
{
  double d = std::numeric_limits<double>::infinity ();
  for (const RoundCone& cone : bones_[bone])
    d = std::min (d, cone.distance (p));
  return d;
}

double
BodyField::distance (const Eigen::Vector3d& p) const
{
  std::vector<double> d (bones_.size ());
  double smallest = std::numeric_limits<double>::infinity ();
  for (std::size_t b = 0; b < bones_.size (); ++b)
  {
    d[b] = boneDistance (static_cast<int> (b), p);
    smallest = std::min (smallest, d[b]);
  }
  double sum = 0.0;
  for (double value : d)
    sum += std::exp (-(value - smallest) / blend_);
  return smallest - blend_ * std::log (sum);
}

int
BodyField::nearestBone (const Eigen::Vector3d& p) const
{
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity ();
  for (int b = 0; b < boneCount (); ++b)
  {
    const double d = boneDistance (b, p);
    if (d < best_distance)
    {
      best_distance = d;
      best = b;
    }
  }
  return best;
}

Eigen::AlignedBox3d
BodyField::bounds () const
{
  Eigen::AlignedBox3d box;
  for (const Eigen::AlignedBox3d& b : bone_bounds_)
    box.extend (b);
  return box;
}

void
BodyField::sample (ScalarGrid& grid, double band) const
{
  if (grid.values.size () != grid.size ())
    throw KinematicsException ("BodyField::sample: the grid's values do not match its size");
  // Streaming log-sum-exp per sample: running minimum m and sum s of exp(-(d - m) / k), so
  // that limbs can be added one bounding box at a time in any order with the same result.
  const std::size_t n = grid.size ();
  std::vector<double> minimum (n, std::numeric_limits<double>::infinity ());
  std::vector<double> sum (n, 0.0);
  const double inv_blend = 1.0 / blend_;
  for (int b = 0; b < boneCount (); ++b)
  {
    const Eigen::AlignedBox3d& box = bone_bounds_[b];
    Eigen::Vector3i lo, hi;
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::max (0, static_cast<int> (std::floor ((box.min ()[c] - band - grid.origin[c]) / grid.spacing)));
      hi[c] = std::min (grid.dims[c] - 1,
                        static_cast<int> (std::ceil ((box.max ()[c] + band - grid.origin[c]) / grid.spacing)));
    }
    for (int k = lo.z (); k <= hi.z (); ++k)
      for (int j = lo.y (); j <= hi.y (); ++j)
        for (int i = lo.x (); i <= hi.x (); ++i)
        {
          const double d = boneDistance (b, grid.point (i, j, k));
          if (d > band)
            continue;
          const std::size_t idx = grid.index (i, j, k);
          if (d < minimum[idx])
          {
            sum[idx] = sum[idx] * std::exp ((d - minimum[idx]) * inv_blend) + 1.0;
            minimum[idx] = d;
          }
          else
            sum[idx] += std::exp ((minimum[idx] - d) * inv_blend);
        }
  }
  for (std::size_t idx = 0; idx < n; ++idx)
  {
    const double value = sum[idx] > 0.0 ? minimum[idx] - blend_ * std::log (sum[idx]) : band;
    grid.values[idx] = static_cast<float> (std::min (value, band));
  }
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
