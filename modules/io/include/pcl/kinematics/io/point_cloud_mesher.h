#pragma once
// A PCL adapter: this header includes PCL's cloud types, the rest of the library does not.

#include <pcl/kinematics/common/triangle_mesh.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>
#include <string>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief Turns one frame of a point-cloud capture into a closed triangle surface, so that the
  * pipeline (Step I on) can run on clouds (beyond the paper; DESIGN.md's point-cloud input).
  *
  * NaN points are skipped: in PCL they mark missing measurements (a depth camera's organised
  * cloud has one for every pixel without depth).
  *
  * Three steps:
  * 1. **Normals.** Those of the cloud when it has them (every one finite and non-zero; the
  *    points are then taken as they are). Otherwise, with setSmoothing () on (off by default), a
  *    cloud measured noisy (computeRoughness () above setSmoothingThreshold ()) is first smoothed
  *    by moving least squares (a quadratic fitted round each point); then each point's normal is
  *    the least-variance axis of its k nearest neighbours (setNormalNeighbours ()), and the
  *    normals are made to agree along the minimum spanning tree of the neighbour graph weighted
  *    by 1 - |n_i . n_j| (Hoppe et al. 1992), starting outward at the point farthest from the
  *    centroid. A body's surface is closed, so that needs no sensor position, and it works on
  *    clouds merged from many cameras.
  * 2. **Surface.** Poisson reconstruction (Kazhdan et al. 2006; pcl::Poisson) at octree depth
  *    setDepth (): a closed, manifold surface whatever the holes and the noise of the cloud.
  *    The cell width, and so the vertex spacing, is about the cloud's extent / 2^depth.
  * 3. **Spurious pieces.** Poisson closes small blobs off where points are sparse or normals
  *    disagree; connected pieces with fewer vertices than setMinimumComponentShare () of the
  *    largest piece are dropped. Larger pieces stay: a second body is a real topology change.
  *
  * A copy holds the settings and the input, so one mesher per thread is a copy of a
  * configured one.
  */
class PointCloudMesher
{
public:
  /** \brief Shared pointer. */
  using Ptr = std::shared_ptr<PointCloudMesher>;
  /** \brief Shared pointer to const. */
  using ConstPtr = std::shared_ptr<const PointCloudMesher>;

  /** \brief Default Poisson octree depth: 2^7 = 128 cells across the cloud, 11,000-14,000
    * vertices on the generated human, the size the pipeline is tuned and timed at. */
  static constexpr int kDefaultDepth = 7;
  /** \brief Default neighbour count of the normal estimate. */
  static constexpr int kDefaultNormalNeighbours = 32;
  /** \brief Default radius of the smoothing of noisy clouds, in neighbourhood radii: off. On
    * the generated human with noise of 0.5% of the diagonal it raised recall a little and the
    * error more (doc/point_clouds.md). */
  static constexpr double kDefaultSmoothing = 0.0;
  /** \brief Default roughness above which a cloud is smoothed (when setSmoothing () is on):
    * clean clouds of generated bodies measure 0.05-0.14 (5,000-50,000 points), noise along the
    * normals of 0.1% of the diagonal 0.25 (Poisson's cells, about 0.7% of the diagonal at depth
    * 7, average that out), of 0.2% 0.45, of 0.5% (about the spacing of 20,000 points on a
    * human) 0.93. */
  static constexpr double kDefaultSmoothingThreshold = 0.3;
  /** \brief Default smallest share of the largest piece's vertices that a piece keeps. */
  static constexpr double kDefaultMinimumComponentShare = 0.05;

  /** \brief The cloud to mesh; its normals are estimated. */
  void
  setInputCloud (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud);

  /** \brief The cloud to mesh with its normals, used as they are when every one is finite and
    * non-zero (any orientation of each is fine for the direction, but they must agree with
    * each other: outward or inward everywhere), estimated otherwise. */
  void
  setInputCloud (const pcl::PointCloud<pcl::PointNormal>::ConstPtr& cloud);

  /** \brief Poisson octree depth, from 4 to 12 (default kDefaultDepth). */
  void
  setDepth (int depth);

  /** \brief See setDepth (). */
  int
  getDepth () const { return depth_; }

  /** \brief How many nearest neighbours the normal estimate uses, at least 3 (default
    * kDefaultNormalNeighbours). */
  void
  setNormalNeighbours (int k);

  /** \brief See setNormalNeighbours (). */
  int
  getNormalNeighbours () const { return normal_neighbours_; }

  /** \brief Radius of the moving-least-squares smoothing of a noisy cloud without normals
    * (setSmoothingThreshold ()), in units of the normal estimate's neighbourhood (the median
    * distance to the setNormalNeighbours ()-th nearest point), in [0, 10]; 0 turns smoothing
    * off (default kDefaultSmoothing). */
  void
  setSmoothing (double radius);

  /** \brief See setSmoothing (). */
  double
  getSmoothing () const { return smoothing_; }

  /** \brief Clouds without normals whose computeRoughness () exceeds \a roughness are smoothed
    * (setSmoothing ()) before their normals are estimated; 0 smooths every cloud (default
    * kDefaultSmoothingThreshold). */
  void
  setSmoothingThreshold (double roughness);

  /** \brief See setSmoothingThreshold (). */
  double
  getSmoothingThreshold () const { return smoothing_threshold_; }

  /** \brief Pieces of the surface with fewer vertices than \a share times the largest piece's
    * are dropped, share in [0, 1] (default kDefaultMinimumComponentShare; 0 keeps all). */
  void
  setMinimumComponentShare (double share);

  /** \brief See setMinimumComponentShare (). */
  double
  getMinimumComponentShare () const { return minimum_component_share_; }

  /** \brief The input cloud's measurement noise in units of its point spacing: the median over
    * its points of the RMS distance of each point's setNormalNeighbours () nearest from the
    * quadratic fitted to them (a smooth surface's curvature is in the quadratic, noise along
    * the normals is not), over the median distance to the nearest point. NaN points skipped;
    * 0 with fewer than 6 neighbours, through which a quadratic passes exactly.
    * \throws KinematicsException as reconstruct () does for a cloud too small to measure. */
  double
  computeRoughness () const;

  /** \brief Meshes the input cloud into \a mesh (outward-facing triangles).
    * \throws KinematicsException when no cloud was set, the cloud has no more points (not NaN)
    *         than the normal estimate's neighbours, a coordinate is infinite (naming the point),
    *         all points lie in a plane or on a line, or Poisson gives no surface.
    */
  void
  reconstruct (TriangleMesh& mesh) const;

private:
  pcl::PointCloud<pcl::PointNormal>::ConstPtr input_;
  int depth_ = kDefaultDepth;
  int normal_neighbours_ = kDefaultNormalNeighbours;
  double smoothing_ = kDefaultSmoothing;
  double smoothing_threshold_ = kDefaultSmoothingThreshold;
  double minimum_component_share_ = kDefaultMinimumComponentShare;
};

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
