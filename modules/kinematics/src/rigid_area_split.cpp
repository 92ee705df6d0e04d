#include <pcl/kinematics/kinematics/rigid_area_split.h>

#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/kinematics/annulus_partition.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <algorithm>
#include <deque>
#include <numeric>
#include <vector>

namespace pcl {
namespace kinematics {
namespace {

/** Mean over the interval's frames of the squared residual of each of \a vertices under
  * \a motions. */
std::vector<double>
vertexResiduals (const AlignedInterval& interval, const std::vector<int>& vertices,
                 const std::vector<RigidMotion>& motions)
{
  const TriangleMesh& reference = interval.referenceMesh ();
  std::vector<double> residuals (vertices.size (), 0.0);
  for (int f = 0; f < interval.frames.size (); ++f)
    for (std::size_t i = 0; i < vertices.size (); ++i)
      residuals[i] += (motions[f].apply (reference.vertex (vertices[i])) - interval.frames[f].vertex (vertices[i])).squaredNorm ();
  for (double& r : residuals)
    r /= static_cast<double> (interval.frames.size ());
  return residuals;
}

std::vector<int>
subset (const std::vector<int>& vertices, const std::vector<bool>& keep, bool value)
{
  std::vector<int> selected;
  for (std::size_t i = 0; i < vertices.size (); ++i)
    if (keep[i] == value)
      selected.push_back (vertices[i]);
  return selected;
}

/** Marks, among \a vertices (ascending), the largest connected piece of those marked in
  * \a in_part. */
std::vector<bool>
largestPiece (const TriangleMesh& mesh, const std::vector<int>& vertices, const std::vector<bool>& in_part)
{
  const std::vector<std::vector<int>> pieces = connectedPieces (mesh, subset (vertices, in_part, true));
  std::vector<bool> largest (vertices.size (), false);
  if (pieces.empty ())
    return largest;
  const std::vector<int>& piece = *std::max_element (
      pieces.begin (), pieces.end (), [] (const auto& x, const auto& y) { return x.size () < y.size (); });
  for (std::size_t i = 0; i < vertices.size (); ++i)
    largest[i] = std::binary_search (piece.begin (), piece.end (), vertices[i]);
  return largest;
}

/** A rigid area divided between two motions. */
struct TwoParts
{
  std::vector<bool> second;  // indexed like the area's vertices
  std::vector<RigidMotion> first_motions, second_motions;
  double residual = 0.0;     // summed over the area, each vertex under its part's motion
};

/** Two-motion segmentation of \a vertices by alternation: the second part starts as the
  * quarter of the area nearest (in the reference) to the vertex the one motion explains worst;
  * then every vertex goes to the motion that explains it better, and both motions are
  * refitted. A rigid part is one piece of surface: the second part is cut to its largest
  * connected piece, the first to the largest piece of the rest, and what is left over joins
  * the second. */
TwoParts
splitByMotion (const AlignedInterval& interval, const std::vector<int>& vertices, const std::vector<double>& residuals)
{
  const TriangleMesh& reference = interval.referenceMesh ();
  const std::size_t n = vertices.size ();
  const std::size_t worst = static_cast<std::size_t> (std::max_element (residuals.begin (), residuals.end ()) - residuals.begin ());
  std::vector<double> distance (n);
  for (std::size_t i = 0; i < n; ++i)
    distance[i] = (reference.vertex (vertices[i]) - reference.vertex (vertices[worst])).squaredNorm ();
  std::vector<double> sorted = distance;
  std::nth_element (sorted.begin (), sorted.begin () + n / 4, sorted.end ());
  TwoParts parts;
  parts.second.resize (n);
  for (std::size_t i = 0; i < n; ++i)
    parts.second[i] = distance[i] <= sorted[n / 4];

  constexpr int kRounds = 8;
  for (int round = 0; round < kRounds; ++round)
  {
    parts.first_motions = areaMotions (interval, subset (vertices, parts.second, false));
    parts.second_motions = areaMotions (interval, subset (vertices, parts.second, true));
    const std::vector<double> first = vertexResiduals (interval, vertices, parts.first_motions);
    const std::vector<double> second = vertexResiduals (interval, vertices, parts.second_motions);
    std::vector<bool> assigned (n);
    for (std::size_t i = 0; i < n; ++i)
      assigned[i] = second[i] < first[i];
    std::vector<bool> second_piece = largestPiece (reference, vertices, assigned);
    std::vector<bool> not_second (n);
    for (std::size_t i = 0; i < n; ++i)
      not_second[i] = !second_piece[i];
    const std::vector<bool> first_piece = largestPiece (reference, vertices, not_second);
    for (std::size_t i = 0; i < n; ++i)
      second_piece[i] = !first_piece[i];
    parts.residual = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      parts.residual += second_piece[i] ? second[i] : first[i];
    if (second_piece == parts.second)
      break;
    parts.second = std::move (second_piece);
  }
  return parts;
}

/** The vertices of either part with a mesh neighbour in the other: the non-rigid band. */
std::vector<bool>
borderBand (const MeshTopology& topology, const std::vector<int>& vertices, const std::vector<bool>& second)
{
  std::vector<bool> band (vertices.size (), false);
  for (std::size_t i = 0; i < vertices.size (); ++i)
  {
    const int v = vertices[i];
    for (int k = topology.neighborOffsets ()[v]; k < topology.neighborOffsets ()[v + 1]; ++k)
    {
      const auto found = std::lower_bound (vertices.begin (), vertices.end (), topology.neighbors ()[k]);
      if (found != vertices.end () && *found == topology.neighbors ()[k]
          && second[static_cast<std::size_t> (found - vertices.begin ())] != second[i])
        band[i] = true;
    }
  }
  return band;
}

}  // namespace

int
splitTwoPartAreas (const AlignedInterval& interval, IntervalSegmentation& segmentation,
                   const RigidAreaSplitSettings& settings)
{
  const MeshTopology& topology = interval.referenceMesh ().topology ();
  std::vector<SurfaceArea>& areas = segmentation.areas;
  auto is_candidate = [&] (const SurfaceArea& area) {
    return area.kind == AreaKind::Rigid && area.vertices.size () >= 2 * static_cast<std::size_t> (settings.min_vertices);
  };
  // Each candidate's one-motion residuals; the alignment's noise is the median over them of
  // their mean.
  std::vector<std::vector<double>> one_motion (areas.size ());
  std::vector<double> area_means;
  auto mean = [] (const std::vector<double>& values) {
    return std::accumulate (values.begin (), values.end (), 0.0) / static_cast<double> (values.size ());
  };
  for (std::size_t a = 0; a < areas.size (); ++a)
    if (is_candidate (areas[a]))
    {
      one_motion[a] = vertexResiduals (interval, areas[a].vertices, areaMotions (interval, areas[a].vertices));
      area_means.push_back (mean (one_motion[a]));
    }
  if (area_means.empty ())
    return 0;
  const double noise = percentile (area_means, 0.5);

  std::deque<std::size_t> pending (areas.size ());
  std::iota (pending.begin (), pending.end (), std::size_t{0});
  int splits = 0;
  while (!pending.empty ())
  {
    const std::size_t index = pending.front ();
    pending.pop_front ();
    if (!is_candidate (areas[index]))
      continue;
    const std::vector<int> vertices = areas[index].vertices;
    if (one_motion[index].empty ())  // a part of an earlier split
      one_motion[index] = vertexResiduals (interval, vertices, areaMotions (interval, vertices));
    const std::vector<double> one = std::move (one_motion[index]);
    one_motion[index].clear ();
    const double one_mean = mean (one);
    if (one_mean <= settings.min_residual_factor * noise)
      continue;
    const TwoParts parts = splitByMotion (interval, vertices, one);
    const std::vector<bool> band = borderBand (topology, vertices, parts.second);
    std::vector<bool> second_core (vertices.size ()), first_core (vertices.size ());
    for (std::size_t i = 0; i < vertices.size (); ++i)
    {
      second_core[i] = parts.second[i] && !band[i];
      first_core[i] = !parts.second[i] && !band[i];
    }
    // Parts that do not touch (an area of separate pieces) have no joint between them.
    const auto min_vertices = static_cast<std::ptrdiff_t> (settings.min_vertices);
    if (std::find (band.begin (), band.end (), true) == band.end ()
        || std::count (second_core.begin (), second_core.end (), true) < min_vertices
        || std::count (first_core.begin (), first_core.end (), true) < min_vertices
        || parts.residual > settings.max_residual_ratio * one_mean * static_cast<double> (vertices.size ())
        || relativeTurn (parts.first_motions, parts.second_motions) < settings.min_bend)
      continue;

    SurfaceArea second = areas[index];
    second.label = static_cast<int> (areas.size ());
    second.vertices = subset (vertices, second_core, true);
    SurfaceArea joint = areas[index];
    joint.label = second.label + 1;
    joint.kind = AreaKind::NonRigid;
    joint.vertices = subset (vertices, band, true);
    areas[index].vertices = subset (vertices, first_core, true);
    // A vertex the area shares with a non-rigid area keeps that label (labelVertices' rule).
    for (const SurfaceArea* area : {&second, &joint})
      for (int v : area->vertices)
        if (segmentation.labels[v] == areas[index].label)
          segmentation.labels[v] = area->label;
    areas.push_back (std::move (second));
    areas.push_back (std::move (joint));
    one_motion.resize (areas.size ());
    pending.push_back (index);
    pending.push_back (areas.size () - 2);
    ++splits;
  }
  return splits;
}

}  // namespace kinematics
}  // namespace pcl
