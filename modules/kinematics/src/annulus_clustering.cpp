#include <pcl/kinematics/kinematics/annulus_clustering.h>

#include <pcl/kinematics/kinematics/merge_error.h>

#include <algorithm>
#include <limits>

namespace pcl {
namespace kinematics {

std::vector<std::pair<int, int>>
motionFramePairs (int frame_count, int frame_step, int reference)
{
  std::vector<std::pair<int, int>> pairs;
  if (reference >= 0)
  {
    for (int f = 0; f < frame_count; ++f)
      if (f != reference)
        pairs.emplace_back (reference, f);
    return pairs;
  }
  const int step = std::min (frame_step, std::max (1, frame_count - 1));
  for (int f = 0; f + step < frame_count; ++f)
    pairs.emplace_back (f, f + step);
  return pairs;
}

AnnulusMotion::AnnulusMotion (const MeshSequence& frames, const Cone& cone, RigidFitMethod method,
                              double floor_per_vertex, std::vector<std::pair<int, int>> frame_pairs)
    : frames_ (frames), cone_ (cone), method_ (method), floor_per_vertex_ (floor_per_vertex),
      pairs_ (std::move (frame_pairs))
{
  const int annuli = cone.annulusCount ();
  const int pairs = static_cast<int> (pairs_.size ());
  moments_.assign (static_cast<std::size_t> (annuli),
                   std::vector<PointPairMoments> (static_cast<std::size_t> (pairs)));
  self_.assign (static_cast<std::size_t> (annuli),
                std::vector<double> (static_cast<std::size_t> (pairs), 0.0));
  for (int k = 0; k < annuli; ++k)
    for (int p = 0; p < pairs; ++p)
    {
      const Vertices& from = frames[pairs_[p].first].vertices ();
      const Vertices& to = frames[pairs_[p].second].vertices ();
      const std::vector<int>& annulus = cone.annuli[k];
      moments_[k][p] = pairMoments (from, to, annulus);
      RigidMotion own = fitRigidMotion (moments_[k][p]);
      if (method_ == RigidFitMethod::SumOfNorms)
        own = fitRigidMotionSumOfNorms (from, to, annulus, own);
      self_[k][p] = selfError (from, to, annulus, own);
    }
}

double
AnnulusMotion::averagedMerge (int first, int k)
{
  return memoised (forward_, first, k, k, first, k);
}

double
AnnulusMotion::averagedMergeBackward (int k)
{
  return memoised (backward_, k - 1, k, k - 1, k, k + 1);
}

/** The averaged merge-error of annulus \a tested moved by the motion of annuli
  * cluster_first .. cluster_end - 1, memoised in \a memo under (key_a, key_b).
  */
double
AnnulusMotion::memoised (std::map<std::pair<int, int>, double>& memo, int key_a, int key_b,
                         int tested, int cluster_first, int cluster_end)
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
      cluster_vertices.insert (cluster_vertices.end (), cone_.annuli[a].begin (),
                               cone_.annuli[a].end ());
  for (int p = 0; p < pairs; ++p)
  {
    const Vertices& from = frames_[pairs_[p].first].vertices ();
    const Vertices& to = frames_[pairs_[p].second].vertices ();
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

std::vector<AnnulusRange>
clusterAnnuli (AnnulusMotion& motion, double theta_r, bool symmetric_seed,
               std::vector<double>* merge_errors)
{
  const int count = motion.annulusCount ();
  if (merge_errors)
    merge_errors->assign (static_cast<std::size_t> (count),
                          std::numeric_limits<double>::quiet_NaN ());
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

std::vector<bool>
nonRigidFlags (const std::vector<AnnulusRange>& clusters, int annuli)
{
  std::vector<bool> flags (static_cast<std::size_t> (annuli), false);
  for (std::size_t c = 1; c < clusters.size (); ++c)
    if (clusters[c].first == clusters[c].last)
      flags[clusters[c].first] = true;
  return flags;
}

void
labelArea (const std::vector<int>& vertices, int label, bool non_rigid, std::vector<int>& labels,
           std::vector<bool>& labelled_non_rigid)
{
  for (int v : vertices)
    if (labels[v] < 0 || (non_rigid && !labelled_non_rigid[v]))
    {
      labels[v] = label;
      labelled_non_rigid[v] = non_rigid;
    }
}

std::vector<bool>
sharedNonRigidFlags (const std::vector<std::vector<bool>>& cone_flags)
{
  std::size_t annuli = 0;
  for (const std::vector<bool>& flags : cone_flags)
    annuli = std::max (annuli, flags.size ());
  std::vector<bool> shared (annuli, false);
  for (std::size_t k = 0; k < annuli; ++k)
  {
    int voters = 0, non_rigid = 0;
    for (const std::vector<bool>& flags : cone_flags)
      if (k < flags.size ())
      {
        ++voters;
        non_rigid += flags[k] ? 1 : 0;
      }
    shared[k] = non_rigid > 0 && 2 * non_rigid >= voters;
  }
  return shared;
}

std::vector<ConeArea>
areasFromFlags (const std::vector<bool>& flags, const Cone& cone, int& next_label)
{
  std::vector<ConeArea> areas;
  for (int k = 0; k < cone.annulusCount (); ++k)
  {
    const AreaKind kind = flags[k] ? AreaKind::NonRigid : AreaKind::Rigid;
    if (!areas.empty () && areas.back ().kind == kind)
      areas.back ().last_annulus = k;
    else
    {
      ConeArea area;
      area.kind = kind;
      area.first_annulus = k;
      area.last_annulus = k;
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

}  // namespace kinematics
}  // namespace pcl
