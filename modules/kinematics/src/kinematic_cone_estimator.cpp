#include <pcl/kinematics/kinematics/kinematic_cone_estimator.h>

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/annulus_clustering.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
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

void
validateInterval (const AlignedInterval& interval, int index)
{
  const std::string where = "interval " + std::to_string (index) + ": ";
  if (interval.frames.empty ())
    throw KinematicsException (where + "no frames");
  if (!interval.frames.sharesConnectivity ())
    throw KinematicsException (
        where + "the frames do not share one connectivity (Step II's output is expected)");
  if (interval.frames.size () != interval.interval.size ())
    throw KinematicsException (where + std::to_string (interval.frames.size ())
                               + " frames for an interval of "
                               + std::to_string (interval.interval.size ()));
  if (!interval.interval.contains (interval.reference_frame))
    throw KinematicsException (where + "reference frame "
                                   + std::to_string (interval.reference_frame)
                                   + " outside the interval",
                               {}, interval.reference_frame);
  const int vertices = interval.frames[0].vertexCount ();
  for (std::size_t l = 0; l < interval.leaves.size (); ++l)
    if (interval.leaves[l].reference_vertex < 0 || interval.leaves[l].reference_vertex >= vertices)
      throw KinematicsException (where + "leaf " + std::to_string (l) + " has vertex "
                                     + std::to_string (interval.leaves[l].reference_vertex)
                                     + " out of range",
                                 {}, interval.reference_frame);
}

/** The cones of one interval before clustering. */
struct IntervalWork
{
  const AlignedInterval* input = nullptr;
  /** A deque: AnnulusMotion keeps references to its cone while mapped cones are appended. */
  std::deque<Cone> cones;
  std::vector<std::unique_ptr<AnnulusMotion>> motions;
  /** Per cone: the leaf index (-1 for a cone mapped from a contiguous interval). */
  std::vector<int> leaf_of;
  /** Per cone: the id shared by matched cones across intervals. */
  std::vector<int> track;
  /** Per cone: rejected as erroneous (eq. 7). */
  std::vector<bool> rejected;
};

/** Section 6.1.1.2: mutual nearest leaves at the boundary frames, the last frame of \a a and
  * the first of \a b. Unlike section 5.1's tracking, normals are not compared: the theta
  * test judges the pairs, and an erroneous leaf (on the side of a limb) has a normal unlike
  * the tip's.
  * Returns (cone in a, cone in b).
  */
std::vector<std::pair<int, int>>
matchLeaves (const IntervalWork& a, const IntervalWork& b)
{
  const TriangleMesh& end = a.input->frames[a.input->frames.size () - 1];
  const TriangleMesh& begin = b.input->frames[0];
  auto nearest = [] (const TriangleMesh& from_mesh, int from_vertex, const TriangleMesh& to_mesh,
                     const IntervalWork& to) {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity ();
    for (std::size_t c = 0; c < to.cones.size (); ++c)
    {
      if (to.rejected[c])
        continue;
      const int v = to.cones[c].leaf_vertex;
      const double d = (from_mesh.vertex (from_vertex) - to_mesh.vertex (v)).norm ();
      if (d < best_distance)
      {
        best_distance = d;
        best = static_cast<int> (c);
      }
    }
    return best;
  };
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t c = 0; c < a.cones.size (); ++c)
  {
    if (a.rejected[c])
      continue;
    const int m = nearest (end, a.cones[c].leaf_vertex, begin, b);
    if (m >= 0 && nearest (begin, b.cones[m].leaf_vertex, end, a) == static_cast<int> (c))
      pairs.emplace_back (static_cast<int> (c), m);
  }
  return pairs;
}

/** Section 6.1.1.4, eq. (8): the cone \a cone of interval \a from carried onto interval \a to
  * across their boundary frames. Each vertex of the target boundary frame takes the annulus of
  * its nearest source vertex among those with agreeing normals (eq. 8's epsilon), when that
  * vertex is in the cone. \a forward: from is before to.
  */
Cone
mapCone (const Cone& cone, const AlignedInterval& from, const AlignedInterval& to, bool forward)
{
  const TriangleMesh& source = forward ? from.frames[from.frames.size () - 1] : from.frames[0];
  const TriangleMesh& target = forward ? to.frames[0] : to.frames[to.frames.size () - 1];
  const std::vector<int> annulus_of = cone.annulusOfVertices (source.vertexCount ());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d hi = -lo;
  for (const std::vector<int>& annulus : cone.annuli)
    for (int v : annulus)
    {
      lo = lo.cwiseMin (source.vertex (v));
      hi = hi.cwiseMax (source.vertex (v));
    }
  // Only target vertices near the cone can map into it.
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant (cone.width);
  lo -= margin;
  hi += margin;
  Cone mapped;
  mapped.width = cone.width;
  mapped.ends_at_branch = cone.ends_at_branch;
  mapped.annuli.resize (cone.annuli.size ());
  double leaf_distance = std::numeric_limits<double>::infinity ();
  const Eigen::Vector3d leaf = source.vertex (cone.leaf_vertex);
  for (int v = 0; v < target.vertexCount (); ++v)
  {
    const Eigen::Vector3d p = target.vertex (v);
    if ((p.array () < lo.array ()).any () || (p.array () > hi.array ()).any ())
      continue;
    // Eq. (8): epsilon (v, U), the nearest source vertex, normals agreeing.
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity ();
    for (int u = 0; u < source.vertexCount (); ++u)
    {
      const double d = (source.vertices ().row (u) - target.vertices ().row (v)).squaredNorm ();
      if (d < best_distance
          && source.vertexNormals ().row (u).dot (target.vertexNormals ().row (v)) > 0.0)
      {
        best_distance = d;
        best = u;
      }
    }
    if (best >= 0 && annulus_of[best] >= 0)
      mapped.annuli[annulus_of[best]].push_back (v);
    if ((p - leaf).norm () < leaf_distance)
    {
      leaf_distance = (p - leaf).norm ();
      mapped.leaf_vertex = v;
    }
  }
  while (!mapped.annuli.empty () && mapped.annuli.back ().empty ())
    mapped.annuli.pop_back ();
  return mapped;
}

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
    throw KinematicsException (
        "kinematic cones: the noise floor must be positive (it guards eq. 11 against 0 / 0)");
  if (frame_step_ < 1)
    throw KinematicsException ("kinematic cones: the frame step must be at least 1");
  if (!(leaf_match_distance_ > 0.0))
    throw KinematicsException ("kinematic cones: the leaf match distance must be positive");
  if (!(minimum_annulus_ratio_ >= 0.0 && minimum_annulus_ratio_ <= 1.0))
    throw KinematicsException ("kinematic cones: the minimum annulus ratio must be in [0, 1]");
  if (!(merge_threshold_ > 0.0))
    throw KinematicsException ("kinematic cones: the merge threshold must be positive");

  // Cones per interval and leaf (section 6.1.1.1).
  std::vector<IntervalWork> work (intervals_.size ());
  for (std::size_t i = 0; i < intervals_.size (); ++i)
  {
    if (!intervals_[i])
      throw KinematicsException ("kinematic cones: interval " + std::to_string (i) + " is null");
    const AlignedInterval& interval = *intervals_[i];
    validateInterval (interval, static_cast<int> (i));
    const TriangleMesh& reference = interval.referenceMesh ();
    GeodesicDistance geodesic (reference, geodesic_method_);
    Eigen::VectorXd distances;
    work[i].input = &interval;
    for (std::size_t l = 0; l < interval.leaves.size (); ++l)
    {
      const int leaf_vertex = interval.leaves[l].reference_vertex;
      geodesic.compute (leaf_vertex, distances);
      double largest = 0.0;
      for (Eigen::Index v = 0; v < distances.size (); ++v)
        if (std::isfinite (distances[v]))
          largest = std::max (largest, distances[v]);
      // A leaf alone in its component has no extent: one annulus of any width.
      const double width = largest > 0.0 ? width_fraction_ * largest : 1.0;
      work[i].cones.push_back (
          partitionCone (reference, distances, leaf_vertex, width, min_piece_vertices_));
      work[i].leaf_of.push_back (static_cast<int> (l));
      work[i].rejected.push_back (false);
      work[i].track.push_back (-1);
    }
  }

  // Across intervals (sections 6.1.1.2-6.1.1.4): match leaves at the boundary frames, reject
  // erroneous cones (eq. 7), and carry every cone into the intervals where it is missing (eq. 8).
  int tracks = 0;
  for (IntervalWork& w : work)
    for (int& t : w.track)
      t = tracks++;
  if (integrate_ && work.size () > 1)
  {
    auto present = [] (const IntervalWork& w, int track) {
      for (std::size_t c = 0; c < w.cones.size (); ++c)
        if (w.track[c] == track && !w.rejected[c])
          return static_cast<int> (c);
      return -1;
    };
    // Section 6.1.1.4: the cones of interval from whose track interval to lacks are mapped
    // there (eq. 8).
    auto mapMissing = [&] (std::size_t from, std::size_t to, bool forward) {
      std::vector<int> live;
      for (std::size_t c = 0; c < work[from].cones.size (); ++c)
        if (!work[from].rejected[c])
          live.push_back (work[from].track[c]);
      for (int track : live)
      {
        if (present (work[to], track) >= 0)
          continue;
        Cone mapped = mapCone (work[from].cones[present (work[from], track)], *work[from].input,
                               *work[to].input, forward);
        if (mapped.annuli.empty () || mapped.leaf_vertex < 0)
          continue;
        work[to].cones.push_back (std::move (mapped));
        work[to].leaf_of.push_back (-1);
        work[to].rejected.push_back (false);
        work[to].track.push_back (track);
      }
    };
    auto renameTrack = [&] (int from, int to) {
      for (IntervalWork& w : work)
        for (int& t : w.track)
          if (t == from)
            t = to;
    };
    // Forwards: match interval i (its own cones and those mapped into it) with i + 1, reject
    // erroneous cones, then map what i + 1 lacks; so a cone lost for several intervals is
    // carried through them and matched again where its leaf reappears.
    for (std::size_t i = 0; i + 1 < work.size (); ++i)
    {
      const double theta
          = leaf_match_distance_ * work[i].input->referenceMesh ().boundingBoxDiagonal ();
      const TriangleMesh& end = work[i].input->frames[work[i].input->frames.size () - 1];
      const TriangleMesh& begin = work[i + 1].input->frames[0];
      for (const auto& [a, b] : matchLeaves (work[i], work[i + 1]))
      {
        // Eq. (7): a matched pair whose leaves are farther apart than theta is not reliable.
        const double gap = (end.vertex (work[i].cones[a].leaf_vertex)
                            - begin.vertex (work[i + 1].cones[b].leaf_vertex))
                               .norm ();
        if (gap > theta)
        {
          // The erroneous cone has fewer annuli (a bone runs along the long axis, Fig. 9); on a
          // tie, a mapped cone before one with a leaf of its own, then the one of shorter
          // geodesic extent (standing in for the paper's mu range).
          const Cone& ca = work[i].cones[a];
          const Cone& cb = work[i + 1].cones[b];
          const bool mapped_a = work[i].leaf_of[a] < 0, mapped_b = work[i + 1].leaf_of[b] < 0;
          bool reject_a = ca.width * ca.annulusCount () < cb.width * cb.annulusCount ();
          if (ca.annulusCount () != cb.annulusCount ())
            reject_a = ca.annulusCount () < cb.annulusCount ();
          else if (mapped_a != mapped_b)
            reject_a = mapped_a;
          (reject_a ? work[i].rejected[a] : work[i + 1].rejected[b]) = true;
          // The survivor stands for the extremity the rejected cone was matched to elsewhere.
          renameTrack (reject_a ? work[i + 1].track[b] : work[i].track[a],
                       reject_a ? work[i].track[a] : work[i + 1].track[b]);
          continue;
        }
        // Matched: the later cone joins the earlier one's track. One that a contact cut short
        // is rejected, so that mapMissing carries the whole cone in its place.
        renameTrack (work[i + 1].track[b], work[i].track[a]);
        const int annuli_a = work[i].cones[a].annulusCount ();
        const int annuli_b = work[i + 1].cones[b].annulusCount ();
        if (std::min (annuli_a, annuli_b) < minimum_annulus_ratio_ * std::max (annuli_a, annuli_b))
          (annuli_a < annuli_b ? work[i].rejected[a] : work[i + 1].rejected[b]) = true;
      }
      mapMissing (i, i + 1, true);
    }
    // Backwards: cones whose leaf first appears in a later interval reach the earlier ones.
    for (std::size_t i = work.size () - 1; i > 0; --i)
      mapMissing (i, i - 1, false);
  }

  // Rigid motions of the annuli (eqs. 9-10).
  for (IntervalWork& w : work)
  {
    const AlignedInterval& interval = *w.input;
    const double floor_per_vertex = noise_floor_ * interval.referenceMesh ().boundingBoxDiagonal ();
    const std::vector<std::pair<int, int>> pairs = motionFramePairs (
        interval.frames.size (), frame_step_,
        compare_with_reference_ ? interval.reference_frame - interval.interval.begin : -1);
    for (const Cone& cone : w.cones)
      w.motions.push_back (std::make_unique<AnnulusMotion> (interval.frames, cone, fit_method_,
                                                         floor_per_vertex, pairs));
  }
  reportProgress (progress_, "cones", 1, 2);

  // theta_r: fixed, or the sweep's value with the most clustered sub-surfaces (Fig. 11).
  result = KinematicConeResult ();
  result.theta_r = merge_threshold_;
  result.automatic_theta_r = automatic_;
  if (automatic_)
  {
    int best = -1;
    const int steps
        = static_cast<int> (std::floor ((sweep_highest_ - sweep_lowest_) / sweep_step_ + 1e-9));
    for (int s = 0; s <= steps; ++s)
    {
      const double theta = sweep_lowest_ + s * sweep_step_;
      ThresholdScore score{theta, 0};
      for (IntervalWork& w : work)
        for (std::size_t c = 0; c < w.motions.size (); ++c)
          if (!w.rejected[c])
            score.clustered_sub_surfaces
                += countClustered (clusterAnnuli (*w.motions[c], theta, symmetric_seed_, nullptr));
      result.sweep.push_back (score);
      const bool better = score.clustered_sub_surfaces > best
                          || (score.clustered_sub_surfaces == best
                              && std::abs (theta - merge_threshold_)
                                     < std::abs (result.theta_r - merge_threshold_));
      if (better)
      {
        best = score.clustered_sub_surfaces;
        result.theta_r = theta;
      }
    }
  }

  // Clustering (section 6.1.2.3), then the non-rigid labels of annulus k shared by all the
  // matched cones of a track (section 6.1.3, Fig. 12; sharedNonRigidFlags).
  std::vector<std::vector<KinematicCone>> cones (work.size ());
  std::map<int, std::vector<std::vector<bool>>> flags_of_track;
  for (std::size_t i = 0; i < work.size (); ++i)
  {
    const TriangleMesh& reference = work[i].input->referenceMesh ();
    for (std::size_t c = 0; c < work[i].cones.size (); ++c)
    {
      if (work[i].rejected[c])
        continue;
      KinematicCone cone;
      cone.leaf = work[i].leaf_of[c];
      cone.mapped = cone.leaf < 0;
      cone.track = work[i].track[c];
      cone.leaf_vertex = work[i].cones[c].leaf_vertex;
      cone.leaf_position = reference.vertex (cone.leaf_vertex);
      cone.cone = work[i].cones[c];
      const std::vector<AnnulusRange> clusters =
          clusterAnnuli (*work[i].motions[c], result.theta_r, symmetric_seed_, &cone.merge_errors);
      cone.cluster_of_annulus.assign (static_cast<std::size_t> (cone.cone.annulusCount ()), 0);
      for (std::size_t k = 0; k < clusters.size (); ++k)
        for (int a = clusters[k].first; a <= clusters[k].last; ++a)
          cone.cluster_of_annulus[a] = static_cast<int> (k);
      const std::vector<bool> flags = nonRigidFlags (clusters, cone.cone.annulusCount ());
      flags_of_track[cone.track].push_back (flags);
      cones[i].push_back (std::move (cone));
    }
  }
  std::map<int, std::vector<bool>> shared_flags;
  for (const auto& [track, flags] : flags_of_track)
    shared_flags[track] = sharedNonRigidFlags (flags);
  for (std::size_t i = 0; i < work.size (); ++i)
  {
    const AlignedInterval& interval = *work[i].input;
    const TriangleMesh& reference = interval.referenceMesh ();
    IntervalCones out;
    out.interval = interval.interval;
    out.reference_frame = interval.reference_frame;
    for (std::size_t c = 0; c < work[i].cones.size (); ++c)
      if (work[i].rejected[c] && work[i].leaf_of[c] >= 0)
        out.rejected_leaves.push_back (work[i].leaf_of[c]);
    out.labels.assign (static_cast<std::size_t> (reference.vertexCount ()), -1);
    std::vector<bool> label_is_non_rigid (static_cast<std::size_t> (reference.vertexCount ()),
                                          false);
    int next_label = 0;
    for (KinematicCone& cone : cones[i])
    {
      std::vector<bool> flags = shared_flags[cone.track];
      flags.resize (static_cast<std::size_t> (cone.cone.annulusCount ()), false);
      cone.areas = areasFromFlags (flags, cone.cone, next_label);
      for (const ConeArea& area : cone.areas)
        labelArea (area.vertices, area.label, area.kind == AreaKind::NonRigid, out.labels, label_is_non_rigid);
      out.cones.push_back (std::move (cone));
    }
    result.intervals.push_back (std::move (out));
  }
  reportProgress (progress_, "cones", 2, 2);
}

}  // namespace kinematics
}  // namespace pcl
