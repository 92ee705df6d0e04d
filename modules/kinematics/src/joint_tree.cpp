#include "disjoint_sets.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/kinematics/joint_tree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace pcl {
namespace kinematics {

using detail::DisjointSets;

double
lengthVariation (const JointTracks& tracks, int a, int b)
{
  std::vector<double> lengths;
  for (const auto& frame : tracks)
    if (frame[a] && frame[b])
      lengths.push_back ((*frame[a] - *frame[b]).norm ());
  if (lengths.size () < 2)
    return std::numeric_limits<double>::infinity ();
  const double mean = std::accumulate (lengths.begin (), lengths.end (), 0.0) / lengths.size ();
  // Two passes: a rigid link's variation must come out as (nearly) zero, not as the rounding
  // error of E[l^2] - E[l]^2.
  double variance = 0.0;
  for (double length : lengths)
    variance += (length - mean) * (length - mean);
  return std::sqrt (variance / lengths.size ());
}

double
meanJointDistance (const JointTracks& tracks, int a, int b)
{
  double sum = 0.0;
  int count = 0;
  for (const auto& frame : tracks)
    if (frame[a] && frame[b])
    {
      sum += (*frame[a] - *frame[b]).norm ();
      ++count;
    }
  return count > 0 ? sum / count : std::numeric_limits<double>::infinity ();
}

std::vector<std::pair<int, int>>
coincidentJoints (const JointTracks& tracks, double radius)
{
  const int count = tracks.empty () ? 0 : static_cast<int> (tracks.front ().size ());
  std::vector<std::pair<double, std::pair<int, int>>> near;
  for (int a = 0; a < count; ++a)
    for (int b = a + 1; b < count; ++b)
      if (const double d = meanJointDistance (tracks, a, b); d < radius)
        near.push_back ({d, {a, b}});
  std::sort (near.begin (), near.end ());
  std::vector<bool> paired (static_cast<std::size_t> (count), false);
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [distance, pair] : near)
    if (!paired[pair.first] && !paired[pair.second])
    {
      paired[pair.first] = paired[pair.second] = true;
      pairs.push_back (pair);
    }
  return pairs;
}

namespace {

/** The distance between joints \a a and \a b in the two frames, one measuring each, nearest in
  * time (of those tied, the earliest); infinite when either is never measured. */
double
distanceAcrossTime (const JointTracks& tracks, int a, int b)
{
  const int frames = static_cast<int> (tracks.size ());
  double best = std::numeric_limits<double>::infinity ();
  int nearest_gap = frames;
  for (int fa = 0; fa < frames; ++fa)
    if (tracks[fa][a])
      for (int fb = 0; fb < frames; ++fb)
        if (tracks[fb][b] && std::abs (fa - fb) < nearest_gap)
        {
          nearest_gap = std::abs (fa - fb);
          best = (*tracks[fa][a] - *tracks[fb][b]).norm ();
        }
  return best;
}

}  // namespace

void
bridgeJointGroups (const JointTracks& tracks, const std::vector<bool>& is_tip, std::vector<std::pair<int, int>>& bones)
{
  const int count = static_cast<int> (is_tip.size ());
  while (true)
  {
    DisjointSets groups (count);
    for (const auto& [a, b] : bones)
      if (!is_tip[a] && !is_tip[b])
        groups.unite (a, b);
    // Pairs measured together first (false < true), then the nearest.
    std::pair<bool, double> best{true, std::numeric_limits<double>::infinity ()};
    std::pair<int, int> bridge{-1, -1};
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b)
        if (!is_tip[a] && !is_tip[b] && groups.find (a) != groups.find (b))
        {
          const double together = meanJointDistance (tracks, a, b);
          const std::pair<bool, double> d = std::isfinite (together) ? std::pair{false, together}
                                                                      : std::pair{true, distanceAcrossTime (tracks, a, b)};
          if (d < best)
          {
            best = d;
            bridge = {a, b};
          }
        }
    if (bridge.first < 0)
      return;
    bones.push_back (bridge);
  }
}

std::vector<int>
spanningTreeByLengthVariation (int joint_count, const std::vector<std::pair<int, int>>& candidates,
                               const JointTracks& tracks, int root, const std::vector<bool>& is_tip)
{
  if (!is_tip.empty () && static_cast<int> (is_tip.size ()) != joint_count)
    throw KinematicsException ("spanningTreeByLengthVariation: " + std::to_string (is_tip.size ()) + " tip flags for "
                               + std::to_string (joint_count) + " joints");
  if (root < 0 || root >= joint_count)
    throw KinematicsException ("root joint " + std::to_string (root) + " is out of range for " +
                               std::to_string (joint_count) + " joints");
  for (const auto& frame : tracks)
    if (static_cast<int> (frame.size ()) != joint_count)
      throw KinematicsException ("joint tracks have " + std::to_string (frame.size ()) + " joints per frame, expected " +
                                 std::to_string (joint_count));
  struct Weighted
  {
    double weight;
    int a, b;
  };
  std::vector<Weighted> edges;
  for (const auto& [a, b] : candidates)
  {
    if (a < 0 || b < 0 || a >= joint_count || b >= joint_count || a == b)
      throw KinematicsException ("candidate bone " + std::to_string (a) + "-" + std::to_string (b) + " is invalid");
    edges.push_back ({lengthVariation (tracks, a, b), a, b});
  }
  // Kruskal; ties broken by the joint indices so that the tree does not depend on input order.
  const auto tip = [&is_tip] (int j) { return !is_tip.empty () && is_tip[j]; };
  const auto phase = [&tip] (const Weighted& e) { return tip (e.a) || tip (e.b) ? (tip (e.a) && tip (e.b) ? 2 : 1) : 0; };
  std::sort (edges.begin (), edges.end (), [&phase] (const Weighted& x, const Weighted& y) {
    return std::make_tuple (phase (x), x.weight, x.a, x.b) < std::make_tuple (phase (y), y.weight, y.a, y.b);
  });
  DisjointSets sets (joint_count);
  std::vector<std::vector<int>> adjacent (joint_count);
  const auto link = [&] (const Weighted& edge) {
    if (sets.unite (edge.a, edge.b))
    {
      adjacent[edge.a].push_back (edge.b);
      adjacent[edge.b].push_back (edge.a);
    }
  };
  // The bones between joints that are not tips first.
  const auto tips_begin = std::find_if (edges.begin (), edges.end (), [&] (const Weighted& e) { return phase (e) > 0; });
  std::for_each (edges.begin (), tips_begin, link);
  // Then each tip takes one bone: its steadiest, or, nearer the tip than that one's joint, its
  // steadiest to a joint that ends the tree of joints so far (a limb's last joint, which only
  // its tip continues). A joint that is not a tip is where two rigid parts meet; left as an end
  // of the tree, it would show a wrist with the hand hanging from the elbow beyond it. Nearer,
  // so that a leaf bone that a contact gave (a hand to the other wrist) is not taken instead.
  const auto tips_end = std::find_if (tips_begin, edges.end (), [&] (const Weighted& e) { return phase (e) > 1; });
  const auto tipOf = [&] (const Weighted& e) { return tip (e.a) ? e.a : e.b; };
  const auto jointOf = [&] (const Weighted& e) { return tip (e.a) ? e.b : e.a; };
  std::vector<bool> ends_limb (joint_count, false);
  for (int j = 0; j < joint_count; ++j)
    ends_limb[j] = !tip (j) && adjacent[j].size () <= 1;
  std::vector<const Weighted*> steadiest (joint_count, nullptr), taken (joint_count, nullptr);
  for (auto edge = tips_begin; edge != tips_end; ++edge)
  {
    const int t = tipOf (*edge);
    if (!steadiest[t])
      steadiest[t] = taken[t] = &*edge;
    else if (taken[t] == steadiest[t] && !ends_limb[jointOf (*taken[t])] && ends_limb[jointOf (*edge)] &&
             meanJointDistance (tracks, t, jointOf (*edge)) < meanJointDistance (tracks, t, jointOf (*taken[t])))
      taken[t] = &*edge;
  }
  for (auto edge = tips_begin; edge != tips_end; ++edge)
    if (taken[tipOf (*edge)] == &*edge)
      link (*edge);
  // Last, whatever still joins two parts (a tip with tip candidates only).
  std::for_each (tips_end, edges.end (), link);
  // Orient the tree away from the root.
  std::vector<int> parent (joint_count, -2);
  parent[root] = -1;
  std::vector<int> stack{root};
  while (!stack.empty ())
  {
    const int j = stack.back ();
    stack.pop_back ();
    for (int k : adjacent[j])
      if (parent[k] == -2)
      {
        parent[k] = j;
        stack.push_back (k);
      }
  }
  for (int j = 0; j < joint_count; ++j)
    if (parent[j] == -2)
      throw KinematicsException ("joint " + std::to_string (j) + " is not connected to the root by any candidate bone");
  return parent;
}

namespace {

/** The angle at \a j between its bones to \a a and \a b, in degrees, in every frame where all
  * three are known. */
std::vector<double>
boneAngles (const JointTracks& tracks, int j, int a, int b)
{
  std::vector<double> angles;
  for (const auto& frame : tracks)
    if (frame[j] && frame[a] && frame[b])
    {
      const Eigen::Vector3d u = *frame[a] - *frame[j];
      const Eigen::Vector3d v = *frame[b] - *frame[j];
      angles.push_back (std::atan2 (u.cross (v).norm (), u.dot (v)) * 180.0 / M_PI);
    }
  return angles;
}

/** The running median of \a values over \a window samples (fewer at the ends). */
std::vector<double>
runningMedian (const std::vector<double>& values, int window)
{
  const int n = static_cast<int> (values.size ()), half = window / 2;
  std::vector<double> smoothed (values.size ());
  for (int i = 0; i < n; ++i)
    smoothed[i] = median (std::vector<double> (values.begin () + std::max (0, i - half),
                                               values.begin () + std::min (n, i + half + 1)));
  return smoothed;
}

/** boneAngleRange () of the angles themselves. */
double
trimmedRange (const std::vector<double>& angles, double trim)
{
  if (angles.size () < 2)
    return std::numeric_limits<double>::infinity ();
  return percentile (angles, 1.0 - trim) - percentile (angles, trim);
}

/** meanBoneAngle () of the angles themselves. */
double
mean (const std::vector<double>& angles)
{
  if (angles.empty ())
    return std::numeric_limits<double>::quiet_NaN ();
  return std::accumulate (angles.begin (), angles.end (), 0.0) / static_cast<double> (angles.size ());
}

void
checkTrim (double trim)
{
  if (!(trim >= 0.0 && trim < 0.5))
    throw KinematicsException ("bone angle range: the trimmed fraction must be in [0, 0.5), got " + std::to_string (trim));
}

}  // namespace

double
boneAngleRange (const JointTracks& tracks, int j, int a, int b, double trim)
{
  checkTrim (trim);
  return trimmedRange (boneAngles (tracks, j, a, b), trim);
}

double
meanBoneAngle (const JointTracks& tracks, int j, int a, int b)
{
  return mean (boneAngles (tracks, j, a, b));
}

int
removeStraightJoints (const JointTracks& tracks, const std::vector<int>& limb, const std::vector<bool>& is_tip,
                      std::vector<int>& parent, double min_range, double trim, double min_mean_angle, int median_frames)
{
  if (median_frames < 1)
    throw KinematicsException ("removeStraightJoints: the running median needs at least 1 frame, got " +
                               std::to_string (median_frames));
  const int count = static_cast<int> (parent.size ());
  if (static_cast<int> (limb.size ()) != count || static_cast<int> (is_tip.size ()) != count)
    throw KinematicsException ("removeStraightJoints: " + std::to_string (count) + " joints, but "
                               + std::to_string (limb.size ()) + " limb numbers and " + std::to_string (is_tip.size ())
                               + " tip flags");
  checkTrim (trim);
  int removed = 0;
  while (true)
  {
    std::vector<std::vector<int>> neighbours (static_cast<std::size_t> (count));
    for (int j = 0; j < count; ++j)
      if (parent[j] >= 0)
      {
        neighbours[j].push_back (parent[j]);
        neighbours[parent[j]].push_back (j);
      }
    int straightest = -1;
    double smallest = min_range;
    for (int j = 0; j < count; ++j)
    {
      if (is_tip[j] || parent[j] < 0 || neighbours[j].size () != 2)
        continue;
      const int a = neighbours[j][0], b = neighbours[j][1];
      // A neighbour off every limb is on the trunk: a cut between a limb's first joint and the
      // trunk (mid-thigh, between knee and hip) is as much inside one segment.
      const auto sameSegment = [&] (int k) { return limb[k] == limb[j] || limb[k] < 0; };
      const bool in_one_limb = limb[j] >= 0 && sameSegment (a) && sameSegment (b);
      // Elsewhere (a limb that Step II lost the leaf of, a joint where two cones meet) only one
      // whose bones stay in line: where a chain turns a corner (a hip off the pelvis, an arm's
      // base off an octopus' body) a joint that hardly bends is still where the parts meet.
      const std::vector<double> angles = boneAngles (tracks, j, a, b);
      if (!in_one_limb && !(mean (angles) >= min_mean_angle))
        continue;
      const double range = trimmedRange (runningMedian (angles, median_frames), trim);
      if (range < smallest)
      {
        smallest = range;
        straightest = j;
      }
    }
    if (straightest < 0)
      return removed;
    for (int& p : parent)
      if (p == straightest)
        p = parent[straightest];
    parent[straightest] = -2;
    ++removed;
  }
}

std::vector<std::pair<int, int>>
uniteShortBones (JointTracks& tracks, const std::vector<bool>& is_tip, std::vector<int>& parent, double min_length)
{
  const int count = static_cast<int> (parent.size ());
  if (static_cast<int> (is_tip.size ()) != count)
    throw KinematicsException ("uniteShortBones: " + std::to_string (count) + " joints, but " + std::to_string (is_tip.size ())
                               + " tip flags");
  std::vector<std::pair<int, int>> united;
  while (true)
  {
    int shortest = -1;
    double smallest = min_length;
    for (int j = 0; j < count; ++j)
      if (parent[j] >= 0 && !is_tip[j] && !is_tip[parent[j]])
        if (const double length = meanJointDistance (tracks, j, parent[j]); length < smallest)
        {
          smallest = length;
          shortest = j;
        }
    if (shortest < 0)
      return united;
    const int kept = parent[shortest];
    for (auto& frame : tracks)
      if (frame[shortest])
        frame[kept] = frame[kept] ? Eigen::Vector3d (0.5 * (*frame[kept] + *frame[shortest])) : *frame[shortest];
    for (int& p : parent)
      if (p == shortest)
        p = kept;
    parent[shortest] = -2;
    united.emplace_back (shortest, kept);
  }
}

}  // namespace kinematics
}  // namespace pcl
