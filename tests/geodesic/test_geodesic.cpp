#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/farthest_point_sampling.h>
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/geodesic/mu_function.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl::kinematics;

namespace {

/** Mean and max of |estimate - truth| / truth over vertices with truth > min_truth. */
std::pair<double, double>
relativeErrors (const Eigen::VectorXd& estimate, const Eigen::VectorXd& truth, double min_truth)
{
  double sum = 0.0, max = 0.0;
  int count = 0;
  for (Eigen::Index i = 0; i < truth.size (); ++i)
  {
    if (truth[i] <= min_truth)
      continue;
    const double e = std::abs (estimate[i] - truth[i]) / truth[i];
    sum += e;
    max = std::max (max, e);
    ++count;
  }
  return {sum / count, max};
}

Eigen::VectorXd
sphereGeodesics (const TriangleMesh& sphere, int source, double radius)
{
  Eigen::VectorXd truth (sphere.vertexCount ());
  const Eigen::Vector3d s = sphere.vertex (source).normalized ();
  for (int v = 0; v < sphere.vertexCount (); ++v)
    truth[v] = radius * std::acos (std::clamp (s.dot (sphere.vertex (v).normalized ()), -1.0, 1.0));
  return truth;
}

/** Two separated copies of a mesh: two components. */
TriangleMesh
twoCopies (const TriangleMesh& a, const Eigen::RowVector3d& offset)
{
  Vertices v (2 * a.vertexCount (), 3);
  v << a.vertices (), a.vertices ().rowwise () + offset;
  Faces f (2 * a.faceCount (), 3);
  f << a.faces (), a.faces ().array () + a.vertexCount ();
  return TriangleMesh (v, f);
}

}  // namespace

TEST (GeodesicDistance, FastMarchingMatchesGreatCircleDistancesOnASphere)
{
  const double radius = 2.0;
  const TriangleMesh sphere = synthetic::makeIcosphere (radius, 4);
  GeodesicDistance geodesic (sphere, GeodesicMethod::FastMarching);
  for (int source : {0, 17, 1000})
  {
    Eigen::VectorXd distances;
    geodesic.compute (source, distances);
    const auto [mean, max] = relativeErrors (distances, sphereGeodesics (sphere, source, radius), 0.3);
    // First-order fast marching: about 1% on 2,562 vertices, falling as the mesh is refined
    // (Dijkstra's edge paths stay 8.5% long whatever the resolution).
    EXPECT_LT (mean, 0.015) << "source " << source;
    EXPECT_LT (max, 0.06) << "source " << source;
  }
}

TEST (GeodesicDistance, DijkstraOverestimatesAndFastMarchingIsMoreAccurate)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 4);
  const Eigen::VectorXd truth = sphereGeodesics (sphere, 5, 1.0);
  GeodesicDistance dijkstra (sphere, GeodesicMethod::Dijkstra);
  GeodesicDistance marching (sphere, GeodesicMethod::FastMarching);
  Eigen::VectorXd d, m;
  dijkstra.compute (5, d);
  marching.compute (5, m);
  // Edge paths are never shorter than the surface geodesic (up to the chord/arc difference).
  for (int v = 0; v < sphere.vertexCount (); ++v)
    EXPECT_GE (d[v], truth[v] * 0.995);
  EXPECT_LT (relativeErrors (m, truth, 0.2).first, relativeErrors (d, truth, 0.2).first);
}

TEST (GeodesicDistance, UnrolledDistancesOnACylinder)
{
  const double radius = 1.0, height = 4.0;
  const int segments = 64, rings = 80;
  const TriangleMesh cylinder = synthetic::makeOpenCylinder (radius, height, segments, rings);
  GeodesicDistance geodesic (cylinder, GeodesicMethod::FastMarching);
  const int source = (rings / 2) * segments;  // middle ring, angle 0
  Eigen::VectorXd distances;
  geodesic.compute (source, distances);
  Eigen::VectorXd truth (cylinder.vertexCount ());
  for (int v = 0; v < cylinder.vertexCount (); ++v)
  {
    const Eigen::Vector3d p = cylinder.vertex (v);
    const double angle = std::abs (std::atan2 (p.y (), p.x ()));
    const double dz = p.z () - cylinder.vertex (source).z ();
    truth[v] = std::hypot (radius * angle, dz);
  }
  EXPECT_LT (relativeErrors (distances, truth, 0.5).first, 0.02);
}

TEST (GeodesicDistance, MultiSourceIsTheMinimumOfSingleSources)
{
  const TriangleMesh torus = synthetic::makeTorus (2.0, 0.6, 48, 20);
  GeodesicDistance geodesic (torus, GeodesicMethod::Dijkstra);
  Eigen::VectorXd a, b, both;
  geodesic.compute (3, a);
  geodesic.compute (500, b);
  geodesic.compute (std::vector<int>{3, 500}, both);
  EXPECT_NEAR ((both - a.cwiseMin (b)).cwiseAbs ().maxCoeff (), 0.0, 1e-12);
}

TEST (GeodesicDistance, OtherComponentsAreUnreachableAndSourcesAreChecked)
{
  const TriangleMesh two = twoCopies (synthetic::makeIcosphere (1.0, 2), {5, 0, 0});
  GeodesicDistance geodesic (two, GeodesicMethod::FastMarching);
  Eigen::VectorXd distances;
  geodesic.compute (0, distances);
  const int half = two.vertexCount () / 2;
  EXPECT_TRUE (distances.head (half).allFinite ());
  for (int v = half; v < two.vertexCount (); ++v)
    EXPECT_EQ (distances[v], kUnreachable);
  EXPECT_THROW (geodesic.compute (two.vertexCount (), distances), KinematicsException);
}

TEST (GeodesicDistance, ComputeWithinSettlesTheNeighbourhood)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 3);
  GeodesicDistance geodesic (sphere, GeodesicMethod::FastMarching);
  Eigen::VectorXd full, local;
  geodesic.compute (0, full);
  geodesic.computeWithin ({0}, 0.5, local);
  for (int v = 0; v < sphere.vertexCount (); ++v)
  {
    if (full[v] <= 0.5)
    {
      EXPECT_DOUBLE_EQ (local[v], full[v]);
    }
  }
}

TEST (FarthestPointSampling, SpreadsBasesOverComponentsByArea)
{
  const TriangleMesh big = synthetic::makeIcosphere (2.0, 3);
  const TriangleMesh small = synthetic::makeIcosphere (1.0, 3);
  Vertices v (big.vertexCount () + small.vertexCount (), 3);
  v << big.vertices (), small.vertices ().rowwise () + Eigen::RowVector3d (10, 0, 0);
  Faces f (big.faceCount () + small.faceCount (), 3);
  f << big.faces (), small.faces ().array () + big.vertexCount ();
  GeodesicDistance geodesic (TriangleMesh (v, f), GeodesicMethod::Dijkstra);
  const FarthestPointSamples samples = sampleFarthestPoints (geodesic, 20);
  int in_big = 0;
  for (int b : samples.bases)
    in_big += b < big.vertexCount ();
  EXPECT_EQ (in_big, 16);  // area ratio 4:1
  EXPECT_EQ (samples.bases.size (), 20u);
  for (int u = 0; u < geodesic.getInputMesh ().vertexCount (); ++u)
    EXPECT_EQ (u < big.vertexCount (), samples.bases[samples.cell_of[u]] < big.vertexCount ());
}

TEST (MuFunction, ExactMuIsConstantOnASphere)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 3);
  MuFunction mu_function;
  mu_function.setInputMesh (sphere);
  mu_function.setMethod (MuMethod::Exact);
  mu_function.setGeodesicMethod (GeodesicMethod::FastMarching);
  Eigen::VectorXd mu;
  mu_function.compute (mu);
  const double mean = mu.mean ();
  EXPECT_LT ((mu.array () - mean).abs ().maxCoeff () / mean, 0.01);
  // Area-weighted mu on the unit sphere: integral of the great-circle distance = 2 pi^2.
  EXPECT_NEAR (mean, 2.0 * M_PI * M_PI, 0.02 * 2.0 * M_PI * M_PI);
}

TEST (MuFunction, SampledMuIsWithinOnePercentOfExact)
{
  // An elongated, bumpy shape, so that mu varies a lot over the surface.
  TriangleMesh sphere = synthetic::makeIcosphere (1.0, 4);
  Vertices v = sphere.vertices ();
  for (int i = 0; i < v.rows (); ++i)
    v.row (i) = Eigen::RowVector3d (5.0 * v (i, 0), v (i, 1) * (1.0 + 0.3 * std::sin (4.0 * v (i, 0))), v (i, 2));
  const TriangleMesh shape = sphere.withVertices (v);
  for (MuWeighting weighting : {MuWeighting::Area, MuWeighting::Vertex})
  {
    MuFunction exact;
    exact.setInputMesh (shape);
    exact.setMethod (MuMethod::Exact);
    exact.setWeighting (weighting);
    MuFunction sampled = exact;
    sampled.setMethod (MuMethod::Sampled);
    Eigen::VectorXd mu_exact, mu_sampled;
    exact.compute (mu_exact);
    sampled.compute (mu_sampled);
    EXPECT_EQ (sampled.getBaseVertices ().size (), 64u);
    EXPECT_LT (relativeErrors (mu_sampled, mu_exact, 0.0).first, 0.01);
    EXPECT_GT (mu_exact.maxCoeff () / mu_exact.minCoeff (), 1.3);  // the test is not trivial
  }
}

TEST (MuFunction, SeveralComponentsGiveFiniteMuPerComponent)
{
  const TriangleMesh one = synthetic::makeIcosphere (1.0, 3);
  const TriangleMesh two = twoCopies (one, {4, 0, 0});
  MuFunction reference;
  reference.setMethod (MuMethod::Exact);
  reference.setInputMesh (one);
  Eigen::VectorXd mu_one;
  reference.compute (mu_one);
  for (MuMethod method : {MuMethod::Exact, MuMethod::Sampled})
  {
    MuFunction mu_function;
    mu_function.setMethod (method);
    mu_function.setInputMesh (two);
    Eigen::VectorXd mu_two;
    mu_function.compute (mu_two);
    ASSERT_TRUE (mu_two.allFinite ());
    // Each copy sums over itself only: the values of the single sphere.
    const int n = one.vertexCount ();
    const double tolerance = method == MuMethod::Exact ? 1e-9 : 0.01;
    EXPECT_LT (relativeErrors (mu_two.head (n), mu_one, 0.0).first, tolerance);
    EXPECT_LT (relativeErrors (mu_two.tail (n), mu_one, 0.0).first, tolerance);
  }
}

TEST (MuHistogram, NormalisedAndWeighted)
{
  Eigen::VectorXd values (4);
  values << 0.0, 0.26, 0.74, 1.0;
  Eigen::VectorXd weights (4);
  weights << 1, 1, 1, 5;
  const Eigen::VectorXd h = muHistogram (values, weights, 4);
  EXPECT_DOUBLE_EQ (h.sum (), 1.0);
  // Linear binning between bin centres 0.125, 0.375, 0.625, 0.875 (clamped at the ends).
  EXPECT_NEAR (h[0], (1.0 + 0.46) / 8.0, 1e-12);
  EXPECT_NEAR (h[1], 0.54 / 8.0, 1e-12);
  EXPECT_NEAR (h[2], 0.54 / 8.0, 1e-12);
  EXPECT_NEAR (h[3], (0.46 + 5.0) / 8.0, 1e-12);
  EXPECT_THROW (muHistogram (values, weights, 0), KinematicsException);
}

TEST (MuHistogram, HilagaNormalisationPerComponent)
{
  const TriangleMesh two = twoCopies (synthetic::makeIcosphere (1.0, 1), {4, 0, 0});
  Eigen::VectorXd mu = Eigen::VectorXd::LinSpaced (two.vertexCount (), 1.0, 2.0);
  const Eigen::VectorXd normalized = normalizeMu (two, mu);
  const int half = two.vertexCount () / 2;
  EXPECT_DOUBLE_EQ (normalized[0], 0.0);
  EXPECT_DOUBLE_EQ (normalized[half], 0.0);
  EXPECT_NEAR (normalized[half - 1], (mu[half - 1] - 1.0) / mu[half - 1], 1e-12);
  EXPECT_LT (normalized.maxCoeff (), 1.0);
}
