#include <pcl/kinematics/alignment/arap_deformation.h>
#include <pcl/kinematics/alignment/geodesic_aligner.h>
#include <pcl/kinematics/common/parallel.h>
#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/alignment/surface_projection.h>
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/geodesic_distance.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

namespace pcl {
namespace kinematics {

void
GeodesicAligner::setTrackingProminenceRatio (double ratio)
{
  if (!(ratio > 0.0 && ratio <= 1.0))
    throw KinematicsException ("GeodesicAligner: the tracking prominence ratio must lie in (0, 1]");
  tracking_ratio_ = ratio;
}

void
GeodesicAligner::setMaxBridgedFrames (int frames)
{
  if (frames < 0)
    throw KinematicsException ("GeodesicAligner: the longest bridge cannot be negative, not " +
                               std::to_string (frames) + " frames");
  max_bridged_ = frames;
}

void
GeodesicAligner::setArapIterations (int iterations)
{
  if (iterations < 1)
    throw KinematicsException ("GeodesicAligner: at least one ARAP iteration is needed");
  arap_iterations_ = iterations;
}

void
GeodesicAligner::setConstraintWeight (double weight)
{
  if (!(weight > 0.0) || !std::isfinite (weight))
    throw KinematicsException ("GeodesicAligner: the constraint weight must be positive and finite");
  constraint_weight_ = weight;
}

void
GeodesicAligner::setRefinementRounds (int rounds)
{
  if (rounds < 0)
    throw KinematicsException ("GeodesicAligner: the refinement rounds cannot be negative");
  refinement_rounds_ = rounds;
}

void
GeodesicAligner::setRefinementIterations (int iterations)
{
  if (iterations < 1)
    throw KinematicsException ("GeodesicAligner: a refinement round needs at least one iteration");
  refinement_iterations_ = iterations;
}

void
GeodesicAligner::setRefinementRelaxation (double factor)
{
  if (!(factor > 0.0 && factor < 2.0))
    throw KinematicsException ("GeodesicAligner: the refinement relaxation must lie in (0, 2), not " +
                               std::to_string (factor));
  relaxation_ = factor;
}

void
GeodesicAligner::setGuessWeight (double weight)
{
  if (!(weight >= 0.0) || !std::isfinite (weight))
    throw KinematicsException ("GeodesicAligner: the guess weight must be non-negative and finite");
  guess_weight_ = weight;
}

void
GeodesicAligner::setCoordinateCompression (double fraction)
{
  if (!(fraction >= 0.0) || !std::isfinite (fraction))
    throw KinematicsException ("GeodesicAligner: the coordinate compression must be non-negative and finite");
  compression_ = fraction;
}

void
GeodesicAligner::setRigidityPasses (int passes)
{
  if (passes < 0)
    throw KinematicsException ("GeodesicAligner: the rigidity passes cannot be negative");
  rigidity_passes_ = passes;
}

void
GeodesicAligner::setThreads (int threads)
{
  if (threads < 0)
    throw KinematicsException ("GeodesicAligner: the number of threads cannot be negative");
  threads_ = threads;
}

void
GeodesicAligner::setRejectionFactor (double factor)
{
  if (!(factor > 0.0))
    throw KinematicsException ("GeodesicAligner: the rejection factor must be positive");
  rejection_factor_ = factor;
}

// Eq. (4): x_geo(v) = (g(v, leaf_1), ..., g(v, leaf_L)).
GeodesicCoordinates
geodesicCoordinates (GeodesicDistance& geodesic, const std::vector<int>& leaves, double unreachable)
{
  const int n = geodesic.getInputMesh ().vertexCount ();
  GeodesicCoordinates coordinates (n, static_cast<Eigen::Index> (leaves.size ()));
  Eigen::VectorXd distances;
  for (std::size_t j = 0; j < leaves.size (); ++j)
  {
    geodesic.compute (leaves[j], distances);
    for (int v = 0; v < n; ++v)
      coordinates (v, static_cast<Eigen::Index> (j)) = std::isfinite (distances[v]) ? distances[v] : unreachable;
  }
  return coordinates;
}

namespace {

/** x -> c log (1 + x / c) per coordinate: a difference of d at distance x from a leaf counts
  * about d c / (c + x), so a vertex's near leaves weigh more than its far ones, whose paths
  * cross more joints and change as they bend. */
void
compressCoordinates (GeodesicCoordinates& x, double c)
{
  x = (c * (x.array () / c).log1p ()).matrix ();
}

/** Components with more than one vertex (unreferenced vertices are components of their own). */
int
surfacePieces (const TriangleMesh& mesh)
{
  const std::vector<int>& sizes = mesh.topology ().componentSizes ();
  return static_cast<int> (std::count_if (sizes.begin (), sizes.end (), [] (int s) { return s > 1; }));
}

std::string
frameName (int f)
{
  return "frame " + std::to_string (f);
}

/** The frame of \a interval nearest its middle (the earlier of two) that is not one of \a glitches:
  * the reference from which the interval's frames are all about as far in time. */
int
referenceFrame (const Interval& interval, const std::vector<int>& glitches)
{
  const int middle = interval.begin + (interval.size () - 1) / 2;
  const auto usable = [&] (int f) {
    return interval.contains (f) && std::find (glitches.begin (), glitches.end (), f) == glitches.end ();
  };
  for (int offset = 0; offset < interval.size (); ++offset)
    for (const int f : {middle - offset, middle + offset})
      if (usable (f))
        return f;
  return middle;  // every frame a glitch: cannot happen with Step I's glitches, which lie beside lasting runs
}

}  // namespace

void
GeodesicAligner::align (std::vector<AlignedInterval>& output)
{
  output.clear ();
  if (!sequence_ || sequence_->empty ())
    throw KinematicsException ("GeodesicAligner: no input sequence (or an empty one)");
  const MeshSequence& sequence = *sequence_;
  const int frame_count = sequence.size ();
  std::vector<Interval> intervals = intervals_;
  if (intervals.empty ())
    intervals.push_back ({0, frame_count - 1});
  for (const Interval& interval : intervals)
    if (interval.begin < 0 || interval.end >= frame_count || interval.end < interval.begin)
      throw KinematicsException ("GeodesicAligner: interval [" + std::to_string (interval.begin) + ", " +
                                 std::to_string (interval.end) + "] does not lie inside the " +
                                 std::to_string (frame_count) + " frames of the sequence");
  if (!mu_.empty () && static_cast<int> (mu_.size ()) != frame_count)
    throw KinematicsException ("GeodesicAligner: mu is given for " + std::to_string (mu_.size ()) +
                               " frames, the sequence has " + std::to_string (frame_count));
  for (int f = 0; f < frame_count; ++f)
  {
    if (sequence[f].empty ())
      throw KinematicsException ("GeodesicAligner: the frame has no vertex", sequence.source (f), f);
    if (!mu_.empty () && mu_[f].size () != sequence[f].vertexCount ())
      throw KinematicsException ("GeodesicAligner: mu has " + std::to_string (mu_[f].size ()) + " values for " +
                                     std::to_string (sequence[f].vertexCount ()) + " vertices",
                                 sequence.source (f), f);
  }

  // Per frame: its leaves, then one deformation per alignment.
  progress_total_ = 0;
  for (const Interval& interval : intervals)
    progress_total_ += static_cast<std::size_t> (2 + rigidityPassesOf (interval)) * static_cast<std::size_t> (interval.size ());
  std::size_t done = 0;

  // 5.1: leaves of every frame, strict ones (the leaf count) and the relaxed candidates that
  // may continue a track.
  leaf_counts_.assign (static_cast<std::size_t> (frame_count), 0);
  detected_.assign (static_cast<std::size_t> (frame_count), {});
  relaxed_.assign (static_cast<std::size_t> (frame_count), {});
  LeafDetector relaxed_detector = detector_;
  relaxed_detector.setMinimumProminence (detector_.getMinimumProminence () * tracking_ratio_);
  std::vector<bool> needed (static_cast<std::size_t> (frame_count), false);
  for (const Interval& interval : intervals)
    for (int f = interval.begin; f <= interval.end; ++f)
      needed[f] = true;
  std::vector<int> frames_needed;
  for (int f = 0; f < frame_count; ++f)
    if (needed[f])
      frames_needed.push_back (f);
  std::mutex progress_mutex;
  parallelFor (static_cast<int> (frames_needed.size ()), threads_, [&] (int i) {
    const int f = frames_needed[i];
    try
    {
      Eigen::VectorXd mu;
      if (mu_.empty ())
      {
        MuFunction mu_function = mu_function_;
        mu_function.setThreads (1);
        mu_function.setInputMesh (sequence[f]);
        mu_function.compute (mu);
      }
      const Eigen::VectorXd& frame_mu = mu_.empty () ? mu : mu_[f];
      relaxed_detector.detect (sequence[f], frame_mu, relaxed_[f]);
      // The strict leaves are the relaxed ones that pass the full prominence: the radius test
      // is the same for both.
      for (const LeafCandidate& candidate : relaxed_[f])
        if (candidate.prominence >= detector_.getMinimumProminence ())
          detected_[f].push_back (candidate);
      leaf_counts_[f] = static_cast<int> (detected_[f].size ());
    }
    catch (const KinematicsException& e)
    {
      throw e.withContext (sequence.source (f), f);
    }
    const std::lock_guard<std::mutex> lock (progress_mutex);
    reportProgress (progress_, "alignment", ++done, progress_total_);
  });

  output.resize (intervals.size ());
  for (std::size_t i = 0; i < intervals.size (); ++i)
    alignInterval (intervals[i], output[i], done);
}

void
GeodesicAligner::alignInterval (const Interval& interval, AlignedInterval& result, std::size_t& done)
{
  const MeshSequence& sequence = *sequence_;
  result = AlignedInterval ();
  result.interval = interval;
  result.input = sequence_;
  result.reference_frame = referenceFrame (interval, glitch_frames_);
  const int reference_offset = result.reference_frame - interval.begin;

  // Eq. (3) from the first frame: its strict leaves start the tracks, relaxed candidates
  // continue them.
  std::vector<const TriangleMesh*> frames;
  std::vector<std::vector<int>> candidates;
  std::vector<std::vector<Eigen::Vector3d>> normals;
  for (int f = interval.begin; f <= interval.end; ++f)
  {
    frames.push_back (&sequence[f]);
    std::vector<int> vertices;
    std::vector<Eigen::Vector3d> tip_normals;
    for (const LeafCandidate& c : f == interval.begin ? detected_[f] : relaxed_[f])
    {
      vertices.push_back (c.vertex);
      tip_normals.push_back (c.normal);
    }
    candidates.push_back (std::move (vertices));
    normals.push_back (std::move (tip_normals));
  }
  const std::vector<LeafTrack> tracks = trackLeaves (frames, candidates, normals, max_bridged_);
  for (const LeafTrack& track : tracks)
  {
    // "leaf at vertex V of frame F (x, y, z)": a track is named by where it starts.
    const auto describe = [&] {
      const Eigen::Vector3d p = sequence[interval.begin].vertex (track.vertices.front ());
      std::ostringstream text;
      text << "leaf at vertex " << track.vertices.front () << " of " << frameName (interval.begin) << " (" << p.x ()
           << ", " << p.y () << ", " << p.z () << ")";
      return text.str ();
    };
    if (track.lost_at >= 0)
    {
      result.warnings.push_back (describe () + " lost at " + frameName (interval.begin + track.lost_at) +
                                 " (no mutual nearest leaf with an agreeing normal, eq. 3, for more than " +
                                 std::to_string (max_bridged_) + " frames in a row); dropped from the interval");
      continue;
    }
    // A bridged vertex only follows the tip approximately: it cannot be the reference's leaf,
    // which the cones of Step III start from.
    if (std::find (track.bridged.begin (), track.bridged.end (), reference_offset) != track.bridged.end ())
    {
      result.warnings.push_back (describe () + " has no match by eq. (3) in the reference " +
                                 frameName (result.reference_frame) + "; dropped from the interval");
      continue;
    }
    if (!track.bridged.empty ())
      result.warnings.push_back (describe () + " bridged over " + std::to_string (track.bridged.size ()) +
                                 " frames (first: " + frameName (interval.begin + track.bridged.front ()) +
                                 ") where no leaf matched it by eq. (3)");
    Leaf leaf;
    leaf.reference_vertex = track.vertices[reference_offset];
    leaf.track = track.vertices;
    result.leaves.push_back (std::move (leaf));
  }
  int frames_with_more = 0;
  int first_with_more = -1;
  for (int f = interval.begin; f <= interval.end; ++f)
    if (leaf_counts_[f] > static_cast<int> (result.leaves.size ()))
    {
      if (frames_with_more++ == 0)
        first_with_more = f;
    }
  if (frames_with_more > 0)
    result.warnings.push_back (std::to_string (frames_with_more) + " frames (first: " + frameName (first_with_more) +
                               ") have more leaves than the " + std::to_string (result.leaves.size ()) +
                               " tracked through the interval");
  for (int f = interval.begin; f <= interval.end; ++f)
  {
    const int pieces = surfacePieces (sequence[f]);
    if (pieces > 1)
      result.warnings.push_back (frameName (f) + " is in " + std::to_string (pieces) +
                                 " pieces: geodesic coordinates do not cross between them");
  }
  if (result.leaves.size () < 2)
    result.warnings.push_back ("the interval has " + std::to_string (result.leaves.size ()) +
                               " leaves tracked through it (2 or more are needed for geodesic coordinates); "
                               "its frames are aligned by closest points alone");

  const TriangleMesh& reference = sequence[result.reference_frame];
  bool shared = true;
  for (int f = interval.begin; f <= interval.end && shared; ++f)
    shared = sequence[f].sharesConnectivityWith (reference);
  if (shared)
  {
    // Already time-coherent (the crane): nothing to deform.
    std::vector<TriangleMesh> meshes;
    for (int f = interval.begin; f <= interval.end; ++f)
      meshes.push_back (reference.withVertices (sequence[f].vertices ()));
    result.frames = MeshSequence (std::move (meshes));
    result.residuals.assign (static_cast<std::size_t> (interval.size ()), 0.0);
    result.deformed = false;
    done += static_cast<std::size_t> (1 + rigidityPassesOf (interval)) * static_cast<std::size_t> (interval.size ());
    reportProgress (progress_, "alignment", done, progress_total_);
    return;
  }
  // Beyond the paper: each pass softens the edges where the last one bent the surface, so that
  // the reference bends at its joints rather than all along its limbs.
  const std::vector<std::string> warnings = result.warnings;
  const std::vector<GeodesicCoordinates> coordinates
      = result.leaves.size () >= 2 ? intervalCoordinates (interval, result) : std::vector<GeodesicCoordinates> ();
  const int passes = rigidityPassesOf (interval);
  Eigen::VectorXd edge_scales;
  for (int pass = 0;; ++pass)
  {
    result.warnings = warnings;
    const bool final = pass == passes;
    const Eigen::VectorXd bend = deformInterval (interval, result, done, coordinates, edge_scales, final);
    if (final)
      break;
    edge_scales = softenedBendScales (bend);
  }
}

int
GeodesicAligner::rigidityPassesOf (const Interval& interval) const
{
  // Over a few frames the bends are the first alignment's noise rather than the body's.
  return interval.size () >= kRigidityPassMinimumFrames ? rigidity_passes_ : 0;
}

namespace {

/** Per reference vertex, how far its match's displacement from the guess, target[match[v]] -
  * guess[v], lies from the component-wise median displacement of its 1-ring: a limb that moves
  * fast moves as a whole, while a match that slid round a limb (whose cross-section lies at
  * almost the same distances from every leaf) disagrees with its neighbours. */
std::vector<double>
displacementDisagreement (const MeshTopology& topology, const TriangleMesh& target, const Eigen::VectorXi& match,
                          const Vertices& guess)
{
  const int n = static_cast<int> (guess.rows ());
  Vertices displacement (n, 3);
  for (int v = 0; v < n; ++v)
    displacement.row (v) = target.vertices ().row (match[v]) - guess.row (v);
  std::vector<double> disagreement (static_cast<std::size_t> (n));
  std::vector<double> ring;
  for (int v = 0; v < n; ++v)
  {
    Eigen::RowVector3d ring_median;
    for (int c = 0; c < 3; ++c)
    {
      ring.assign (1, displacement (v, c));
      for (int i = topology.neighborOffsets ()[v]; i < topology.neighborOffsets ()[v + 1]; ++i)
        ring.push_back (displacement (topology.neighbors ()[i], c));
      ring_median[c] = median (ring);
    }
    disagreement[v] = (displacement.row (v) - ring_median).norm ();
  }
  return disagreement;
}

/** Adds, per edge of \a topology, the squared angle between the ARAP rotations of its two
  * vertices: how much the surface bends across it in one frame. */
void
addSquaredBends (const MeshTopology& topology, const std::vector<Eigen::Matrix3d>& rotations, Eigen::VectorXd& sum)
{
  const Edges& edges = topology.edges ();
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
  {
    const Eigen::Matrix3d relative = rotations[edges (e, 0)].transpose () * rotations[edges (e, 1)];
    const double angle = std::acos (std::clamp (0.5 * (relative.trace () - 1.0), -1.0, 1.0));
    sum[e] += angle * angle;
  }
}

}  // namespace

Eigen::VectorXd
softenedBendScales (const Eigen::VectorXd& bend)
{
  const double typical = median (std::vector<double> (bend.data (), bend.data () + bend.size ()));
  Eigen::VectorXd scales = Eigen::VectorXd::Ones (bend.size ());
  for (Eigen::Index e = 0; e < bend.size (); ++e)
    if (bend[e] > typical && typical > 0.0)
      scales[e] = std::max (std::pow (typical / bend[e], 2), kSmallestBendScale);
  return scales;
}

std::vector<GeodesicCoordinates>
GeodesicAligner::intervalCoordinates (const Interval& interval, const AlignedInterval& result) const
{
  const MeshSequence& sequence = *sequence_;
  const int r = result.reference_frame - interval.begin;
  const TriangleMesh& reference = sequence[result.reference_frame];
  // A vertex no leaf reaches gets this coordinate: far from every reachable value.
  const double unreachable = 10.0 * std::sqrt (reference.area ());
  std::vector<GeodesicCoordinates> coordinates (static_cast<std::size_t> (interval.size ()));
  std::vector<double> leaf_sums (coordinates.size (), 0.0);
  parallelFor (interval.size (), threads_, [&] (int t) {
    std::vector<int> leaves;
    for (const Leaf& leaf : result.leaves)
      leaves.push_back (leaf.track[t]);
    GeodesicDistance geodesic;
    geodesic.setMethod (GeodesicMethod::FastMarching);
    geodesic.setInputMesh (sequence[interval.begin + t]);
    GeodesicCoordinates& x = coordinates[t];
    x = geodesicCoordinates (geodesic, leaves, unreachable);
    for (std::size_t a = 0; a < leaves.size (); ++a)
      for (std::size_t b = 0; b < leaves.size (); ++b)
        if (a != b && x (leaves[a], static_cast<Eigen::Index> (b)) < unreachable)
          leaf_sums[t] += x (leaves[a], static_cast<Eigen::Index> (b));
  });
  // Each frame is scaled so that its leaf-to-leaf distances sum to the reference's.
  const double compression = compression_ * reference.boundingBoxDiagonal ();
  for (std::size_t t = 0; t < coordinates.size (); ++t)
  {
    if (leaf_sums[t] > 0.0 && leaf_sums[r] > 0.0)
      coordinates[t] *= leaf_sums[r] / leaf_sums[t];
    if (compression > 0.0)
      compressCoordinates (coordinates[t], compression);
  }
  return coordinates;
}

Eigen::VectorXd
GeodesicAligner::deformInterval (const Interval& interval, AlignedInterval& result, std::size_t& done,
                                 const std::vector<GeodesicCoordinates>& coordinates,
                                 const Eigen::VectorXd& edge_scales, bool final)
{
  const MeshSequence& sequence = *sequence_;
  const int size = interval.size ();
  const int r = result.reference_frame - interval.begin;
  const TriangleMesh& reference = sequence[result.reference_frame];
  const auto reference_ptr = std::make_shared<const TriangleMesh> (reference);
  const int n = reference.vertexCount ();
  const bool geodesic_matching = !coordinates.empty ();
  // Geodesic coordinates locate a vertex only in a piece with two leaves or more; the others
  // follow closest points alone.
  const std::vector<int>& component_of = reference.topology ().componentOf ();
  std::vector<int> leaves_in_component (static_cast<std::size_t> (reference.topology ().componentCount ()), 0);
  for (const Leaf& leaf : result.leaves)
    ++leaves_in_component[component_of[leaf.reference_vertex]];
  std::vector<bool> matchable (static_cast<std::size_t> (n), false);
  int unmatchable = 0;
  for (int v = 0; v < n; ++v)
  {
    matchable[v] = geodesic_matching && leaves_in_component[component_of[v]] >= 2;
    unmatchable += matchable[v] ? 0 : 1;
  }
  if (geodesic_matching && unmatchable > 0)
    result.warnings.push_back (std::to_string (unmatchable) + " reference vertices lie in pieces with fewer than 2 "
                               "leaves: they are aligned by closest points alone");

  ArapDeformation arap;
  arap.setInputMesh (reference_ptr);
  std::vector<int> all (static_cast<std::size_t> (n));
  std::iota (all.begin (), all.end (), 0);
  arap.setConstraintVertices (all);
  arap.setConstraintWeight (constraint_weight_);
  arap.setIterations (arap_iterations_);
  arap.setEdgeWeightScales (edge_scales);
  arap.setEnergyTracking (false);
  arap.factorize ();

  double edge_sum = 0.0;
  for (Eigen::Index e = 0; e < reference.edgeLengths ().size (); ++e)
    edge_sum += reference.edgeLengths ()[e];
  const double mean_edge = reference.edgeLengths ().size () > 0 ? edge_sum / reference.edgeLengths ().size () : 0.0;

  std::vector<Vertices> positions (static_cast<std::size_t> (size));
  result.residuals.assign (static_cast<std::size_t> (size), 0.0);
  positions[r] = reference.vertices ();
  std::mutex progress_mutex;
  const auto frameDone = [&] {
    const std::lock_guard<std::mutex> lock (progress_mutex);
    reportProgress (progress_, "alignment", ++done, progress_total_);
  };
  frameDone ();

  // One chain of frames outward from the reference (step +1 or -1), each frame starting from
  // its neighbour's result. The two chains share only the factorisation (ArapDeformation
  // copies) and read-only inputs, so they run on two threads.
  std::atomic<int> heavy_rejection_frames{0};
  Eigen::VectorXd forward_bends = Eigen::VectorXd::Zero (reference.topology ().edges ().rows ());
  Eigen::VectorXd backward_bends = forward_bends;
  const auto runChain = [&] (int step) {
    Eigen::VectorXd& bends = step > 0 ? forward_bends : backward_bends;
    // Shares the factorisation; each deformation starts from the rotations of the one before
    // (the neighbouring frame's, or the last round's), which moved little.
    ArapDeformation chain_arap = arap;
    chain_arap.setWarmStart (true);
    SurfaceProjection projection;
    for (int t = r + step; t >= 0 && t < size; t += step)
    {
      // The guess: the neighbouring frame's result, moved on by its own motion from the frame
      // before it where that one is on this chain (3D video moves smoothly, so a fast limb's
      // guess does not lag a whole frame behind).
      Vertices guess = positions[t - step];
      const int before = t - 2 * step;
      if ((before - r) * step >= 0)  // between the reference and t
        guess += positions[t - step] - positions[before];
      const TriangleMesh& target = sequence[interval.begin + t];
      projection.setInputMesh (target);
      Vertices closest;
      Vertices targets;
      if (!geodesic_matching)
        projection.project (guess, targets);
      else
      {
        Eigen::VectorXi match;
        Eigen::VectorXd distance;
        matchNearGuess (coordinates[r], coordinates[t], target.vertices (), guess, guess_weight_, match,
                        distance);
        const std::vector<double> displacement = displacementDisagreement (reference.topology (), target, match, guess);
        const double distance_limit =
            rejection_factor_ * std::max (median (std::vector<double> (distance.data (), distance.data () + n)), mean_edge);
        const double displacement_limit = rejection_factor_ * std::max (median (displacement), mean_edge);
        targets.resize (n, 3);
        std::vector<int> rejected;
        for (int v = 0; v < n; ++v)
        {
          if (matchable[v] && distance[v] <= distance_limit && displacement[v] <= displacement_limit)
            targets.row (v) = target.vertices ().row (match[v]);
          else
            rejected.push_back (v);
        }
        // A rejected vertex is pulled to the target surface point closest to its guess.
        Vertices from (static_cast<Eigen::Index> (rejected.size ()), 3);
        for (std::size_t k = 0; k < rejected.size (); ++k)
          from.row (static_cast<Eigen::Index> (k)) = guess.row (rejected[k]);
        projection.project (from, closest);
        for (std::size_t k = 0; k < rejected.size (); ++k)
          targets.row (rejected[k]) = closest.row (static_cast<Eigen::Index> (k));
        if (static_cast<int> (rejected.size ()) > n / 2)
          ++heavy_rejection_frames;
      }
      Vertices deformed;
      chain_arap.setIterations (arap_iterations_);
      chain_arap.deform (targets, deformed, guess);
      chain_arap.setIterations (refinement_iterations_);
      // The rounds move the surface little: each projection starts from the last one's vertices.
      std::vector<int> hints (static_cast<std::size_t> (n), -1);
      for (int round = 0; round < refinement_rounds_; ++round)
      {
        projection.projectFrom (deformed, hints, closest);
        Vertices refined;
        chain_arap.deform (closest, refined, deformed);
        // Over-relaxation: the rounds converge linearly, each moving the surface about 0.9 times
        // as far as the one before, so a longer step gets further at the same cost. The last
        // round is not extrapolated: the result is an ARAP solution to its closest points.
        if (relaxation_ != 1.0 && round + 1 < refinement_rounds_)
          refined = deformed + relaxation_ * (refined - deformed);
        deformed = std::move (refined);
      }
      if (final)
        result.residuals[t] = projection.meanDistance (deformed);
      addSquaredBends (reference.topology (), chain_arap.getRotations (), bends);
      positions[t] = std::move (deformed);
      frameDone ();
    }
  };

  const bool parallel = threads_ != 1 && r > 0 && r + 1 < size;
  if (parallel)
  {
    std::exception_ptr failure;
    std::thread backward ([&] {
      try
      {
        runChain (-1);
      }
      catch (...)
      {
        failure = std::current_exception ();
      }
    });
    try
    {
      runChain (+1);
    }
    catch (...)
    {
      backward.join ();
      throw;
    }
    backward.join ();
    if (failure)
      std::rethrow_exception (failure);
  }
  else
  {
    runChain (+1);
    runChain (-1);
  }

  if (heavy_rejection_frames.load () > 0)
    result.warnings.push_back (std::to_string (heavy_rejection_frames.load ()) +
                               " frames had more than half of their geodesic matches rejected");
  if (final)
  {
    std::vector<TriangleMesh> meshes;
    meshes.reserve (static_cast<std::size_t> (size));
    for (int t = 0; t < size; ++t)
      meshes.push_back (reference.withVertices (std::move (positions[t])));
    result.frames = MeshSequence (std::move (meshes));
    result.deformed = true;
  }
  const Eigen::VectorXd squared = (forward_bends + backward_bends) / std::max (size - 1, 1);
  return squared.cwiseSqrt ();
}

}  // namespace kinematics
}  // namespace pcl
