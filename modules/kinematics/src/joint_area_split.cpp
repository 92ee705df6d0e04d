#include <pcl/kinematics/kinematics/joint_area_split.h>

#include "area_adjacency.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/kinematics/joint_pivot.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace {

using Motions = std::vector<RigidMotion>;

/** The residual of the least-squares pivot of two parts (fitJointPivot with every direction
  * solved, so that the residual is the least one point can leave). */
double
leastPivotResidual (const Motions& a, const Motions& b)
{
  const std::vector<Motions> parts{a, b};
  return pivotResidual (parts, fitJointPivot (parts, Eigen::Vector3d::Zero (), 0.0));
}

/** Distance in the reference from each of \a vertices to the nearest of \a to. */
std::vector<double>
distancesTo (const TriangleMesh& reference, const std::vector<int>& vertices, const std::vector<int>& to)
{
  std::vector<double> distances (vertices.size (), std::numeric_limits<double>::infinity ());
  for (std::size_t i = 0; i < vertices.size (); ++i)
    for (int w : to)
      distances[i] = std::min (distances[i], (reference.vertex (vertices[i]) - reference.vertex (w)).squaredNorm ());
  for (double& d : distances)
    d = std::sqrt (d);
  return distances;
}

/** Where each of \a vertices lies between the two sides: t = d_first / (d_first + d_second), its
  * distances in the reference to the nearest vertex of either side (0 at the first). */
std::vector<double>
placesBetween (const TriangleMesh& reference, const std::vector<int>& vertices, const std::vector<int>& first,
               const std::vector<int>& second)
{
  const std::vector<double> to_first = distancesTo (reference, vertices, first);
  const std::vector<double> to_second = distancesTo (reference, vertices, second);
  std::vector<double> places (vertices.size ());
  for (std::size_t i = 0; i < vertices.size (); ++i)
  {
    const double sum = to_first[i] + to_second[i];
    places[i] = sum > 0.0 ? to_first[i] / sum : 0.5;
  }
  return places;
}

/** \a vertices in \a count bands by their \a places (placesBetween ()): band k holds
  * k / count <= t < (k + 1) / count, the last also t = 1. */
std::vector<std::vector<int>>
bandsOf (const std::vector<int>& vertices, const std::vector<double>& places, int count)
{
  std::vector<std::vector<int>> bands (static_cast<std::size_t> (count));
  for (std::size_t i = 0; i < vertices.size (); ++i)
    bands[static_cast<std::size_t> (std::min (count - 1, static_cast<int> (places[i] * count)))].push_back (vertices[i]);
  return bands;
}

/** A non-rigid area and the two rigid neighbours one pivot serves worst. */
struct Candidate
{
  std::size_t area = 0;
  std::size_t first = 0, second = 0;  // indices into the areas
  double residual = -1.0;
};

/** Whether \a chain (the first side, the rigid bands in order, the second side) is a chain of
  * bones: each link shares a pivot with the next far better than the two sides share one
  * (\a residual), and turns against it. */
bool
isAChainOfBones (const std::vector<Motions>& chain, double residual, const JointAreaSplitSettings& settings)
{
  const double limit = settings.max_residual_ratio * residual;
  for (std::size_t k = 0; k + 1 < chain.size (); ++k)
    if (leastPivotResidual (chain[k], chain[k + 1]) > limit || relativeTurn (chain[k], chain[k + 1]) < settings.min_bend)
      return false;
  return true;
}

/** Whether a split of an area's \a vertices at \a places into \a joints joints (bandsOf ()) bends
  * inside one of its rigid bands: the two halves of that band, each large enough to fix a
  * motion, turn against each other by the minimum bend. */
bool
aRigidBandBends (const AlignedInterval& interval, const std::vector<int>& vertices, const std::vector<double>& places,
                 int joints, const JointAreaSplitSettings& settings)
{
  const int count = 2 * joints - 1;
  const std::vector<std::vector<int>> halves = bandsOf (vertices, places, 2 * count);
  const auto min_vertices = static_cast<std::size_t> (settings.min_vertices);
  for (int k = 1; k < count; k += 2)
  {
    const std::vector<int>& lower = halves[2 * k];
    const std::vector<int>& upper = halves[2 * k + 1];
    if (lower.size () >= min_vertices && upper.size () >= min_vertices
        && relativeTurn (areaMotions (interval, lower), areaMotions (interval, upper)) >= settings.min_bend)
      return true;
  }
  return false;
}

/** The 2 \a joints - 1 bands (bandsOf ()) of an area's \a vertices at \a places between two
  * sides moving by \a first_motions and \a second_motions, when they make \a joints joints:
  * every rigid band (the odd ones) large enough to fix a motion, every non-rigid band (the
  * even ones) non-empty, and the rigid bands a chain of bones between the sides. Empty
  * otherwise. */
std::vector<std::vector<int>>
splitIntoJoints (const AlignedInterval& interval, const std::vector<int>& vertices, const std::vector<double>& places,
                 const Motions& first_motions, const Motions& second_motions, int joints, double residual,
                 const JointAreaSplitSettings& settings)
{
  std::vector<std::vector<int>> bands = bandsOf (vertices, places, 2 * joints - 1);
  std::vector<Motions> chain{first_motions};
  for (std::size_t k = 0; k < bands.size (); ++k)
  {
    if (k % 2 == 0 && bands[k].empty ())
      return {};
    if (k % 2 == 1)
    {
      if (bands[k].size () < static_cast<std::size_t> (settings.min_vertices))
        return {};
      chain.push_back (areaMotions (interval, bands[k]));
    }
  }
  chain.push_back (second_motions);
  if (!isAChainOfBones (chain, residual, settings))
    return {};
  // More joints only where one fewer would not do: a bone of that split must bend. (An area of
  // two hinges passes the chain test as three too, when its second fifth straddles the first
  // hinge.)
  if (joints > 2 && !aRigidBandBends (interval, vertices, places, joints - 1, settings))
    return {};
  return bands;
}

/** Replaces area \a index of \a segmentation by its first band; the others become new areas of
  * the same chain, rigid and non-rigid in turn. */
void
replaceByBands (IntervalSegmentation& segmentation, std::size_t index, std::vector<std::vector<int>> bands)
{
  std::vector<SurfaceArea>& areas = segmentation.areas;
  const int old_label = areas[index].label;
  std::vector<SurfaceArea> pieces;
  for (std::size_t k = 1; k < bands.size (); ++k)
  {
    SurfaceArea piece = areas[index];
    piece.label = static_cast<int> (areas.size () + pieces.size ());
    piece.kind = k % 2 == 1 ? AreaKind::Rigid : AreaKind::NonRigid;
    piece.vertices = std::move (bands[k]);
    // Only the vertices the area labelled change label: a vertex it shares with another
    // non-rigid area keeps that one's (labelVertices' rule).
    for (int v : piece.vertices)
      if (segmentation.labels[v] == old_label)
        segmentation.labels[v] = piece.label;
    pieces.push_back (std::move (piece));
  }
  areas[index].vertices = std::move (bands.front ());
  for (SurfaceArea& piece : pieces)
    areas.push_back (std::move (piece));
}

}  // namespace

int
splitCompoundJointAreas (const AlignedInterval& interval, IntervalSegmentation& segmentation,
                         const JointAreaSplitSettings& settings)
{
  if (settings.max_joints < 2 || settings.max_joints > 3)
    throw KinematicsException ("joint area split: an area is split into 2 or 3 joints, not "
                               + std::to_string (settings.max_joints));
  const TriangleMesh& reference = interval.referenceMesh ();
  std::vector<SurfaceArea>& areas = segmentation.areas;
  // Rigid neighbours large enough to fix a motion (labels are indices into the areas).
  std::vector<std::vector<std::size_t>> sides (areas.size ());
  auto is_side = [&] (std::size_t a) {
    return areas[a].kind == AreaKind::Rigid
           && areas[a].vertices.size () >= 2 * static_cast<std::size_t> (settings.min_vertices);
  };
  for (const auto& [x, y] : detail::adjacentAreas (reference, areas))
  {
    const auto a = static_cast<std::size_t> (x), b = static_cast<std::size_t> (y);
    if (areas[a].kind == AreaKind::NonRigid && is_side (b))
      sides[a].push_back (b);
    if (areas[b].kind == AreaKind::NonRigid && is_side (a))
      sides[b].push_back (a);
  }

  std::map<std::size_t, Motions> motions;
  auto motions_of = [&] (std::size_t a) -> const Motions& {
    auto found = motions.find (a);
    if (found == motions.end ())
      found = motions.emplace (a, areaMotions (interval, areas[a].vertices)).first;
    return found->second;
  };
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < areas.size (); ++a)
  {
    Candidate worst;
    worst.area = a;
    for (std::size_t i = 0; i < sides[a].size (); ++i)
      for (std::size_t k = i + 1; k < sides[a].size (); ++k)
      {
        const double residual = leastPivotResidual (motions_of (sides[a][i]), motions_of (sides[a][k]));
        if (residual > worst.residual)
        {
          worst.first = sides[a][i];
          worst.second = sides[a][k];
          worst.residual = residual;
        }
      }
    if (worst.residual >= 0.0)
      candidates.push_back (worst);
  }
  // The typical residual needs a few joints to be told from the exceptions.
  if (candidates.size () < 3)
    return 0;
  std::vector<double> residuals;
  for (const Candidate& candidate : candidates)
    residuals.push_back (candidate.residual);
  const double typical = percentile (residuals, 0.5);

  int splits = 0;
  for (const Candidate& candidate : candidates)
  {
    if (candidate.residual <= settings.min_residual_factor * typical)
      continue;
    // The most joints first: an area of three joints also passes as two, with a rigid middle
    // where the middle joint is (a tail's joints 7% of the diagonal apart).
    const std::vector<int>& vertices = areas[candidate.area].vertices;
    const std::vector<double> places =
        placesBetween (reference, vertices, areas[candidate.first].vertices, areas[candidate.second].vertices);
    for (int joints = settings.max_joints; joints >= 2; --joints)
    {
      std::vector<std::vector<int>> bands = splitIntoJoints (interval, vertices, places, motions_of (candidate.first),
                                                             motions_of (candidate.second), joints, candidate.residual,
                                                             settings);
      if (bands.empty ())
        continue;
      replaceByBands (segmentation, candidate.area, std::move (bands));
      ++splits;
      break;
    }
  }
  return splits;
}

}  // namespace kinematics
}  // namespace pcl
