// Step III.i (kinematic cones) speed. Target (issue 5): <= 0.05 s per frame at ~10,000
// vertices. The per-frame figure is the time of one interval divided by its frame count.
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/kinematics/annulus_partition.h>
#include <pcl/kinematics/kinematics/kinematic_cone_estimator.h>
#include <pcl/kinematics/kinematics/kinematic_estimator.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <benchmark/benchmark.h>

#include <numeric>

using namespace pcl::kinematics;

namespace {

constexpr int kFrames = 24;

/** A 24-frame human interval of about 10,000 vertices with one connectivity (what Step II
  * hands over), leaves at the surface vertices nearest the tip joints of the middle frame.
  */
const AlignedInterval::ConstPtr&
interval10k ()
{
  static const AlignedInterval::ConstPtr interval = [] {
    synthetic::ArticulatedBodyGenerator generator;
    generator.setPreset ("human");
    generator.setFrameCount (kFrames);
    generator.setSeed (11);
    generator.setFixedConnectivity (true);
    generator.setResolution (112);
    synthetic::SyntheticSequence sequence;
    generator.generate (sequence);
    auto out = std::make_shared<AlignedInterval> ();
    out->interval = Interval{0, kFrames - 1};
    out->reference_frame = kFrames / 2;
    out->frames = sequence.frames;
    const Skeleton& gt = sequence.ground_truth;
    const TriangleMesh& reference = out->frames[out->reference_frame];
    for (int j = 0; j < gt.jointCount (); ++j)
      if (gt.joints[j].parent >= 0 && gt.children (j).empty ())
      {
        Eigen::Index nearest = 0;
        (reference.vertices ().rowwise () - gt.positions[out->reference_frame][j]->transpose ())
            .rowwise ()
            .squaredNorm ()
            .minCoeff (&nearest);
        Leaf leaf;
        leaf.reference_vertex = static_cast<int> (nearest);
        leaf.track.assign (kFrames, leaf.reference_vertex);
        out->leaves.push_back (leaf);
      }
    return AlignedInterval::ConstPtr (out);
  }();
  return interval;
}

/** Arg 0: the paper's settings; 1: kinematic_estimate's (recommendedConeSettings ()); 2: paper
  * settings with theta_r = auto; 3: paper settings, Ceres sum of norms.
  */
void
BM_KinematicCones (benchmark::State& state)
{
  const int variant = static_cast<int> (state.range (0));
  KinematicConeEstimator estimator = variant == 1 ? recommendedConeSettings () : KinematicConeEstimator ();
  estimator.setInputInterval (interval10k ());
  if (variant == 2)
    estimator.setAutoMergeThreshold (true);
  if (variant == 3)
    estimator.setRigidFitMethod (RigidFitMethod::SumOfNorms);
  KinematicConeResult result;
  for (auto _ : state)
  {
    estimator.estimate (result);
    benchmark::DoNotOptimize (result.intervals.data ());
  }
  state.counters["vertices"] = interval10k ()->frames[0].vertexCount ();
  state.counters["leaves"] = static_cast<double> (interval10k ()->leaves.size ());
  state.counters["s_per_frame"]
      = benchmark::Counter (static_cast<double> (state.iterations ()) * kFrames,
                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK (BM_KinematicCones)->Arg (0)->Arg (1)->Arg (2)->Unit (benchmark::kMillisecond);
BENCHMARK (BM_KinematicCones)->Arg (3)->Iterations (1)->Unit (benchmark::kSecond);

/** The cone partition of one leaf alone (geodesic distances included). */
void
BM_ConePartition (benchmark::State& state)
{
  const AlignedInterval& interval = *interval10k ();
  const TriangleMesh& reference = interval.frames[interval.reference_frame];
  GeodesicDistance geodesic (reference, GeodesicMethod::FastMarching);
  Eigen::VectorXd distances;
  for (auto _ : state)
  {
    geodesic.compute (interval.leaves[0].reference_vertex, distances);
    const Cone cone = partitionCone (reference, distances, interval.leaves[0].reference_vertex,
                                     distances.maxCoeff () / 25.0, 3);
    benchmark::DoNotOptimize (cone.annuli.data ());
  }
}
BENCHMARK (BM_ConePartition)->Unit (benchmark::kMillisecond);

/** One rigid fit of an annulus-sized set (range(0) vertices): Kabsch (0) or Ceres (1). */
void
BM_RigidFit (benchmark::State& state)
{
  const AlignedInterval& interval = *interval10k ();
  const Vertices& from = interval.frames[0].vertices ();
  const Vertices& to = interval.frames[1].vertices ();
  std::vector<int> indices (static_cast<std::size_t> (state.range (0)));
  std::iota (indices.begin (), indices.end (), 0);
  const RigidFitMethod method
      = state.range (1) ? RigidFitMethod::SumOfNorms : RigidFitMethod::LeastSquares;
  for (auto _ : state)
  {
    const RigidMotion motion = fitRigidMotion (from, to, indices, method);
    benchmark::DoNotOptimize (motion.translation.data ());
  }
}
BENCHMARK (BM_RigidFit)->Args ({400, 0})->Args ({400, 1})->Unit (benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN ();
