#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/parallel.h>
#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/topology/histogram_correlation.h>
#include <pcl/kinematics/topology/topology_segmenter.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <utility>

namespace pcl {
namespace kinematics {
namespace {

/** Two spikes closer than this are one topology change seen over two frame pairs. */
constexpr int kSuppressionRadius = 2;

/** Frames begin..end-1 of one topology, and (for a glitch) the topology beside them. */
struct SignatureRun
{
  int begin = 0;
  int end = 0;
  TopologySignature beside;
};

/** The signature of more frames than any other; none where two are tied for most. */
std::optional<TopologySignature>
mostFrequentSignature (const std::vector<TopologySignature>& signatures)
{
  std::vector<std::pair<TopologySignature, int>> counts;
  for (const TopologySignature& signature : signatures)
  {
    const auto seen = std::find_if (counts.begin (), counts.end (), [&] (const auto& c) { return c.first == signature; });
    if (seen == counts.end ())
      counts.emplace_back (signature, 1);
    else
      ++seen->second;
  }
  std::sort (counts.begin (), counts.end (), [] (const auto& a, const auto& b) { return a.second > b.second; });
  if (counts.empty () || (counts.size () > 1 && counts[0].second == counts[1].second))
    return std::nullopt;
  return counts[0].first;
}

/** The glitches of TopologySegmenter's class comment: each stretch of runs of at most
  * \a max_frames frames read as the lasting topology beside it (between two, split where the
  * fewest frames disagree), and the runs of the stretch that it does not match. */
std::vector<SignatureRun>
glitchRuns (const std::vector<TopologySignature>& signatures, int max_frames)
{
  std::vector<SignatureRun> runs;
  for (int f = 0; f < static_cast<int> (signatures.size ()); ++f)
    if (runs.empty () || !(signatures[f] == signatures[runs.back ().begin]))
      runs.push_back ({f, f + 1, {}});
    else
      runs.back ().end = f + 1;
  const int count = static_cast<int> (runs.size ());
  const auto lasting = [&] (int r) { return runs[r].end - runs[r].begin > max_frames; };
  const auto topologyOf = [&] (int r) { return signatures[runs[r].begin]; };
  const auto framesUnlike = [&] (int first, int last, const TopologySignature& read) {
    int frames = 0;
    for (int r = first; r <= last; ++r)
      if (!(topologyOf (r) == read))
        frames += runs[r].end - runs[r].begin;
    return frames;
  };
  std::vector<SignatureRun> glitches;
  const auto readAs = [&] (int first, int last, const TopologySignature& read) {
    for (int r = first; r <= last; ++r)
      if (!(topologyOf (r) == read))
        glitches.push_back ({runs[r].begin, runs[r].end, read});
  };
  int lasting_runs = 0;
  for (int r = 0; r < count; ++r)
    lasting_runs += lasting (r) ? 1 : 0;
  if (lasting_runs == 0)
  {
    // Which frames are the glitches is then a matter of majority; with a tie (a sphere, then a
    // torus) nothing tells a glitch from a change, and every change cuts, as in the paper.
    if (const std::optional<TopologySignature> most = mostFrequentSignature (signatures))
      readAs (0, count - 1, *most);
    return glitches;
  }
  for (int first = 0; first < count;)
  {
    if (lasting (first))
    {
      ++first;
      continue;
    }
    int last = first;  // the stretch of short runs first..last
    while (last + 1 < count && !lasting (last + 1))
      ++last;
    if (first == 0)
      readAs (first, last, topologyOf (last + 1));
    else if (last + 1 == count)
      readAs (first, last, topologyOf (first - 1));
    else
    {
      const TopologySignature before = topologyOf (first - 1), after = topologyOf (last + 1);
      int split = first, fewest = framesUnlike (first, last, after);
      for (int s = first + 1; s <= last + 1; ++s)
        if (const int unlike = framesUnlike (first, s - 1, before) + framesUnlike (s, last, after); unlike < fewest)
        {
          fewest = unlike;
          split = s;
        }
      readAs (first, split - 1, before);
      readAs (split, last, after);
    }
    first = last + 1;
  }
  return glitches;
}

/** The frames whose signature differs from the previous frame's, each frame of \a glitches
  * read as the topology beside it. */
std::vector<int>
signatureCuts (std::vector<TopologySignature> signatures, const std::vector<SignatureRun>& glitches)
{
  for (const SignatureRun& run : glitches)
    std::fill (signatures.begin () + run.begin, signatures.begin () + run.end, run.beside);
  std::vector<int> cuts;
  for (std::size_t f = 1; f < signatures.size (); ++f)
    if (!(signatures[f] == signatures[f - 1]))
      cuts.push_back (static_cast<int> (f));
  return cuts;
}

TopologySignature
signatureOf (const TriangleMesh& mesh, double minimum_area_share)
{
  const MeshTopology& topology = mesh.topology ();
  std::vector<double> area (topology.componentCount (), 0.0);
  for (int v = 0; v < mesh.vertexCount (); ++v)
    area[topology.componentOf ()[v]] += mesh.vertexAreas ()[v];
  TopologySignature signature;
  for (int c = 0; c < topology.componentCount (); ++c)
    if (area[c] >= minimum_area_share * mesh.area ())
    {
      ++signature.components;
      signature.genus += topology.componentGenus ()[c];
    }
  return signature;
}

}  // namespace

void
TopologySegmenter::validateSettings () const
{
  if (!sequence_ || sequence_->empty ())
    throw KinematicsException ("topology segmentation of an empty sequence");
  if (bins_ < 2)
    throw KinematicsException ("the mu histogram needs at least 2 bins, got " + std::to_string (bins_));
  if (minimum_drop_ < 0.0 || drop_ratio_ < 1.0 || baseline_window_ < 1 ||
      minimum_component_area_ < 0.0 || minimum_component_area_ > 1.0 || maximum_glitch_frames_ < 0)
    throw KinematicsException ("invalid cut rule: minimum drop must be >= 0, drop ratio >= 1, "
                               "baseline window >= 1, minimum component area in [0, 1] and maximum "
                               "glitch frames >= 0");
  for (int f = 0; f < sequence_->size (); ++f)
    if ((*sequence_)[f].empty () || (*sequence_)[f].faceCount () == 0)
      throw KinematicsException ("the mesh has no vertices or no faces", sequence_->source (f), f);
}

void
TopologySegmenter::computeFrameHistograms ()
{
  const int frame_count = sequence_->size ();
  mu_.assign (frame_count, Eigen::VectorXd ());
  histograms_.assign (frame_count, Eigen::VectorXd ());

  // Sampled mu is cheap per frame: spread frames over the threads. Exact mu is expensive per
  // frame: spread each frame's sources over the threads instead.
  const int threads = resolveThreadCount (threads_);
  const bool per_frame = mu_function_.getMethod () == MuMethod::Sampled;
  std::mutex progress_mutex;
  int frames_done = 0;
  parallelFor (frame_count, per_frame ? threads : 1, [&] (int f) {
    MuFunction mu_function = mu_function_;
    mu_function.setThreads (per_frame ? 1 : threads);
    const TriangleMesh& mesh = (*sequence_)[f];
    try
    {
      mu_function.setInputMesh (mesh);
      mu_function.compute (mu_[f]);
      const Eigen::VectorXd weights = mu_function.getWeighting () == MuWeighting::Area
                                          ? mesh.vertexAreas ()
                                          : Eigen::VectorXd::Ones (mesh.vertexCount ());
      histograms_[f] = muHistogram (normalizeMu (mesh, mu_[f]), weights, bins_);
    }
    catch (const KinematicsException& e)
    {
      throw e.withContext (sequence_->source (f), f);
    }
    const std::lock_guard<std::mutex> lock (progress_mutex);
    reportProgress (progress_, "topology", ++frames_done, frame_count);
  });
}

std::vector<int>
TopologySegmenter::findMuCuts () const
{
  const int pairs = static_cast<int> (correlations_.size ());
  std::vector<double> drop (pairs);
  for (int t = 0; t < pairs; ++t)
    drop[t] = 1.0 - correlations_[t];

  std::vector<char> candidate (pairs, 0);
  for (int t = 0; t < pairs; ++t)
  {
    std::vector<double> neighbourhood;
    for (int s = std::max (0, t - baseline_window_); s <= std::min (pairs - 1, t + baseline_window_); ++s)
      if (s != t)
        neighbourhood.push_back (drop[s]);
    candidate[t] = drop[t] > minimum_drop_ && drop[t] > drop_ratio_ * median (neighbourhood);
  }
  std::vector<int> cuts;
  for (int t = 0; t < pairs; ++t)
  {
    if (!candidate[t])
      continue;
    bool strongest = true;
    for (int s = std::max (0, t - kSuppressionRadius); s <= std::min (pairs - 1, t + kSuppressionRadius); ++s)
      if (s != t && candidate[s] && (drop[s] > drop[t] || (drop[s] == drop[t] && s < t)))
        strongest = false;
    if (strongest)
      cuts.push_back (t + 1);  // the new interval starts at the later frame of the pair
  }
  return cuts;
}

void
TopologySegmenter::segment (std::vector<Interval>& intervals)
{
  validateSettings ();
  computeFrameHistograms ();
  correlations_.resize (sequence_->size () - 1);
  for (int t = 0; t + 1 < sequence_->size (); ++t)
    correlations_[t] = histogramCorrelation (histograms_[t], histograms_[t + 1]);
  signatures_.clear ();
  for (const TriangleMesh& frame : sequence_->frames ())
    signatures_.push_back (signatureOf (frame, minimum_component_area_));

  const std::vector<SignatureRun> glitches =
      use_signature_ ? glitchRuns (signatures_, maximum_glitch_frames_) : std::vector<SignatureRun> ();
  glitch_frames_.clear ();
  for (const SignatureRun& run : glitches)
    for (int f = run.begin; f < run.end; ++f)
      glitch_frames_.push_back (f);

  // The signature is exact where it fires; a mu spike within two frames of it, or of a glitch,
  // is the same event seen through mu, and is not cut again.
  std::vector<int> cuts = use_signature_ ? signatureCuts (signatures_, glitches) : std::vector<int> ();
  std::vector<int> events (cuts);
  events.insert (events.end (), glitch_frames_.begin (), glitch_frames_.end ());
  // Two frames with the same triangles are one surface in two poses: whatever mu does between
  // them (a large pose change between a rig's test poses), their topology is the same.
  const MeshSequence& sequence = *sequence_;
  for (int mu_cut : findMuCuts ())
  {
    const bool same_event = std::any_of (events.begin (), events.end (), [&] (int event) {
      return std::abs (event - mu_cut) <= kSuppressionRadius;
    });
    if (!same_event && !sequence[mu_cut].sharesConnectivityWith (sequence[mu_cut - 1]))
      cuts.push_back (mu_cut);
  }
  std::sort (cuts.begin (), cuts.end ());
  intervals_.clear ();
  int begin = 0;
  for (int cut : cuts)
  {
    intervals_.push_back ({begin, cut - 1});
    begin = cut;
  }
  intervals_.push_back ({begin, sequence_->size () - 1});
  intervals = intervals_;
}

std::vector<int>
TopologySegmenter::getCutFrames () const
{
  std::vector<int> cuts;
  for (std::size_t i = 1; i < intervals_.size (); ++i)
    cuts.push_back (intervals_[i].begin);
  return cuts;
}

}  // namespace kinematics
}  // namespace pcl
