#include <pcl/kinematics/kinematics/joint_area_split.h>

#include "area_adjacency.h"

#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/kinematics/joint_pivot.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

/** The vertices of an area divided by where they lie between its two sides. */
struct Thirds
{
  std::vector<int> near_first, middle, near_second;
};

/** Splits \a vertices by t = d_first / (d_first + d_second), their distances in the reference to
  * the nearest vertex of either side: below 1/3, up to 2/3, above. */
Thirds
thirdsBetween (const TriangleMesh& reference, const std::vector<int>& vertices, const std::vector<int>& first,
               const std::vector<int>& second)
{
  const std::vector<double> to_first = distancesTo (reference, vertices, first);
  const std::vector<double> to_second = distancesTo (reference, vertices, second);
  Thirds thirds;
  for (std::size_t i = 0; i < vertices.size (); ++i)
  {
    const double sum = to_first[i] + to_second[i];
    const double t = sum > 0.0 ? to_first[i] / sum : 0.5;
    (t < 1.0 / 3.0 ? thirds.near_first : t <= 2.0 / 3.0 ? thirds.middle : thirds.near_second).push_back (vertices[i]);
  }
  return thirds;
}

/** A non-rigid area and the two rigid neighbours one pivot serves worst. */
struct Candidate
{
  std::size_t area = 0;
  std::size_t first = 0, second = 0;  // indices into the areas
  double residual = -1.0;
};

/** Whether the middle of an area between parts moving by \a first and \a second is a bone of
  * its own: it shares a pivot with each side far better than the sides share one
  * (\a residual), and turns against both. */
bool
middleIsABone (const Motions& first, const Motions& middle, const Motions& second, double residual,
               const JointAreaSplitSettings& settings)
{
  const double limit = settings.max_residual_ratio * residual;
  return leastPivotResidual (first, middle) <= limit && leastPivotResidual (middle, second) <= limit
         && relativeTurn (first, middle) >= settings.min_bend && relativeTurn (middle, second) >= settings.min_bend;
}

/** Replaces area \a index of \a segmentation by its first third; the middle (rigid) and the
  * second third (non-rigid) become new areas of the same chain. */
void
replaceByThirds (IntervalSegmentation& segmentation, std::size_t index, Thirds thirds)
{
  std::vector<SurfaceArea>& areas = segmentation.areas;
  SurfaceArea middle = areas[index];
  middle.label = static_cast<int> (areas.size ());
  middle.kind = AreaKind::Rigid;
  middle.vertices = std::move (thirds.middle);
  SurfaceArea second = areas[index];
  second.label = middle.label + 1;
  second.vertices = std::move (thirds.near_second);
  const int old_label = areas[index].label;
  areas[index].vertices = std::move (thirds.near_first);
  // Only the vertices the area labelled change label: a vertex it shares with another
  // non-rigid area keeps that one's (labelVertices' rule).
  for (const SurfaceArea* area : {&middle, &second})
    for (int v : area->vertices)
      if (segmentation.labels[v] == old_label)
        segmentation.labels[v] = area->label;
  areas.push_back (std::move (middle));
  areas.push_back (std::move (second));
}

}  // namespace

int
splitCompoundJointAreas (const AlignedInterval& interval, IntervalSegmentation& segmentation,
                         const JointAreaSplitSettings& settings)
{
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
    Thirds thirds = thirdsBetween (reference, areas[candidate.area].vertices, areas[candidate.first].vertices,
                                   areas[candidate.second].vertices);
    if (thirds.middle.size () < static_cast<std::size_t> (settings.min_vertices) || thirds.near_first.empty ()
        || thirds.near_second.empty ()
        || !middleIsABone (motions_of (candidate.first), areaMotions (interval, thirds.middle),
                           motions_of (candidate.second), candidate.residual, settings))
      continue;
    replaceByThirds (segmentation, candidate.area, std::move (thirds));
    ++splits;
  }
  return splits;
}

}  // namespace kinematics
}  // namespace pcl
