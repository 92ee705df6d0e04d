#include <pcl/kinematics/kinematics/kinematic_cone_estimator.h>

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/merge_error.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

namespace pcl {
namespace kinematics {

int
KinematicCone::clusteredSubSurfaces () const
{
  std::map<int, int> sizes;
  for (int c : cluster_of_annulus)
    ++sizes[c];
  int clustered = 0;
  for (const auto& entry : sizes)
    clustered += entry.second >= 2;
  return clustered;
}

namespace {

/** A run of annuli first .. last (inclusive) that share a cluster. */
struct AnnulusRange
{
  int first;
  int last;
};

/** The rigid motions of one cone's annuli between consecutive frames, and the averaged
  * merge-error of annulus k against the cluster of annuli s .. k - 1 (which is all that the
  * clustering ever asks, so it is memoised and the threshold sweep reuses it).
  */
class ConeMotion
{
public:
  ConeMotion (const MeshSequence& frames, const Cone& cone, RigidFitMethod method, double floor_per_vertex,
              int frame_step)
    : frames_ (frames), cone_ (cone), method_ (method), floor_per_vertex_ (floor_per_vertex), step_ (frame_step)
  {
    const int annuli = cone.annulusCount ();
    const int pairs = std::max (0, frames.size () - step_);
    moments_.assign (static_cast<std::size_t> (annuli), std::vector<PointPairMoments> (static_cast<std::size_t> (pairs)));
    self_.assign (static_cast<std::size_t> (annuli), std::vector<double> (static_cast<std::size_t> (pairs), 0.0));
    for (int k = 0; k < annuli; ++k)
      for (int p = 0; p < pairs; ++p)
      {
        const Vertices& from = frames[p].vertices ();
        const Vertices& to = frames[p + step_].vertices ();
        const std::vector<int>& annulus = cone.annuli[k];
        moments_[k][p] = pairMoments (from, to, annulus);
        RigidMotion own = fitRigidMotion (moments_[k][p]);
        if (method_ == RigidFitMethod::SumOfNorms)
          own = fitRigidMotionSumOfNorms (from, to, annulus, own);
        self_[k][p] = selfError (from, to, annulus, own);
      }
  }

  /** Eq. (12) of annulus k against the cluster first .. k - 1. */
  double
  averagedMerge (int first, int k)
  {
    return memoised (forward_, first, k, k, first, k);
  }

  /** Eq. (12) of annulus k - 1 against annulus k alone (the test read backwards). */
  double
  averagedMergeBackward (int k)
  {
    return memoised (backward_, k - 1, k, k - 1, k, k + 1);
  }

  int
  annulusCount () const { return cone_.annulusCount (); }

private:
  /** The averaged merge-error of annulus \a tested moved by the motion of annuli
    * cluster_first .. cluster_end - 1, memoised in \a memo under (key_a, key_b).
    */
  double
  memoised (std::map<std::pair<int, int>, double>& memo, int key_a, int key_b, int tested, int cluster_first,
            int cluster_end)
  {
    const auto key = std::make_pair (key_a, key_b);
    const auto found = memo.find (key);
    if (found != memo.end ())
      return found->second;
    const std::vector<int>& annulus = cone_.annuli[tested];
    const double floor = floor_per_vertex_ * static_cast<double> (annulus.size ());
    const int pairs = static_cast<int> (self_[tested].size ());
    std::vector<double> merge (static_cast<std::size_t> (pairs));
    std::vector<int> cluster_vertices;
    if (method_ == RigidFitMethod::SumOfNorms)
      for (int a = cluster_first; a < cluster_end; ++a)
        cluster_vertices.insert (cluster_vertices.end (), cone_.annuli[a].begin (), cone_.annuli[a].end ());
    for (int p = 0; p < pairs; ++p)
    {
      const Vertices& from = frames_[p].vertices ();
      const Vertices& to = frames_[p + step_].vertices ();
      PointPairMoments cluster;
      for (int a = cluster_first; a < cluster_end; ++a)
        cluster += moments_[a][p];
      RigidMotion motion = fitRigidMotion (cluster);
      if (method_ == RigidFitMethod::SumOfNorms)
        motion = fitRigidMotionSumOfNorms (from, to, cluster_vertices, motion);
      merge[p] = mergeError (castError (from, to, annulus, motion), self_[tested][p], floor);
    }
    const double average = averagedMergeError (merge);
    memo.emplace (key, average);
    return average;
  }

  const MeshSequence& frames_;
  const Cone& cone_;
  RigidFitMethod method_;
  double floor_per_vertex_;
  int step_;
  std::vector<std::vector<PointPairMoments>> moments_;
  std::vector<std::vector<double>> self_;
  std::map<std::pair<int, int>, double> forward_;
  std::map<std::pair<int, int>, double> backward_;
};

/** Section 6.1.2.3: from A^0 outward, merge A^k into the current cluster while its averaged
  * merge-error is below theta_r; otherwise A^k stays alone and clustering restarts at A^(k+1).
  * Fills merge_errors (NaN for the annuli that start a cluster).
  */
std::vector<AnnulusRange>
clusterAnnuli (ConeMotion& motion, double theta_r, bool symmetric_seed, std::vector<double>* merge_errors)
{
  const int count = motion.annulusCount ();
  if (merge_errors)
    merge_errors->assign (static_cast<std::size_t> (count), std::numeric_limits<double>::quiet_NaN ());
  std::vector<AnnulusRange> clusters;
  int first = 0;
  int k = 1;
  while (first < count)
  {
    if (k >= count)
    {
      clusters.push_back ({first, count - 1});
      break;
    }
    double merge = motion.averagedMerge (first, k);
    // A lone seed has no motion of its own to cast yet: the pair may also merge read backwards.
    if (symmetric_seed && k == first + 1 && first > 0)
      merge = std::min (merge, motion.averagedMergeBackward (k));
    if (merge_errors)
      (*merge_errors)[k] = merge;
    if (merge < theta_r)
    {
      ++k;
      continue;
    }
    clusters.push_back ({first, k - 1});
    clusters.push_back ({k, k});
    first = k + 1;
    k = first + 1;
  }
  return clusters;
}

int
countClustered (const std::vector<AnnulusRange>& clusters)
{
  int clustered = 0;
  for (const AnnulusRange& c : clusters)
    clustered += c.last > c.first;
  return clustered;
}

/** One-annulus clusters are non-rigid, merged with their contiguous one-annulus neighbours
  * into one area; the others are rigid. The leaf's cluster is rigid even when it holds A^0
  * alone: clustering assumes A^0 rigid (section 6.1.2.3).
  */
std::vector<ConeArea>
areasOf (const std::vector<AnnulusRange>& clusters, const Cone& cone, int& next_label)
{
  std::vector<ConeArea> areas;
  for (std::size_t c = 0; c < clusters.size (); ++c)
  {
    const bool non_rigid = c > 0 && clusters[c].first == clusters[c].last;
    const AreaKind kind = non_rigid ? AreaKind::NonRigid : AreaKind::Rigid;
    if (non_rigid && !areas.empty () && areas.back ().kind == AreaKind::NonRigid)
      areas.back ().last_annulus = clusters[c].last;
    else
    {
      ConeArea area;
      area.kind = kind;
      area.first_annulus = clusters[c].first;
      area.last_annulus = clusters[c].last;
      areas.push_back (area);
    }
  }
  for (ConeArea& area : areas)
  {
    area.label = next_label++;
    for (int k = area.first_annulus; k <= area.last_annulus; ++k)
      area.vertices.insert (area.vertices.end (), cone.annuli[k].begin (), cone.annuli[k].end ());
    std::sort (area.vertices.begin (), area.vertices.end ());
  }
  return areas;
}

void
validateInterval (const AlignedInterval& interval, int index)
{
  const std::string where = "interval " + std::to_string (index) + ": ";
  if (interval.frames.empty ())
    throw KinematicsException (where + "no frames");
  if (!interval.frames.sharesConnectivity ())
    throw KinematicsException (where + "the frames do not share one connectivity (Step II's output is expected)");
  if (interval.frames.size () != interval.interval.size ())
    throw KinematicsException (where + std::to_string (interval.frames.size ()) + " frames for an interval of " +
                               std::to_string (interval.interval.size ()));
  if (!interval.interval.contains (interval.reference_frame))
    throw KinematicsException (where + "reference frame " + std::to_string (interval.reference_frame) +
                                   " outside the interval",
                               {}, interval.reference_frame);
  const int vertices = interval.frames[0].vertexCount ();
  for (std::size_t l = 0; l < interval.leaves.size (); ++l)
    if (interval.leaves[l].reference_vertex < 0 || interval.leaves[l].reference_vertex >= vertices)
      throw KinematicsException (where + "leaf " + std::to_string (l) + " has vertex " +
                                     std::to_string (interval.leaves[l].reference_vertex) + " out of range",
                                 {}, interval.reference_frame);
}

/** The cones of one interval before clustering. */
struct IntervalWork
{
  const AlignedInterval* input = nullptr;
  std::vector<Cone> cones;
  std::vector<std::unique_ptr<ConeMotion>> motions;
};

}  // namespace

void
KinematicConeEstimator::setInputIntervals (const std::vector<AlignedInterval>& intervals)
{
  intervals_.clear ();
  for (const AlignedInterval& interval : intervals)
    intervals_.push_back (std::make_shared<const AlignedInterval> (interval));
}

void
KinematicConeEstimator::setMergeThresholdSweep (double lowest, double highest, double step)
{
  if (!(step > 0.0) || !(highest >= lowest) || !std::isfinite (lowest) || !std::isfinite (highest))
    throw KinematicsException ("merge threshold sweep: need lowest <= highest and a positive step");
  sweep_lowest_ = lowest;
  sweep_highest_ = highest;
  sweep_step_ = step;
}

void
KinematicConeEstimator::estimate (KinematicConeResult& result) const
{
  if (intervals_.empty ())
    throw KinematicsException ("kinematic cones: no input interval");
  if (!(width_fraction_ > 0.0) || width_fraction_ > 1.0)
    throw KinematicsException ("kinematic cones: the annulus width fraction must be in (0, 1]");
  if (!(noise_floor_ > 0.0) || !std::isfinite (noise_floor_))
    throw KinematicsException ("kinematic cones: the noise floor must be positive (it guards eq. 11 against 0 / 0)");
  if (frame_step_ < 1)
    throw KinematicsException ("kinematic cones: the frame step must be at least 1");
  if (!(merge_threshold_ > 0.0))
    throw KinematicsException ("kinematic cones: the merge threshold must be positive");

  // Cones and their rigid motions, per interval (section 6.1.1.1, eqs. 9-10).
  std::vector<IntervalWork> work (intervals_.size ());
  for (std::size_t i = 0; i < intervals_.size (); ++i)
  {
    if (!intervals_[i])
      throw KinematicsException ("kinematic cones: interval " + std::to_string (i) + " is null");
    const AlignedInterval& interval = *intervals_[i];
    validateInterval (interval, static_cast<int> (i));
    const TriangleMesh& reference = interval.frames[interval.reference_frame - interval.interval.begin];
    const double floor_per_vertex = noise_floor_ * reference.boundingBoxDiagonal ();
    GeodesicDistance geodesic (reference, geodesic_method_);
    Eigen::VectorXd distances;
    work[i].input = &interval;
    for (const Leaf& leaf : interval.leaves)
    {
      geodesic.compute (leaf.reference_vertex, distances);
      double largest = 0.0;
      for (Eigen::Index v = 0; v < distances.size (); ++v)
        if (std::isfinite (distances[v]))
          largest = std::max (largest, distances[v]);
      // A leaf alone in its component has no extent: one annulus of any width.
      const double width = largest > 0.0 ? width_fraction_ * largest : 1.0;
      work[i].cones.push_back (partitionCone (reference, distances, leaf.reference_vertex, width, min_piece_vertices_));
    }
    for (const Cone& cone : work[i].cones)
      work[i].motions.push_back (std::make_unique<ConeMotion> (
          interval.frames, cone, fit_method_, floor_per_vertex, std::min (frame_step_, std::max (1, interval.frames.size () - 1))));
    reportProgress (progress_, "cones", i + 1, intervals_.size ());
  }

  // theta_r: fixed, or the sweep's value with the most clustered sub-surfaces (Fig. 11).
  result = KinematicConeResult ();
  result.theta_r = merge_threshold_;
  result.automatic_theta_r = automatic_;
  if (automatic_)
  {
    int best = -1;
    const int steps = static_cast<int> (std::floor ((sweep_highest_ - sweep_lowest_) / sweep_step_ + 1e-9));
    for (int s = 0; s <= steps; ++s)
    {
      const double theta = sweep_lowest_ + s * sweep_step_;
      ThresholdScore score{theta, 0};
      for (IntervalWork& w : work)
        for (auto& motion : w.motions)
          score.clustered_sub_surfaces += countClustered (clusterAnnuli (*motion, theta, symmetric_seed_, nullptr));
      result.sweep.push_back (score);
      const bool better = score.clustered_sub_surfaces > best ||
                          (score.clustered_sub_surfaces == best &&
                           std::abs (theta - merge_threshold_) < std::abs (result.theta_r - merge_threshold_));
      if (better)
      {
        best = score.clustered_sub_surfaces;
        result.theta_r = theta;
      }
    }
  }

  // Kinematic cones and per-vertex labels (section 6.1.2.3).
  for (IntervalWork& w : work)
  {
    const AlignedInterval& interval = *w.input;
    const TriangleMesh& reference = interval.frames[interval.reference_frame - interval.interval.begin];
    IntervalCones out;
    out.interval = interval.interval;
    out.reference_frame = interval.reference_frame;
    out.labels.assign (static_cast<std::size_t> (reference.vertexCount ()), -1);
    std::vector<bool> label_is_non_rigid (static_cast<std::size_t> (reference.vertexCount ()), false);
    int next_label = 0;
    for (std::size_t c = 0; c < w.cones.size (); ++c)
    {
      KinematicCone cone;
      cone.leaf = static_cast<int> (c);
      cone.leaf_vertex = w.cones[c].leaf_vertex;
      cone.leaf_position = reference.vertex (cone.leaf_vertex);
      cone.cone = w.cones[c];
      const std::vector<AnnulusRange> clusters = clusterAnnuli (*w.motions[c], result.theta_r, symmetric_seed_, &cone.merge_errors);
      cone.cluster_of_annulus.assign (static_cast<std::size_t> (cone.cone.annulusCount ()), 0);
      for (std::size_t k = 0; k < clusters.size (); ++k)
        for (int a = clusters[k].first; a <= clusters[k].last; ++a)
          cone.cluster_of_annulus[a] = static_cast<int> (k);
      cone.areas = areasOf (clusters, cone.cone, next_label);
      for (const ConeArea& area : cone.areas)
      {
        const bool non_rigid = area.kind == AreaKind::NonRigid;
        for (int v : area.vertices)
          if (out.labels[v] < 0 || (non_rigid && !label_is_non_rigid[v]))
          {
            out.labels[v] = area.label;
            label_is_non_rigid[v] = non_rigid;
          }
      }
      out.cones.push_back (std::move (cone));
    }
    result.intervals.push_back (std::move (out));
  }
}

}  // namespace kinematics
}  // namespace pcl
