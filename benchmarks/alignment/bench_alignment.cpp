// Step II building blocks at the paper's scale (about 10,000 vertices per frame):
// ARAP factorisation, ARAP deformation with 10 iterations, and correspondence search by
// nearest geodesic coordinates (10,000 x 10,000, L = 5..8), and the whole of Step II
// (GeodesicAligner: leaves, tracking, geodesic coordinates, matching, ARAP with 10 iterations
// and the closest-point rounds) per frame of a generated human at about 10,000 vertices.
//
//   build/benchmarks/bench_alignment [--benchmark_filter=...]
//
// The crane cases run when ../shared/data/crane is present (PCL_KINEMATICS_DATA_DIR).

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/alignment/arap_deformation.h>
#include <pcl/kinematics/alignment/geodesic_aligner.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/alignment/geodesic_correspondence.h>
#include <pcl/kinematics/common/rotation_fit.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#ifdef PCL_KINEMATICS_BENCH_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace pcl::kinematics;

namespace {

// --- inputs -------------------------------------------------------------------------------

std::filesystem::path
dataDir ()
{
  const char* from_env = std::getenv ("PCL_KINEMATICS_DATA_DIR");
  return from_env ? from_env : PCL_KINEMATICS_DATA_DIR;
}

/** A crane frame, or null where the shared data is absent. */
TriangleMesh::ConstPtr
readObj (const std::filesystem::path& file)
{
  if (!std::filesystem::exists (file))
    return nullptr;
  return std::make_shared<TriangleMesh> (io::loadMesh (file.string ()));
}

TriangleMesh::ConstPtr
craneFrame (int frame)
{
  static std::map<int, TriangleMesh::ConstPtr> cache;
  auto it = cache.find (frame);
  if (it != cache.end ())
    return it->second;
  char name[32];
  std::snprintf (name, sizeof (name), "mesh_%04d.obj", frame);
  return cache[frame] = readObj (dataDir () / "crane" / name);
}

TriangleMesh::ConstPtr
sphere10k ()
{
  static const auto mesh = std::make_shared<TriangleMesh> (synthetic::makeIcosphere (1.0, 5));
  return mesh;
}

std::vector<int>
allVertices (const TriangleMesh& mesh)
{
  std::vector<int> indices (mesh.vertexCount ());
  std::iota (indices.begin (), indices.end (), 0);
  return indices;
}

/** A smooth non-rigid motion of the sphere (a twist about z growing with z, a bulge, a
  * shift) plus per-vertex noise: the kind of targets geodesic correspondences give.
  */
Vertices
sphereTargets (const TriangleMesh& mesh, double noise)
{
  std::mt19937 rng (42);
  std::normal_distribution<double> normal (0.0, noise * mesh.edgeLengths ().mean ());
  Vertices t (mesh.vertexCount (), 3);
  for (int v = 0; v < mesh.vertexCount (); ++v)
  {
    const Eigen::Vector3d p = mesh.vertex (v);
    const Eigen::Matrix3d twist
        = Eigen::AngleAxisd (0.6 * p.z (), Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
    Eigen::Vector3d q = twist * p;
    q.x () *= 1.0 + 0.15 * p.z ();
    q += Eigen::Vector3d (0.2, 0.0, 0.1)
         + Eigen::Vector3d (normal (rng), normal (rng), normal (rng));
    t.row (v) = q.transpose ();
  }
  return t;
}

struct ArapCase
{
  TriangleMesh::ConstPtr reference;
  Vertices targets;
};

/** 0: icosphere (10,242 vertices) onto a twisted, noisy copy; 1: crane frame 0 onto crane
  * frame 10 (real motion, true correspondences since the crane has fixed connectivity).
  */
const ArapCase*
arapCase (int which)
{
  static std::map<int, std::unique_ptr<ArapCase>> cache;
  auto it = cache.find (which);
  if (it != cache.end ())
    return it->second.get ();
  auto c = std::make_unique<ArapCase> ();
  if (which == 0)
  {
    c->reference = sphere10k ();
    c->targets = sphereTargets (*c->reference, 0.1);
  }
  else
  {
    c->reference = craneFrame (0);
    const auto target = craneFrame (10);
    if (!c->reference || !target || target->vertexCount () != c->reference->vertexCount ())
      c.reset ();
    else
      c->targets = target->vertices ();
  }
  return (cache[which] = std::move (c)).get ();
}

const char*
caseName (int which)
{
  return which == 0 ? "icosphere5" : "crane0->10";
}

// --- ARAP ---------------------------------------------------------------------------------

/** Edge weights, half-edge data, system matrix assembly and its sparse LDL^T: the one-off
  * cost per reference mesh (per interval).
  */
void
BM_ArapFactorize (benchmark::State& state)
{
  const ArapCase* c = arapCase (static_cast<int> (state.range (0)));
  if (!c)
  {
    state.SkipWithError ("crane data not found");
    return;
  }
  for (auto _ : state)
  {
    ArapDeformation arap;
    arap.setInputMesh (c->reference);
    arap.setConstraintVertices (allVertices (*c->reference));
    arap.factorize ();
    benchmark::DoNotOptimize (arap.isFactorized ());
  }
  state.SetLabel (std::string (caseName (static_cast<int> (state.range (0)))) + ", " +
                  std::to_string (c->reference->vertexCount ()) + " vertices");
}
BENCHMARK (BM_ArapFactorize)->Arg (0)->Arg (1)->Unit (benchmark::kMillisecond);

/** One frame of Step II's deformation: range(1) local/global iterations with the
  * factorisation reused (it is made before the timed loop). Every vertex is constrained,
  * as with dense geodesic correspondences.
  */
void
BM_ArapDeform (benchmark::State& state)
{
  const int which = static_cast<int> (state.range (0));
  const ArapCase* c = arapCase (which);
  if (!c)
  {
    state.SkipWithError ("crane data not found");
    return;
  }
  ArapDeformation arap;
  arap.setInputMesh (c->reference);
  arap.setConstraintVertices (allVertices (*c->reference));
  arap.setIterations (static_cast<int> (state.range (1)));
  arap.factorize ();
  Vertices output;
  for (auto _ : state)
  {
    arap.deform (c->targets, output);
    benchmark::DoNotOptimize (output.data ());
  }
  const double residual = (output - c->targets).rowwise ().norm ().mean () /
                          c->reference->boundingBoxDiagonal ();
  state.counters["factorizations"] = arap.getFactorizationCount ();
  state.counters["residual_%diag"] = 100.0 * residual;
  state.counters["energy"] = arap.getEnergy ();
  state.SetLabel (std::string (caseName (which)) + ", " + std::to_string (state.range (1)) +
                  " iterations");
}
BENCHMARK (BM_ArapDeform)
    ->Args ({0, 1})
    ->Args ({0, 10})
    ->Args ({1, 1})
    ->Args ({1, 10})
    ->Unit (benchmark::kMillisecond);

/** The local step's rotation fits alone: 10,242 signed 3x3 SVDs of one-ring covariances
  * (cold start, as in the first iteration without a guess, and warm, as later).
  */
void
BM_RotationFits (benchmark::State& state)
{
  const TriangleMesh& mesh = *sphere10k ();
  const Vertices targets = sphereTargets (mesh, 0.1);
  const auto& offsets = mesh.topology ().neighborOffsets ();
  const auto& neighbors = mesh.topology ().neighbors ();
  std::vector<Eigen::Matrix3d> covariances (mesh.vertexCount ()), guesses (mesh.vertexCount ());
  for (int i = 0; i < mesh.vertexCount (); ++i)
  {
    Eigen::Matrix3d rest = Eigen::Matrix3d::Zero (), s = Eigen::Matrix3d::Zero ();
    for (int k = offsets[i]; k < offsets[i + 1]; ++k)
    {
      const Eigen::Vector3d e
          = (mesh.vertices ().row (i) - mesh.vertices ().row (neighbors[k])).transpose ();
      const Eigen::Vector3d d = (targets.row (i) - targets.row (neighbors[k])).transpose ();
      s += e * d.transpose ();
      rest += e * e.transpose ();
    }
    covariances[i] = s;
    guesses[i] = state.range (0) ? computeSignedSvd3 (rest).u : Eigen::Matrix3d::Identity ();
  }
  for (auto _ : state)
    for (int i = 0; i < mesh.vertexCount (); ++i)
      benchmark::DoNotOptimize (fitRotation (covariances[i], guesses[i]));
  state.SetItemsProcessed (state.iterations () * mesh.vertexCount ());
  state.SetLabel (state.range (0) ? "guess: rest one-ring U" : "no guess");
}
BENCHMARK (BM_RotationFits)->Arg (0)->Arg (1)->Unit (benchmark::kMillisecond);

/** The local step's rotation fits from the second ARAP iteration on: Newton refinement
  * (refineRotation) from the rotation of a slightly different covariance, as consecutive
  * iterations have (here: another noise sample of the same targets).
  */
void
BM_RotationRefine (benchmark::State& state)
{
  const TriangleMesh& mesh = *sphere10k ();
  const Vertices targets = sphereTargets (mesh, 0.1);
  Vertices other = targets;
  std::mt19937 rng (7);
  std::normal_distribution<double> normal (0.0, 0.01 * mesh.edgeLengths ().mean ());
  for (Eigen::Index i = 0; i < other.size (); ++i)
    other.data ()[i] += normal (rng);
  const auto& offsets = mesh.topology ().neighborOffsets ();
  const auto& neighbors = mesh.topology ().neighbors ();
  std::vector<Eigen::Matrix3d> covariances (mesh.vertexCount ()), guesses (mesh.vertexCount ());
  for (int i = 0; i < mesh.vertexCount (); ++i)
  {
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero (), previous = Eigen::Matrix3d::Zero ();
    for (int k = offsets[i]; k < offsets[i + 1]; ++k)
    {
      const Eigen::Vector3d e =
          (mesh.vertices ().row (i) - mesh.vertices ().row (neighbors[k])).transpose ();
      s += e * (targets.row (i) - targets.row (neighbors[k]));
      previous += e * (other.row (i) - other.row (neighbors[k]));
    }
    covariances[i] = s;
    guesses[i] = fitRotation (previous);
  }
  int fallbacks = 0;
  for (auto _ : state)
  {
    fallbacks = 0;
    for (int i = 0; i < mesh.vertexCount (); ++i)
    {
      Eigen::Matrix3d r = guesses[i];
      if (!refineRotation (covariances[i], r))
      {
        r = fitRotation (covariances[i]);
        ++fallbacks;
      }
      benchmark::DoNotOptimize (r);
    }
  }
  state.SetItemsProcessed (state.iterations () * mesh.vertexCount ());
  state.counters["svd_fallbacks"] = fallbacks;
}
BENCHMARK (BM_RotationRefine)->Unit (benchmark::kMillisecond);

/** Eigen's JacobiSVD with the reflection fix, for comparison with BM_RotationFits. */
void
BM_RotationFitsEigenJacobiSvd (benchmark::State& state)
{
  std::mt19937 rng (1);
  std::uniform_real_distribution<double> uniform (-1.0, 1.0);
  std::vector<Eigen::Matrix3d> covariances (10242);
  for (auto& m : covariances)
    for (int k = 0; k < 9; ++k)
      m.data ()[k] = uniform (rng);
  for (auto _ : state)
    for (const auto& m : covariances)
    {
      Eigen::JacobiSVD<Eigen::Matrix3d> svd (m, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d u = svd.matrixU ();
      if ((svd.matrixV () * u.transpose ()).determinant () < 0.0)
        u.col (2) = -u.col (2);
      benchmark::DoNotOptimize ((svd.matrixV () * u.transpose ()).eval ());
    }
  state.SetItemsProcessed (state.iterations () * 10242);
}
BENCHMARK (BM_RotationFitsEigenJacobiSvd)->Unit (benchmark::kMillisecond);

/** The cotangent system matrix L + C of a mesh (every vertex constrained with weight 1). */
Eigen::SparseMatrix<double>
systemMatrix (const TriangleMesh::ConstPtr& mesh)
{
  ArapDeformation arap;
  arap.setInputMesh (mesh);
  const Eigen::VectorXd w = arap.getEdgeWeights ();
  const Edges& edges = mesh->topology ().edges ();
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
  {
    const int a = edges (e, 0), b = edges (e, 1);
    triplets.insert (triplets.end (), {{a, a, w[e]}, {b, b, w[e]}, {a, b, -w[e]}, {b, a, -w[e]}});
  }
  for (int v = 0; v < mesh->vertexCount (); ++v)
    triplets.emplace_back (v, v, 1.0);
  Eigen::SparseMatrix<double> m (mesh->vertexCount (), mesh->vertexCount ());
  m.setFromTriplets (triplets.begin (), triplets.end ());
  return m;
}

/** The global step's solve alone with Eigen's SimplicialLDLT (what ArapDeformation uses):
  * range(1) = 0 factorises, 1 solves for three right-hand sides (x, y, z).
  */
template <typename Solver>
void
solverBenchmark (benchmark::State& state)
{
  const ArapCase* c = arapCase (static_cast<int> (state.range (0)));
  if (!c)
  {
    state.SkipWithError ("crane data not found");
    return;
  }
  const Eigen::SparseMatrix<double> m = systemMatrix (c->reference);
  const Eigen::MatrixXd rhs = c->reference->vertices ();
  Solver solver;
  solver.compute (m);
  Eigen::MatrixXd x;
  for (auto _ : state)
  {
    if (state.range (1) == 0)
    {
      solver.compute (m);
      benchmark::DoNotOptimize (solver.info ());
    }
    else
    {
      x = solver.solve (rhs);
      benchmark::DoNotOptimize (x.data ());
    }
  }
  state.SetLabel (std::string (caseName (static_cast<int> (state.range (0)))) +
                  (state.range (1) == 0 ? ", factorize" : ", solve 3 columns"));
}

void
BM_SolverEigenSimplicialLDLT (benchmark::State& state)
{
  solverBenchmark<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> (state);
}
BENCHMARK (BM_SolverEigenSimplicialLDLT)
    ->Args ({0, 0})
    ->Args ({0, 1})
    ->Args ({1, 0})
    ->Args ({1, 1})
    ->Unit (benchmark::kMillisecond);

#ifdef PCL_KINEMATICS_BENCH_CHOLMOD
/** The same with CHOLMOD's supernodal Cholesky (SuiteSparse), for the record only. */
void
BM_SolverCholmodSupernodalLLT (benchmark::State& state)
{
  solverBenchmark<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>> (state);
}
BENCHMARK (BM_SolverCholmodSupernodalLLT)
    ->Args ({0, 0})
    ->Args ({0, 1})
    ->Args ({1, 0})
    ->Args ({1, 1})
    ->Unit (benchmark::kMillisecond);
#endif

// --- correspondence -----------------------------------------------------------------------

/** Stand-ins for geodesic coordinates until the geodesic module is there: Euclidean
  * distances from every vertex to L spread-out vertices (farthest-point order). Like the
  * real ones they are a 2-manifold embedded in R^L, which is what a k-d tree's speed
  * depends on. The target frame is the mesh jittered by 1% of its size.
  */
GeodesicCoordinates
distanceCoordinates (const Vertices& points, const std::vector<int>& anchors,
                     const Vertices& anchor_points)
{
  GeodesicCoordinates c (points.rows (), static_cast<Eigen::Index> (anchors.size ()));
  for (Eigen::Index v = 0; v < points.rows (); ++v)
    for (std::size_t l = 0; l < anchors.size (); ++l)
      c (v, static_cast<Eigen::Index> (l))
          = (points.row (v) - anchor_points.row (anchors[l])).norm ();
  return c;
}

std::vector<int>
farthestPoints (const Vertices& points, int count)
{
  std::vector<int> chosen = {0};
  Eigen::VectorXd nearest = (points.rowwise () - points.row (0)).rowwise ().norm ();
  while (static_cast<int> (chosen.size ()) < count)
  {
    Eigen::Index next = 0;
    nearest.maxCoeff (&next);
    chosen.push_back (static_cast<int> (next));
    nearest = nearest.cwiseMin ((points.rowwise () - points.row (next)).rowwise ().norm ());
  }
  return chosen;
}

struct CoordinateCase
{
  GeodesicCoordinates source;
  GeodesicCoordinates target;
};

/** \a kind 0: distance stand-ins on the crane's first frame (or the 10k icosphere without
  * the data); 1: 10,000 x 10,000 uniform random rows, the k-d tree's hard case.
  */
const CoordinateCase&
coordinateCase (int kind, int leaves)
{
  static std::map<std::pair<int, int>, CoordinateCase> cache;
  const auto key = std::make_pair (kind, leaves);
  auto it = cache.find (key);
  if (it != cache.end ())
    return it->second;
  CoordinateCase c;
  std::mt19937 rng (leaves);
  if (kind == 0)
  {
    const auto crane = craneFrame (0);
    const TriangleMesh& mesh = crane ? *crane : *sphere10k ();
    const double size = mesh.boundingBoxDiagonal ();
    std::normal_distribution<double> jitter (0.0, 0.01 * size);
    Vertices moved = mesh.vertices ();
    for (Eigen::Index i = 0; i < moved.size (); ++i)
      moved.data ()[i] += jitter (rng);
    const std::vector<int> anchors = farthestPoints (mesh.vertices (), leaves);
    c.source = distanceCoordinates (mesh.vertices (), anchors, mesh.vertices ());
    c.target = distanceCoordinates (moved, anchors, moved);
  }
  else
  {
    std::uniform_real_distribution<double> uniform (0.0, 1.0);
    c.source.resize (10000, leaves);
    c.target.resize (10000, leaves);
    for (Eigen::Index i = 0; i < c.source.size (); ++i)
    {
      c.source.data ()[i] = uniform (rng);
      c.target.data ()[i] = uniform (rng);
    }
  }
  return cache[key] = std::move (c);
}

/** Tree over the target frame plus one query per source vertex: the per-frame cost. */
void
BM_CorrespondenceFrame (benchmark::State& state)
{
  const CoordinateCase& c
      = coordinateCase (static_cast<int> (state.range (0)), static_cast<int> (state.range (1)));
  GeodesicCorrespondence correspondence;
  correspondence.setInputSource (c.source);
  Eigen::VectorXi indices;
  Eigen::VectorXd distances;
  for (auto _ : state)
  {
    correspondence.setInputTarget (c.target);
    correspondence.determineCorrespondences (indices, distances);
    benchmark::DoNotOptimize (indices.data ());
  }
  state.SetLabel (std::string (state.range (0) == 0 ? (craneFrame (0) ? "crane" : "icosphere5")
                                                    : "uniform random")
                  + ", " + std::to_string (c.source.rows ()) + " x "
                  + std::to_string (c.target.rows ())
                  + ", L = " + std::to_string (state.range (1)));
}
BENCHMARK (BM_CorrespondenceFrame)
    ->ArgsProduct ({{0, 1}, {5, 6, 7, 8}})
    ->Unit (benchmark::kMillisecond);

/** The same with the mutual-consistency check (a second tree over the source, built once). */
void
BM_CorrespondenceReciprocal (benchmark::State& state)
{
  const CoordinateCase& c = coordinateCase (0, static_cast<int> (state.range (0)));
  GeodesicCorrespondence correspondence;
  correspondence.setInputSource (c.source);
  Eigen::VectorXi indices;
  Eigen::VectorXd distances;
  for (auto _ : state)
  {
    correspondence.setInputTarget (c.target);
    correspondence.determineReciprocalCorrespondences (indices, distances);
    benchmark::DoNotOptimize (indices.data ());
  }
  state.counters["mutual_%"] = 100.0 * (indices.array () >= 0).cast<double> ().mean ();
}
BENCHMARK (BM_CorrespondenceReciprocal)->Arg (5)->Arg (8)->Unit (benchmark::kMillisecond);

// --- the whole stage ------------------------------------------------------------------------

/** A generated human of about 10,000 vertices per frame, varying connectivity, the first
  * frames of a 60-frame motion, with Step I's sampled mu (64 bases), made once. */
struct StageCase
{
  MeshSequence::Ptr frames;
  std::vector<Eigen::VectorXd> mu;
};

const StageCase&
stageCase ()
{
  static const StageCase made = [] {
    synthetic::ArticulatedBodyGenerator generator;
    generator.setPreset ("human");
    generator.setFrameCount (60);
    generator.setSeed (7);
    generator.setResolution (112);
    synthetic::SyntheticSequence sequence;
    generator.generate (sequence);
    StageCase c;
    c.frames = std::make_shared<MeshSequence> ();
    for (int f = 0; f < 9; ++f)
    {
      c.frames->addFrame (sequence.frames[f]);
      MuFunction mu_function;
      mu_function.setInputMesh (sequence.frames[f]);
      c.mu.emplace_back ();
      mu_function.compute (c.mu.back ());
    }
    return c;
  }();
  return made;
}

/** Step II per frame, wall time: GeodesicAligner::align over one 9-frame interval, divided by 9.
  * First argument 0: Step I's mu reused (as the paper and kinematic_estimate do), 1: mu
  * computed here too; second: the closest-point rounds (default 16); third: threads (the two
  * chains either side of the reference run in parallel with 2); fourth: rigidity passes
  * (default 1: the interval is aligned twice). */
void
BM_GeodesicAlignerPerFrame (benchmark::State& state)
{
  const StageCase& c = stageCase ();
  GeodesicAligner aligner;
  aligner.setInputSequence (c.frames);
  aligner.setArapIterations (10);
  aligner.setRefinementRounds (static_cast<int> (state.range (1)));
  aligner.setThreads (static_cast<int> (state.range (2)));
  aligner.setRigidityPasses (static_cast<int> (state.range (3)));
  if (state.range (0) == 0)
    aligner.setMu (c.mu);
  std::vector<AlignedInterval> aligned;
  for (auto _ : state)
  {
    aligner.align (aligned);
    benchmark::DoNotOptimize (aligned.data ());
  }
  const int frames = c.frames->size ();
  double residual = 0.0;
  for (const double r : aligned[0].residuals)
    residual += r / frames;
  state.counters["s_per_frame"] =
      benchmark::Counter (static_cast<double> (frames), benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
  state.counters["vertices"] = (*c.frames)[0].vertexCount ();
  state.counters["leaves"] = static_cast<double> (aligned[0].leaves.size ());
  state.counters["residual_%diag"] = 100.0 * residual / (*c.frames)[0].boundingBoxDiagonal ();
  state.SetLabel (std::string (state.range (0) == 0 ? "mu from Step I" : "mu computed") + ", " +
                  std::to_string (state.range (1)) + " closest-point rounds, " + std::to_string (state.range (2)) +
                  " threads, " + std::to_string (state.range (3)) + " rigidity passes");
}
BENCHMARK (BM_GeodesicAlignerPerFrame)
    ->Args ({0, 16, 1, 0})
    ->Args ({0, 16, 2, 0})
    ->Args ({0, 16, 2, 1})
    ->Args ({0, 10, 2, 1})
    ->Args ({0, 0, 1, 0})
    ->Args ({0, 4, 2, 0})
    ->Args ({1, 16, 2, 0})
    ->Unit (benchmark::kMillisecond)
    ->UseRealTime ()
    ->Iterations (2);

}  // namespace

BENCHMARK_MAIN ();
