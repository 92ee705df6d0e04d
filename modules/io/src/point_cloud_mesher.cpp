// Point cloud to closed surface: normals, their orientation, Poisson, spurious pieces (a PCL
// adapter: includes PCL's k-d tree and surface reconstruction).

#include <pcl/kinematics/io/point_cloud_mesher.h>

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/mesh_topology.h>
#include <pcl/kinematics/common/statistics.h>

#include <pcl/common/io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>
#include <pcl/surface/poisson.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <queue>
#include <thread>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Neighbours = std::vector<std::vector<int>>;

Eigen::Vector3d
positionOf (const pcl::PointNormal& point)
{
  return {point.x, point.y, point.z};
}

Eigen::Vector3d
normalOf (const pcl::PointNormal& point)
{
  return {point.normal_x, point.normal_y, point.normal_z};
}

/** The cloud without its NaN points, which mark missing measurements in PCL (a depth camera's
  * organised cloud has one per pixel without depth); an infinite coordinate is an error. */
Cloud::ConstPtr
measuredPoints (const Cloud::ConstPtr& cloud)
{
  auto measured = std::make_shared<Cloud> ();
  measured->reserve (cloud->size ());
  for (std::size_t i = 0; i < cloud->size (); ++i)
  {
    const Eigen::Vector3d p = positionOf ((*cloud)[i]);
    if (p.hasNaN ())
      continue;
    if (!p.allFinite ())
      throw KinematicsException ("point " + std::to_string (i) + " of the cloud has an infinite coordinate");
    measured->push_back ((*cloud)[i]);
  }
  return measured;
}

bool
hasUsableNormals (const Cloud& cloud)
{
  return std::all_of (cloud.begin (), cloud.end (), [] (const pcl::PointNormal& point) {
    const Eigen::Vector3d n = normalOf (point);
    return n.allFinite () && n.squaredNorm () > 0.0;
  });
}

/** The k nearest other points of every point, made symmetric (j lists i when i lists j) so
  * that the neighbour graph is undirected. */
Neighbours
neighbourGraph (const Cloud::ConstPtr& cloud, int k)
{
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud (cloud);
  const int n = static_cast<int> (cloud->size ());
  Neighbours neighbours (static_cast<std::size_t> (n));
  std::vector<int> found;
  std::vector<float> squared_distances;
  for (int i = 0; i < n; ++i)
  {
    tree.nearestKSearch ((*cloud)[i], k + 1, found, squared_distances);
    for (int j : found)
      if (j != i)
      {
        neighbours[i].push_back (j);
        neighbours[j].push_back (i);
      }
  }
  for (std::vector<int>& list : neighbours)
  {
    std::sort (list.begin (), list.end ());
    list.erase (std::unique (list.begin (), list.end ()), list.end ());
  }
  return neighbours;
}

/** The centroid of the points \a indices of \a cloud. */
Eigen::Vector3d
centroidOf (const Cloud& cloud, const std::vector<int>& indices)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
  for (int i : indices)
    mean += positionOf (cloud[i]);
  return mean / static_cast<double> (indices.size ());
}

/** The scatter matrix of the points \a indices of \a cloud about \a mean. */
Eigen::Matrix3d
scatterAbout (const Cloud& cloud, const std::vector<int>& indices, const Eigen::Vector3d& mean)
{
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero ();
  for (int i : indices)
    scatter += (positionOf (cloud[i]) - mean) * (positionOf (cloud[i]) - mean).transpose ();
  return scatter;
}

/** The scatter matrix (unnormalised covariance) of the points \a indices of \a cloud. */
Eigen::Matrix3d
scatterOf (const Cloud& cloud, const std::vector<int>& indices)
{
  return scatterAbout (cloud, indices, centroidOf (cloud, indices));
}

/** The least-variance axis of the points \a patch (unoriented). */
Eigen::Vector3d
leastVarianceAxis (const Cloud& cloud, const std::vector<int>& patch)
{
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> (scatterOf (cloud, patch)).eigenvectors ().col (0);  // ascending
}

/** Hoppe et al. 1992: flips normals so that they agree along the minimum spanning tree of the
  * neighbour graph weighted by 1 - |n_i . n_j| (the tree follows the smoothest paths, so a flip
  * is decided between near-parallel normals), each piece of the graph starting outward at its
  * point farthest from the cloud's centroid. */
void
orientAlongSpanningTree (Cloud& cloud, const Neighbours& neighbours)
{
  const int n = static_cast<int> (cloud.size ());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
  for (const pcl::PointNormal& point : cloud)
    centroid += positionOf (point);
  centroid /= static_cast<double> (n);

  std::vector<int> by_distance (static_cast<std::size_t> (n));
  for (int i = 0; i < n; ++i)
    by_distance[i] = i;
  std::sort (by_distance.begin (), by_distance.end (), [&] (int a, int b) {
    return (positionOf (cloud[a]) - centroid).squaredNorm () > (positionOf (cloud[b]) - centroid).squaredNorm ();
  });

  const auto flip = [&] (int i) {
    cloud[i].normal_x = -cloud[i].normal_x;
    cloud[i].normal_y = -cloud[i].normal_y;
    cloud[i].normal_z = -cloud[i].normal_z;
  };
  std::vector<bool> oriented (static_cast<std::size_t> (n), false);
  using Edge = std::pair<double, std::pair<int, int>>;  // weight, (from, to)
  std::priority_queue<Edge, std::vector<Edge>, std::greater<>> frontier;
  for (int seed : by_distance)
  {
    if (oriented[seed])
      continue;
    // At the farthest point of a piece the surface faces away from the centroid.
    if (normalOf (cloud[seed]).dot (positionOf (cloud[seed]) - centroid) < 0.0)
      flip (seed);
    oriented[seed] = true;
    const auto push = [&] (int i) {
      for (int j : neighbours[i])
        if (!oriented[j])
          frontier.push ({1.0 - std::abs (normalOf (cloud[i]).dot (normalOf (cloud[j]))), {i, j}});
    };
    push (seed);
    while (!frontier.empty ())
    {
      const auto [from, to] = frontier.top ().second;
      frontier.pop ();
      if (oriented[to])
        continue;
      if (normalOf (cloud[from]).dot (normalOf (cloud[to])) < 0.0)
        flip (to);
      oriented[to] = true;
      push (to);
    }
  }
}

/** The RMS distance of the points \a patch from the quadratic height field fitted to them over
  * their least-variance plane: what a smooth surface does not explain (its curvature is in the
  * quadratic), so measurement noise along the normals. */
double
quadraticFitResidual (const Cloud& cloud, const std::vector<int>& patch)
{
  const Eigen::Vector3d mean = centroidOf (cloud, patch);
  const Eigen::Matrix3d axes =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> (scatterAbout (cloud, patch, mean)).eigenvectors ();
  const Eigen::Index n = static_cast<Eigen::Index> (patch.size ());
  Eigen::MatrixXd basis (n, 6);
  Eigen::VectorXd height (n);
  for (Eigen::Index r = 0; r < n; ++r)
  {
    const Eigen::Vector3d local = axes.transpose () * (positionOf (cloud[patch[r]]) - mean);
    const double u = local.z (), v = local.y ();  // eigenvalues ascend: x is the normal
    basis.row (r) << 1.0, u, v, u * u, u * v, v * v;
    height (r) = local.x ();
  }
  const Eigen::VectorXd coefficients = basis.colPivHouseholderQr ().solve (height);
  return std::sqrt ((basis * coefficients - height).squaredNorm () / static_cast<double> (n));
}

/** What the neighbourhoods of a cloud's points tell (every 20th point is enough for medians). */
struct NeighbourhoodStatistics
{
  double radius = 0.0;     ///< median distance to the k-th nearest point: a normal estimate's reach
  double roughness = 0.0;  ///< median quadraticFitResidual () over the k nearest, over the median spacing
                           ///< (0 when all points coincide)
};

NeighbourhoodStatistics
neighbourhoodStatistics (const Cloud::ConstPtr& cloud, int k)
{
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud (cloud);
  std::vector<int> found;
  std::vector<float> squared_distances;
  std::vector<double> radii, residuals, spacings;
  for (std::size_t i = 0; i < cloud->size (); i += 20)
  {
    tree.nearestKSearch ((*cloud)[i], k + 1, found, squared_distances);
    radii.push_back (std::sqrt (static_cast<double> (squared_distances.back ())));
    // The nearest point apart: a merged capture may hold a point twice.
    const auto apart = std::upper_bound (squared_distances.begin (), squared_distances.end (), 0.0f);
    if (apart != squared_distances.end ())
      spacings.push_back (std::sqrt (static_cast<double> (*apart)));
    residuals.push_back (quadraticFitResidual (*cloud, found));
  }
  const double spacing = spacings.empty () ? 0.0 : median (std::move (spacings));
  return {median (std::move (radii)), spacing > 0.0 ? median (std::move (residuals)) / spacing : 0.0};
}

/** The points moved onto the quadratic surface fitted round each (moving least squares, PCL's
  * pcl::MovingLeastSquares) within \a radius: a depth camera's noise along the normals is
  * averaged out, and a curved limb is not flattened as a plane fit would. */
Cloud::Ptr
smoothedByMovingLeastSquares (const Cloud::ConstPtr& cloud, double radius)
{
  pcl::MovingLeastSquares<pcl::PointNormal, pcl::PointNormal> mls;
  mls.setInputCloud (cloud);
  mls.setPolynomialOrder (2);
  mls.setSearchMethod (std::make_shared<pcl::search::KdTree<pcl::PointNormal>> ());
  mls.setSearchRadius (radius);
  mls.setComputeNormals (false);
  auto smoothed = std::make_shared<Cloud> ();
  mls.process (*smoothed);
  for (pcl::PointNormal& point : *smoothed)  // estimated again from the smoothed points
    point.normal_x = point.normal_y = point.normal_z = 0.0f;
  return smoothed;
}

/** The cloud's normals, estimated and oriented. */
Cloud::Ptr
withEstimatedNormals (const Cloud::ConstPtr& input, int k)
{
  auto cloud = std::make_shared<Cloud> (*input);
  const Neighbours neighbours = neighbourGraph (input, k);
  std::vector<int> patch;  // a point and its neighbours, reused from point to point
  for (int i = 0; i < static_cast<int> (cloud->size ()); ++i)
  {
    patch.assign (1, i);
    patch.insert (patch.end (), neighbours[i].begin (), neighbours[i].end ());
    const Eigen::Vector3d axis = leastVarianceAxis (*cloud, patch);
    (*cloud)[i].normal_x = static_cast<float> (axis.x ());
    (*cloud)[i].normal_y = static_cast<float> (axis.y ());
    (*cloud)[i].normal_z = static_cast<float> (axis.z ());
  }
  orientAlongSpanningTree (*cloud, neighbours);
  return cloud;
}

void
checkSpansVolume (const Cloud& cloud)
{
  std::vector<int> all (cloud.size ());
  std::iota (all.begin (), all.end (), 0);
  const Eigen::Vector3d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> (scatterOf (cloud, all)).eigenvalues ();
  if (!(spread (0) > 1e-12 * spread (2)))
    throw KinematicsException ("the cloud's points lie in a plane or on a line: no closed surface can be made of them");
}

/** Poisson reconstruction of \a cloud (with oriented normals) as vertices and triangles. */
TriangleMesh
poissonSurface (const Cloud::ConstPtr& cloud, int depth)
{
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth (depth);
  poisson.setThreads (1);
  poisson.setInputCloud (cloud);
  Cloud points;
  std::vector<pcl::Vertices> polygons;
  {
    // PCL's Poisson keeps its octree nodes in a static allocator, so two reconstructions must
    // not run at once (the sequence loader reads frames on several threads).
    static std::mutex poisson_mutex;
    std::lock_guard<std::mutex> lock (poisson_mutex);
    poisson.reconstruct (points, polygons);
  }
  if (points.empty () || polygons.empty ())
    throw KinematicsException ("Poisson reconstruction gave no surface (too few points, or normals that disagree)");
  Vertices vertices (static_cast<Eigen::Index> (points.size ()), 3);
  for (std::size_t i = 0; i < points.size (); ++i)
    vertices.row (static_cast<Eigen::Index> (i)) = positionOf (points[i]).transpose ();
  Faces faces (static_cast<Eigen::Index> (polygons.size ()), 3);
  for (std::size_t f = 0; f < polygons.size (); ++f)
  {
    if (polygons[f].vertices.size () != 3)
      throw KinematicsException ("Poisson reconstruction gave a polygon of " +
                                 std::to_string (polygons[f].vertices.size ()) + " corners");
    for (int c = 0; c < 3; ++c)
      faces (static_cast<Eigen::Index> (f), c) = static_cast<int> (polygons[f].vertices[c]);
  }
  return TriangleMesh (std::move (vertices), std::move (faces));
}

/** \a mesh without its pieces of fewer than \a share times the largest piece's vertices, each
  * remaining piece wound so that its signed volume is positive (outward normals). */
TriangleMesh
largePiecesOutward (const TriangleMesh& mesh, double share)
{
  const MeshTopology& topology = mesh.topology ();
  const std::vector<int>& component = topology.componentOf ();
  const std::vector<int>& sizes = topology.componentSizes ();
  const int largest = *std::max_element (sizes.begin (), sizes.end ());
  const Faces& faces = mesh.faces ();
  const Vertices& vertices = mesh.vertices ();

  std::vector<double> volume (sizes.size (), 0.0);  // six times each piece's signed volume
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
    volume[component[faces (f, 0)]] += vertices.row (faces (f, 0))
                                           .dot (vertices.row (faces (f, 1)).cross (vertices.row (faces (f, 2))));

  std::vector<int> new_index (static_cast<std::size_t> (vertices.rows ()), -1);
  int kept = 0;
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
    if (sizes[component[v]] >= share * largest && sizes[component[v]] > 1)
      new_index[v] = kept++;
  Vertices kept_vertices (kept, 3);
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
    if (new_index[v] >= 0)
      kept_vertices.row (new_index[v]) = vertices.row (v);
  std::vector<Eigen::Vector3i> kept_faces;
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
    if (new_index[faces (f, 0)] >= 0)
    {
      Eigen::Vector3i corners (new_index[faces (f, 0)], new_index[faces (f, 1)], new_index[faces (f, 2)]);
      if (volume[component[faces (f, 0)]] < 0.0)
        std::swap (corners (1), corners (2));
      kept_faces.push_back (corners);
    }
  Faces out_faces (static_cast<Eigen::Index> (kept_faces.size ()), 3);
  for (std::size_t f = 0; f < kept_faces.size (); ++f)
    out_faces.row (static_cast<Eigen::Index> (f)) = kept_faces[f].transpose ();
  return TriangleMesh (std::move (kept_vertices), std::move (out_faces));
}

/** The input's measured points (measuredPoints ()), checked to be enough for a normal estimate
  * with \a k neighbours and to span a volume. */
Cloud::ConstPtr
checkedMeasuredPoints (const Cloud::ConstPtr& input, int k)
{
  if (!input)
    throw KinematicsException ("PointCloudMesher: no input cloud (call setInputCloud first)");
  Cloud::ConstPtr points = measuredPoints (input);
  if (static_cast<int> (points->size ()) <= k)
    throw KinematicsException ("the cloud has " + std::to_string (points->size ()) + " points that are not NaN (of " +
                               std::to_string (input->size ()) + "); meshing needs more than " + std::to_string (k) +
                               " (the normal estimate's neighbours)");
  checkSpansVolume (*points);
  return points;
}

}  // namespace

void
PointCloudMesher::setInputCloud (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud)
{
  if (!cloud)
  {
    input_.reset ();
    return;
  }
  auto copy = std::make_shared<Cloud> ();
  pcl::copyPointCloud (*cloud, *copy);  // normals 0: estimated in reconstruct ()
  input_ = std::move (copy);
}

void
PointCloudMesher::setInputCloud (const pcl::PointCloud<pcl::PointNormal>::ConstPtr& cloud)
{
  input_ = cloud;
}

void
PointCloudMesher::setDepth (int depth)
{
  if (depth < 4 || depth > 12)
    throw KinematicsException ("Poisson depth must be in [4, 12], got " + std::to_string (depth));
  depth_ = depth;
}

void
PointCloudMesher::setNormalNeighbours (int k)
{
  if (k < 3)
    throw KinematicsException ("the normal estimate needs at least 3 neighbours, got " + std::to_string (k));
  normal_neighbours_ = k;
}

void
PointCloudMesher::setSmoothing (double radius)
{
  if (!(radius >= 0.0 && radius <= 10.0))
    throw KinematicsException ("the smoothing radius must be in [0, 10] neighbourhood radii, got " + std::to_string (radius));
  smoothing_ = radius;
}

void
PointCloudMesher::setSmoothingThreshold (double roughness)
{
  if (!(roughness >= 0.0 && std::isfinite (roughness)))
    throw KinematicsException ("the smoothing threshold must be a roughness >= 0, got " + std::to_string (roughness));
  smoothing_threshold_ = roughness;
}

void
PointCloudMesher::setMinimumComponentShare (double share)
{
  if (!(share >= 0.0 && share <= 1.0))
    throw KinematicsException ("the smallest piece share must be in [0, 1], got " + std::to_string (share));
  minimum_component_share_ = share;
}

double
PointCloudMesher::computeRoughness () const
{
  return neighbourhoodStatistics (checkedMeasuredPoints (input_, normal_neighbours_), normal_neighbours_).roughness;
}

void
PointCloudMesher::reconstruct (TriangleMesh& mesh) const
{
  const Cloud::ConstPtr points = checkedMeasuredPoints (input_, normal_neighbours_);
  Cloud::ConstPtr oriented;
  if (hasUsableNormals (*points))
    oriented = points;
  else
  {
    Cloud::ConstPtr smoothed = points;
    if (smoothing_ > 0.0)
      if (const NeighbourhoodStatistics measured = neighbourhoodStatistics (points, normal_neighbours_);
          measured.roughness > smoothing_threshold_)
        smoothed = smoothedByMovingLeastSquares (points, smoothing_ * measured.radius);
    oriented = withEstimatedNormals (smoothed, normal_neighbours_);
  }
  mesh = largePiecesOutward (poissonSurface (oriented, depth_), minimum_component_share_);
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
