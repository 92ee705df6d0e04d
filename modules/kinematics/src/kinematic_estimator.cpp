#include <pcl/kinematics/kinematics/kinematic_estimator.h>
#include <pcl/kinematics/kinematics/surface_rigid_fit.h>

#include "area_adjacency.h"
#include "disjoint_sets.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/kinematics/joint_area_split.h>
#include <pcl/kinematics/kinematics/joint_carry.h>
#include <pcl/kinematics/kinematics/joint_pivot.h>
#include <pcl/kinematics/kinematics/joint_tree.h>
#include <pcl/kinematics/kinematics/kinematic_cylinders.h>
#include <pcl/kinematics/kinematics/rigid_area_split.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

namespace pcl {
namespace kinematics {
namespace {

using detail::adjacentAreas;
using detail::DisjointSets;

/** A joint of one interval (section 6.3.1): a non-rigid area, or a tip. */
struct LocalJoint
{
  bool tip = false;
  /** positions[i]: in frame interval.begin + i. */
  std::vector<Eigen::Vector3d> positions;
  /** The joint of the whole sequence it was identified with. */
  int global = -1;
  /** The track (KinematicCone::track, shared by the matched cones of one extremity across
    * intervals) of the cone it is the tip of, or whose non-rigid area it is; -1 for a joint of
    * the cylinders alone. */
  int track = -1;
  /** For a joint of a cone, the geodesic distance from the cone's leaf to its area (the mean
    * over its vertices of their annulus' middle); NaN otherwise. */
  double along_cone = std::numeric_limits<double>::quiet_NaN ();
  /** How far its neighbouring rigid areas turn against each other over the interval
    * (bendAngle); infinity where there are fewer than two. */
  double bend = std::numeric_limits<double>::infinity ();
  /** How much better its neighbouring rigid areas fit the input surfaces apart than as one
    * (the largest separateFitGain () over their pairs); infinity where not measured. */
  double fit_gain = std::numeric_limits<double>::infinity ();
};

/** Section 6.3.1: one interval's joints and candidate bones. */
struct PartialStructure
{
  std::vector<LocalJoint> joints;
  std::vector<std::pair<int, int>> bones;
  /** Every joint bent less than the minimum bend, and all were kept (removeStiffJoints). */
  bool all_stiff = false;
};

/** Area-weighted centroid of \a vertices in every frame of \a interval (section 6.3.1: a joint
  * is the centroid of its non-rigid area). Weights come from the reference mesh, so that a
  * denser triangulation on one side of a ring does not pull the centroid there. */
std::vector<Eigen::Vector3d>
centroidTrack (const AlignedInterval& interval, const std::vector<int>& vertices)
{
  const Eigen::VectorXd& weights = interval.referenceMesh ().vertexAreas ();
  double total = 0.0;
  for (int v : vertices)
    total += weights[v];
  std::vector<Eigen::Vector3d> track;
  for (int f = 0; f < interval.frames.size (); ++f)
  {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
    for (int v : vertices)
      sum += (total > 0.0 ? weights[v] : 1.0) * interval.frames[f].vertex (v);
    track.push_back (sum / (total > 0.0 ? total : static_cast<double> (vertices.size ())));
  }
  return track;
}

/** Shared vertices of two ascending lists, over the smaller list's size. */
double
sharedFraction (const std::vector<int>& a, const std::vector<int>& b)
{
  std::vector<int> shared;
  std::set_intersection (a.begin (), a.end (), b.begin (), b.end (), std::back_inserter (shared));
  const std::size_t smaller = std::min (a.size (), b.size ());
  return smaller == 0 ? 0.0 : static_cast<double> (shared.size ()) / static_cast<double> (smaller);
}

/** How far rigid areas turn against each other: the largest relativeTurn over pairs of \a parts
  * (radians), its \a quantile over the frames. */
double
bendAngle (const std::vector<std::vector<RigidMotion>>& parts, double quantile)
{
  double bend = 0.0;
  for (std::size_t p = 0; p < parts.size (); ++p)
    for (std::size_t q = p + 1; q < parts.size (); ++q)
      bend = std::max (bend, relativeTurn (parts[p], parts[q], quantile));
  return bend;
}

/** Point-to-plane ICP steps of a rigid area onto an input frame (setFitPartsToInput): the fit
  * starts from Step II's motion, a few tenths of a percent of the diagonal off, and settles in
  * well under ten. */
constexpr int kPartFitIterations = 10;
/** A fit that moves its area's centroid farther than this (fraction of the diagonal) from where
  * Step II put it has slid off a part too small or too smooth to pin down; Step II's motion is
  * kept. */
constexpr double kPartFitMaxShift = 0.03;

/** How many frames of an interval separateFitGain () reads, about (setMinimumFitGain ()). */
constexpr int kFitGainFrames = 10;

/** The quantile over the frames at which a joint's bend is measured. After Step II a few badly
  * aligned frames can turn two areas against each other, so the bend must hold in a tenth of
  * the frames; frames that came with one connectivity are exact, and a joint that bends in one
  * frame only (a rig's test poses, a brief gesture) bends. */
double
bendQuantile (const AlignedInterval& interval)
{
  return interval.deformed ? 0.9 : 1.0;
}

/** Whether no interval was deformed by Step II: the frames came with one connectivity, so the
  * joints are measured without Step II's noise, and a bend in one frame (a rig's test poses) is
  * a bend. */
bool
measuredExactly (const std::vector<AlignedInterval::ConstPtr>& intervals)
{
  return std::none_of (intervals.begin (), intervals.end (),
                       [] (const AlignedInterval::ConstPtr& interval) { return interval->deformed; });
}

/** Sets LocalJoint::track and along_cone of each joint of \a partial (one per non-rigid area
  * group, numbered by SurfaceArea::joint) that lies on a cone: the place along its extremity
  * by which intervals that moved far apart are still told the same joint (identifyJoints). */
void
placeOnCones (const IntervalCones& cones, const std::vector<SurfaceArea>& areas, int vertex_count,
              PartialStructure& partial)
{
  std::map<int, std::vector<int>> annulus_of;  // per cone, built when first needed
  for (const SurfaceArea& area : areas)
  {
    if (area.joint < 0 || area.chain_kind != ChainKind::Cone || area.chain < 0 ||
        area.chain >= static_cast<int> (cones.cones.size ()))
      continue;
    LocalJoint& joint = partial.joints[area.joint];
    const KinematicCone& cone = cones.cones[area.chain];
    if (joint.track >= 0 || cone.track < 0)
      continue;  // the first cone area of a joint places it
    auto found = annulus_of.find (area.chain);
    if (found == annulus_of.end ())
      found = annulus_of.emplace (area.chain, cone.cone.annulusOfVertices (vertex_count)).first;
    double sum = 0.0;
    int count = 0;
    for (int v : area.vertices)
      if (found->second[v] >= 0)
      {
        sum += (found->second[v] + 0.5) * cone.cone.width;
        ++count;
      }
    if (count == 0)
      continue;
    joint.track = cone.track;
    joint.along_cone = sum / count;
  }
}

/** \a pivot, moved onto the smallest ball about \a centroid that holds the area's \a vertices
  * (on \a reference) if it lies outside: a joint is inside the body, and a pivot fitted to
  * parts that hardly turn (a capture that barely moves) can land anywhere along the poorly
  * determined directions. */
Eigen::Vector3d
insideArea (const Eigen::Vector3d& pivot, const TriangleMesh& reference, const std::vector<int>& vertices,
            const Eigen::Vector3d& centroid)
{
  double radius = 0.0;
  for (int v : vertices)
    radius = std::max (radius, (reference.vertex (v) - centroid).norm ());
  const Eigen::Vector3d offset = pivot - centroid;
  const double distance = offset.norm ();
  return distance <= radius ? pivot : Eigen::Vector3d (centroid + offset * (radius / distance));
}

std::string
formatDegrees (double degrees)
{
  std::ostringstream text;
  text << degrees;
  return text.str ();
}

/** Removes the joints of \a partial marked in \a drop, contracting their bones: each pair of a
  * dropped joint's neighbours is joined by a bone. Returns each old joint's new number (-1 for
  * the dropped). */
std::vector<int>
contractJoints (PartialStructure& partial, const std::vector<bool>& drop)
{
  const int count = static_cast<int> (partial.joints.size ());
  std::vector<std::set<int>> neighbours (static_cast<std::size_t> (count));
  for (const auto& [a, b] : partial.bones)
  {
    neighbours[a].insert (b);
    neighbours[b].insert (a);
  }
  for (int j = 0; j < count; ++j)
  {
    if (!drop[j])
      continue;
    for (int a : neighbours[j])
      for (int b : neighbours[j])
        if (a != b)
          neighbours[a].insert (b);
    for (int a : neighbours[j])
      neighbours[a].erase (j);
  }
  std::vector<int> renumbered (static_cast<std::size_t> (count), -1);
  std::vector<LocalJoint> kept;
  for (int j = 0; j < count; ++j)
    if (!drop[j])
    {
      renumbered[j] = static_cast<int> (kept.size ());
      kept.push_back (std::move (partial.joints[j]));
    }
  partial.bones.clear ();
  for (int a = 0; a < count; ++a)
    for (int b : neighbours[a])
      if (a < b && !drop[a] && !drop[b])
        partial.bones.emplace_back (renumbered[a], renumbered[b]);
  partial.joints = std::move (kept);
  return renumbered;
}

/** Removes the joints of \a partial marked in \a drop (contractJoints ()) with their vertex
  * lists in \a joint_vertices, and renumbers the joints of \a areas: an area of joint j names
  * the new number of \a successor[j] afterwards (j itself for a kept joint; a dropped joint
  * that is its own successor leaves its areas naming no joint). */
void
removeJoints (PartialStructure& partial, std::vector<std::vector<int>>& joint_vertices,
              std::vector<SurfaceArea>& areas, const std::vector<bool>& drop, const std::vector<int>& successor)
{
  const std::vector<int> renumbered = contractJoints (partial, drop);
  std::vector<std::vector<int>> kept_vertices;
  for (std::size_t j = 0; j < drop.size (); ++j)
    if (!drop[j])
      kept_vertices.push_back (std::move (joint_vertices[j]));
  joint_vertices = std::move (kept_vertices);
  for (SurfaceArea& area : areas)
    if (area.joint >= 0)
      area.joint = renumbered[successor[area.joint]];
}

/** Removes the joints of \a partial whose neighbouring rigid areas turn against each other by
  * less than \a min_bend over the interval, or fit the input surfaces as one rigid body within
  * \a min_fit_gain of how they fit apart: such a non-rigid area is noise in the merge-error (a
  * rigid segment does not bend), so its areas become rigid and its bones are contracted.
  * When every joint is that stiff the motion is too small to tell (a short capture), and all
  * are kept (PartialStructure::all_stiff). */
void
removeStiffJoints (PartialStructure& partial, std::vector<std::vector<int>>& joint_vertices,
                   std::vector<SurfaceArea>& areas, double min_bend, double min_fit_gain)
{
  std::vector<bool> stiff;
  for (const LocalJoint& joint : partial.joints)
    stiff.push_back (joint.bend < min_bend || joint.fit_gain < min_fit_gain);
  partial.all_stiff = !stiff.empty () && std::all_of (stiff.begin (), stiff.end (), [] (bool b) { return b; });
  if (partial.all_stiff)
    return;
  for (SurfaceArea& area : areas)
    if (area.joint >= 0 && stiff[area.joint])
      area.kind = AreaKind::Rigid;
  std::vector<int> no_successor (stiff.size ());
  std::iota (no_successor.begin (), no_successor.end (), 0);
  removeJoints (partial, joint_vertices, areas, stiff, no_successor);
}

/** Unites the joints of \a partial that coincidentJoints () pairs within \a radius: each pair
  * becomes one joint at the mean of the two positions (two measurements of one joint; keeping
  * either one instead raised the joint error), with both areas, the larger area's cone place
  * and, where only one has a pivot, its bend. The bones of the one removed pass to the other. */
void
mergeCoincidentJoints (PartialStructure& partial, std::vector<std::vector<int>>& joint_vertices,
                       std::vector<SurfaceArea>& areas, double radius)
{
  if (radius <= 0.0)
    return;
  const int count = static_cast<int> (partial.joints.size ());
  const int frame_count = count > 0 ? static_cast<int> (partial.joints.front ().positions.size ()) : 0;
  JointTracks tracks (static_cast<std::size_t> (frame_count), std::vector<Skeleton::Position> (static_cast<std::size_t> (count)));
  for (int j = 0; j < count; ++j)
    for (int f = 0; f < frame_count; ++f)
      tracks[f][j] = partial.joints[j].positions[f];
  const std::vector<std::pair<int, int>> pairs = coincidentJoints (tracks, radius);
  if (pairs.empty ())
    return;
  std::vector<bool> drop (static_cast<std::size_t> (count), false);
  std::vector<int> merged_into (static_cast<std::size_t> (count));
  std::iota (merged_into.begin (), merged_into.end (), 0);
  for (auto [keep, gone] : pairs)
  {
    if (joint_vertices[gone].size () > joint_vertices[keep].size ())
      std::swap (keep, gone);
    LocalJoint& kept = partial.joints[keep];
    const LocalJoint& other = partial.joints[gone];
    for (int f = 0; f < frame_count; ++f)
      kept.positions[f] = 0.5 * (kept.positions[f] + other.positions[f]);
    if (kept.track < 0)
    {
      kept.track = other.track;
      kept.along_cone = other.along_cone;
    }
    if (std::isinf (kept.bend))
      kept.bend = other.bend;
    joint_vertices[keep].insert (joint_vertices[keep].end (), joint_vertices[gone].begin (), joint_vertices[gone].end ());
    // Contracting the bone between the two hands the removed joint's bones to the kept one.
    partial.bones.emplace_back (std::min (keep, gone), std::max (keep, gone));
    drop[gone] = true;
    merged_into[gone] = keep;
  }
  removeJoints (partial, joint_vertices, areas, drop, merged_into);
}

/** The largest separateFitGain () over the pairs of a joint's rigid neighbours (\a neighbours,
  * indices of \a areas, each with its motions refined on the input in \a refined): a pelvis
  * is a joint when either thigh moves apart from the trunk. */
double
largestSeparateFitGain (const AlignedInterval& interval, const std::vector<SurfaceArea>& areas,
                        const std::set<int>& neighbours, const std::map<int, std::vector<RigidMotion>>& refined,
                        const std::vector<SurfaceProjection>& projections, double max_shift)
{
  // About kFitGainFrames frames tell a joint from a rigid segment as well as all of them.
  const int frame_step = std::max (1, static_cast<int> (projections.size ()) / kFitGainFrames);
  double largest = 0.0;
  for (auto p = neighbours.begin (); p != neighbours.end (); ++p)
    for (auto q = std::next (p); q != neighbours.end (); ++q)
      largest = std::max (largest, separateFitGain (interval, areas[*p].vertices, refined.at (*p), areas[*q].vertices,
                                                    refined.at (*q), projections, kPartFitIterations, max_shift,
                                                    frame_step));
  return largest;
}

/** Section 6.3.1 on one interval: a joint per non-rigid area (areas of overlapping cones that
  * mostly coincide are one joint), a candidate bone between joints whose areas touch each other
  * or one rigid part (rigid areas that touch are one part), and a tip per cone whose leaf bone
  * goes to the joint geodesically nearest to the leaf (section 6.3.2's last step). */
PartialStructure
partialStructure (const AlignedInterval& interval, IntervalSegmentation& segmentation,
                  const IntervalCones& cones, double min_bend, double min_fit_gain, double coincident_distance,
                  bool fit_to_input)
{
  const TriangleMesh& reference = interval.referenceMesh ();
  std::vector<SurfaceArea>& areas = segmentation.areas;
  const int area_count = static_cast<int> (areas.size ());
  const std::set<std::pair<int, int>> adjacent = adjacentAreas (reference, areas);

  // Joints: non-rigid areas, those that share most of their vertices united.
  DisjointSets same_joint (area_count);
  for (const auto& [a, b] : adjacent)
    if (areas[a].kind == AreaKind::NonRigid && areas[b].kind == AreaKind::NonRigid
        && sharedFraction (areas[a].vertices, areas[b].vertices) > 0.5)
      same_joint.unite (a, b);
  PartialStructure partial;
  std::vector<int> joint_of_root (static_cast<std::size_t> (area_count), -1);
  std::vector<std::vector<int>> joint_vertices;
  for (SurfaceArea& area : areas)
  {
    // An area that the cylinders' splits left without vertices has no place to put a joint.
    if (area.kind != AreaKind::NonRigid || area.vertices.empty ())
      continue;
    int& joint = joint_of_root[same_joint.find (area.label)];
    if (joint < 0)
    {
      joint = static_cast<int> (joint_vertices.size ());
      joint_vertices.emplace_back ();
    }
    area.joint = joint;
    joint_vertices[joint].insert (joint_vertices[joint].end (), area.vertices.begin (), area.vertices.end ());
  }
  for (std::vector<int>& vertices : joint_vertices)
  {
    std::sort (vertices.begin (), vertices.end ());
    vertices.erase (std::unique (vertices.begin (), vertices.end ()), vertices.end ());
  }

  // Rigid parts: rigid areas that touch move as one.
  DisjointSets same_part (area_count);
  for (const auto& [a, b] : adjacent)
    if (areas[a].kind == AreaKind::Rigid && areas[b].kind == AreaKind::Rigid)
      same_part.unite (a, b);
  std::set<std::pair<int, int>> bones;
  std::vector<std::set<int>> joints_of_part (static_cast<std::size_t> (area_count));
  for (const auto& [a, b] : adjacent)
  {
    const SurfaceArea& x = areas[a];
    const SurfaceArea& y = areas[b];
    if (x.joint >= 0 && y.joint >= 0 && x.joint != y.joint)
      bones.emplace (std::min (x.joint, y.joint), std::max (x.joint, y.joint));
    if (x.joint >= 0 && y.kind == AreaKind::Rigid)
      joints_of_part[same_part.find (b)].insert (x.joint);
    if (y.joint >= 0 && x.kind == AreaKind::Rigid)
      joints_of_part[same_part.find (a)].insert (y.joint);
  }
  for (const std::set<int>& joints : joints_of_part)
    for (int a : joints)
      for (int b : joints)
        if (a < b)
          bones.emplace (a, b);
  partial.bones.assign (bones.begin (), bones.end ());

  // Each joint at the point its neighbouring rigid areas all carry along (fitJointPivot),
  // starting from the centroid of its area; a joint with fewer than two rigid neighbours stays
  // at the centroid. Areas, not parts: a part of touching rigid areas may reach across other
  // joints (cones overlap at the trunk), and its one motion would not be either side's.
  std::vector<std::set<int>> rigid_neighbours (joint_vertices.size ());
  for (const auto& [a, b] : adjacent)
  {
    if (areas[a].joint >= 0 && areas[b].kind == AreaKind::Rigid)
      rigid_neighbours[areas[a].joint].insert (b);
    if (areas[b].joint >= 0 && areas[a].kind == AreaKind::Rigid)
      rigid_neighbours[areas[b].joint].insert (a);
  }
  std::map<int, std::vector<RigidMotion>> area_motions;
  std::map<int, std::vector<RigidMotion>> refined_motions;
  const int reference_index = interval.reference_frame - interval.interval.begin;
  const bool on_input = fit_to_input && interval.deformed && interval.input;
  std::vector<SurfaceProjection> projections (on_input ? static_cast<std::size_t> (interval.frames.size ()) : 0);
  for (std::size_t f = 0; f < projections.size (); ++f)
    projections[f].setInputMesh ((*interval.input)[interval.interval.begin + static_cast<int> (f)]);
  const double max_shift = kPartFitMaxShift * reference.boundingBoxDiagonal ();
  for (std::size_t j = 0; j < joint_vertices.size (); ++j)
  {
    std::vector<Eigen::Vector3d> centroids = centroidTrack (interval, joint_vertices[j]);
    if (rigid_neighbours[j].size () < 2)
    {
      LocalJoint joint;
      joint.positions = std::move (centroids);
      partial.joints.push_back (std::move (joint));
      continue;
    }
    std::vector<std::vector<RigidMotion>> motions;
    std::vector<std::vector<RigidMotion>> fitted;
    for (int area : rigid_neighbours[j])
    {
      auto found = area_motions.find (area);
      if (found == area_motions.end ())
        found = area_motions.emplace (area, areaMotions (interval, areas[area].vertices)).first;
      motions.push_back (found->second);
      if (on_input)
      {
        auto refined = refined_motions.find (area);
        if (refined == refined_motions.end ())
          refined = refined_motions
                        .emplace (area, refineAreaMotionsOnInput (interval, areas[area].vertices, found->second,
                                                                  projections, kPartFitIterations, max_shift))
                        .first;
        fitted.push_back (refined->second);
      }
    }
    // The bend test keeps Step II's motions: its threshold was set on them, and the fitted
    // motions would make other joints pass it.
    const std::vector<std::vector<RigidMotion>>& placing = on_input ? fitted : motions;
    const Eigen::Vector3d pivot = insideArea (fitJointPivot (placing, centroids[reference_index]),
                                              interval.referenceMesh (), joint_vertices[j], centroids[reference_index]);
    LocalJoint joint;
    for (int f = 0; f < interval.frames.size (); ++f)
      joint.positions.push_back (pivotInFrame (placing, pivot, f));
    joint.bend = bendAngle (motions, bendQuantile (interval));
    // Only where the bend test leaves the joint: the union's fit is the costly part.
    if (on_input && min_fit_gain > 0.0 && joint.bend >= min_bend)
      joint.fit_gain = largestSeparateFitGain (interval, areas, rigid_neighbours[j], refined_motions, projections, max_shift);
    partial.joints.push_back (std::move (joint));
  }

  placeOnCones (cones, areas, interval.referenceMesh ().vertexCount (), partial);

  removeStiffJoints (partial, joint_vertices, areas, min_bend, min_fit_gain * reference.boundingBoxDiagonal ());
  mergeCoincidentJoints (partial, joint_vertices, areas, coincident_distance * reference.boundingBoxDiagonal ());

  // Tips and their leaf bones.
  if (partial.joints.empty ())
    return partial;
  GeodesicDistance geodesic (reference, GeodesicMethod::FastMarching);
  Eigen::VectorXd distances;
  for (const KinematicCone& cone : cones.cones)
  {
    geodesic.compute (cone.leaf_vertex, distances);
    int nearest = -1;
    double nearest_distance = std::numeric_limits<double>::infinity ();
    for (std::size_t j = 0; j < joint_vertices.size (); ++j)
      for (int v : joint_vertices[j])
        if (distances[v] < nearest_distance)
        {
          nearest_distance = distances[v];
          nearest = static_cast<int> (j);
        }
    if (nearest < 0)
      continue;
    LocalJoint tip;
    tip.tip = true;
    tip.track = cone.track;
    for (int f = 0; f < interval.frames.size (); ++f)
      tip.positions.push_back (interval.frames[f].vertex (cone.leaf_vertex));
    partial.bones.emplace_back (nearest, static_cast<int> (partial.joints.size ()));
    partial.joints.push_back (std::move (tip));
  }
  return partial;
}

/** A joint of the whole sequence. */
struct GlobalJoint
{
  bool tip = false;
  /** As LocalJoint::track and along_cone, from the last interval that measured it. */
  int track = -1;
  double along_cone = std::numeric_limits<double>::quiet_NaN ();
  /** The last frame it was measured in, and where. */
  int last_frame = -1;
  Eigen::Vector3d last_position = Eigen::Vector3d::Zero ();
};

/** Section 6.3.2's integration across intervals: each joint of \a partial (interval starting
  * at \a begin) is identified with a joint of the earlier intervals, each at most once, nearest
  * first; the others become new joints. Fills LocalJoint::global.
  * - A tip is the tip of its cone's track: Step III.i matched the cones across the boundary.
  * - Another joint is the joint of the same kind whose last known position is within \a radius
  *   of its position at the interval's first frame, or (beyond the paper) which lies on a cone
  *   of the same track within \a radius of the same geodesic distance from the leaf. The
  *   second holds however far the body moved between the intervals: a contact interval that
  *   misses a joint leaves a gap of many frames between the two that measured it. */
void
identifyJoints (PartialStructure& partial, int begin, double radius, std::vector<GlobalJoint>& global)
{
  struct Candidate
  {
    double distance;
    int local, global;
  };
  std::vector<bool> taken (global.size (), false);
  for (LocalJoint& joint : partial.joints)
    for (std::size_t g = 0; g < global.size () && joint.tip && joint.track >= 0; ++g)
      if (global[g].tip && global[g].track == joint.track && !taken[g])
      {
        joint.global = static_cast<int> (g);
        taken[g] = true;
      }
  std::vector<Candidate> candidates;
  for (std::size_t l = 0; l < partial.joints.size (); ++l)
  {
    const LocalJoint& joint = partial.joints[l];
    for (std::size_t g = 0; g < global.size (); ++g)
    {
      if (global[g].tip != joint.tip || global[g].last_frame >= begin || joint.global >= 0)
        continue;
      double d = (global[g].last_position - joint.positions.front ()).norm ();
      if (joint.track >= 0 && global[g].track == joint.track)
        d = std::min (d, std::abs (global[g].along_cone - joint.along_cone));
      if (d <= radius)
        candidates.push_back ({d, static_cast<int> (l), static_cast<int> (g)});
    }
  }
  std::sort (candidates.begin (), candidates.end (),
             [] (const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  for (const Candidate& c : candidates)
    if (partial.joints[c.local].global < 0 && !taken[c.global])
    {
      partial.joints[c.local].global = c.global;
      taken[c.global] = true;
    }
  for (LocalJoint& joint : partial.joints)
  {
    if (joint.global < 0)
    {
      joint.global = static_cast<int> (global.size ());
      global.push_back ({joint.tip});
    }
    GlobalJoint& g = global[joint.global];
    g.track = joint.track;
    g.along_cone = joint.along_cone;
    g.last_frame = begin + static_cast<int> (joint.positions.size ()) - 1;
    g.last_position = joint.positions.back ();
  }
}

/** Beyond the paper: each joint (not a tip) that \a interval did not measure but \a previous,
  * the interval before it, did or carried, is carried through it (stepOutOfInterval,
  * carryThroughInterval), so that the next interval that measures it again finds it where the
  * body took it, however far that is. */
void
carryUnmeasuredJoints (const AlignedInterval& previous, const AlignedInterval& interval, const PartialStructure& partial,
                       std::vector<GlobalJoint>& global)
{
  std::vector<bool> measured (global.size (), false);
  for (const LocalJoint& joint : partial.joints)
    measured[joint.global] = true;
  for (std::size_t g = 0; g < global.size (); ++g)
    if (!measured[g] && !global[g].tip && global[g].last_frame == interval.interval.begin - 1)
    {
      const Eigen::Vector3d entering = stepOutOfInterval (previous, global[g].last_position, true);
      global[g].last_position = carryThroughInterval (interval, entering, 0).back ();
      global[g].last_frame = interval.interval.end;
    }
}

/** Drops, from every interval's \a partials, the (non-tip) joints of the whole sequence that
  * fewer than \a min_seen intervals measured, and renumbers \a global. Contact cuts a sequence
  * into short intervals whose own non-rigid areas, unpaired with any other interval's, are
  * mostly noise; a joint the body really has bends, and is found, in most intervals. Their
  * non-rigid areas keep their kind and lose their joint (SurfaceArea::joint -1). When that
  * would leave no joint but the tips, every joint is kept and false is returned. */
bool
dropJointsSeenInFewIntervals (std::vector<PartialStructure>& partials, std::vector<IntervalSegmentation>& segmentations,
                              std::vector<GlobalJoint>& global, int min_seen)
{
  std::vector<int> seen (global.size (), 0);
  for (const PartialStructure& partial : partials)
    for (const LocalJoint& joint : partial.joints)
      ++seen[joint.global];
  std::vector<int> new_global (global.size (), -1);
  std::vector<GlobalJoint> kept;
  for (std::size_t g = 0; g < global.size (); ++g)
    if (global[g].tip || seen[g] >= min_seen)
    {
      new_global[g] = static_cast<int> (kept.size ());
      kept.push_back (global[g]);
    }
  if (kept.size () == global.size ())
    return true;
  if (std::all_of (kept.begin (), kept.end (), [] (const GlobalJoint& g) { return g.tip; }))
    return false;
  for (std::size_t i = 0; i < partials.size (); ++i)
  {
    std::vector<bool> drop;
    for (const LocalJoint& joint : partials[i].joints)
      drop.push_back (new_global[joint.global] < 0);
    const std::vector<int> renumbered = contractJoints (partials[i], drop);
    for (LocalJoint& joint : partials[i].joints)
      joint.global = new_global[joint.global];
    for (SurfaceArea& area : segmentations[i].areas)
      if (area.joint >= 0)
        area.joint = renumbered[area.joint];
  }
  global = std::move (kept);
  return true;
}

/** The root: the interior joint nearest, on average, to the centroid of the surface. */
int
chooseRoot (const JointTracks& tracks, const std::vector<bool>& is_tip,
            const std::vector<Eigen::Vector3d>& surface_centroids)
{
  int root = -1;
  double best = std::numeric_limits<double>::infinity ();
  for (std::size_t j = 0; j < is_tip.size (); ++j)
  {
    if (is_tip[j])
      continue;
    double sum = 0.0;
    int count = 0;
    for (std::size_t f = 0; f < tracks.size (); ++f)
      if (tracks[f][j])
      {
        sum += (*tracks[f][j] - surface_centroids[f]).norm ();
        ++count;
      }
    if (count > 0 && sum / count < best)
    {
      best = sum / count;
      root = static_cast<int> (j);
    }
  }
  return root;
}

/** Renumbers the joints that removeStraightJoints () and uniteShortBones () left (parent -2
  * marks the removed) in \a parent, the measured \a tracks, the structure's tip flags and its
  * areas' joints (an area of a removed joint keeps its kind and names no joint). */
void
dropRemovedJoints (std::vector<int>& parent, JointTracks& tracks, KinematicStructure& structure)
{
  const int count = static_cast<int> (parent.size ());
  std::vector<int> renumbered (static_cast<std::size_t> (count), -1);
  std::vector<int> kept;
  for (int j = 0; j < count; ++j)
    if (parent[j] != -2)
    {
      renumbered[j] = static_cast<int> (kept.size ());
      kept.push_back (j);
    }
  std::vector<int> kept_parent;
  std::vector<bool> kept_tip;
  for (int j : kept)
  {
    kept_parent.push_back (parent[j] >= 0 ? renumbered[parent[j]] : -1);
    kept_tip.push_back (structure.is_tip[j]);
  }
  for (auto& frame : tracks)
  {
    std::vector<Skeleton::Position> kept_positions;
    for (int j : kept)
      kept_positions.push_back (frame[j]);
    frame = std::move (kept_positions);
  }
  for (IntervalSegmentation& segmentation : structure.segmentations)
    for (SurfaceArea& area : segmentation.areas)
      if (area.joint >= 0)
        area.joint = renumbered[area.joint];
  parent = std::move (kept_parent);
  structure.is_tip = std::move (kept_tip);
}

void
validateIntervals (const std::vector<AlignedInterval::ConstPtr>& intervals)
{
  if (intervals.empty ())
    throw KinematicsException ("kinematic structure: no input interval");
  int next = 0;
  for (std::size_t i = 0; i < intervals.size (); ++i)
  {
    if (!intervals[i])
      throw KinematicsException ("kinematic structure: interval " + std::to_string (i) + " is null");
    const Interval& interval = intervals[i]->interval;
    if (interval.begin != next || interval.end < interval.begin)
      throw KinematicsException ("kinematic structure: interval " + std::to_string (i) + " covers frames ["
                                 + std::to_string (interval.begin) + ", " + std::to_string (interval.end)
                                 + "], expected it to start at frame " + std::to_string (next));
    next = interval.end + 1;
  }
}

}  // namespace

KinematicConeEstimator
recommendedConeSettings ()
{
  KinematicConeEstimator cones;
  cones.setAnnulusWidthFraction (1.0 / 40.0);
  cones.setCompareWithReference (true);
  cones.setNoiseFloor (1e-3);
  cones.setSymmetricSeedTest (true);
  cones.setAutoMergeThreshold (true);
  return cones;
}

void
KinematicEstimator::setInputIntervals (const std::vector<AlignedInterval>& intervals)
{
  intervals_.clear ();
  for (const AlignedInterval& interval : intervals)
    intervals_.push_back (std::make_shared<const AlignedInterval> (interval));
}

void
KinematicEstimator::estimate (KinematicStructure& structure) const
{
  validateIntervals (intervals_);
  if (!(overlap_fraction_ >= 0.0 && overlap_fraction_ <= 1.0))
    throw KinematicsException ("kinematic structure: the overlap fraction must be in [0, 1]");
  if (!(joint_match_distance_ >= 0.0) || !std::isfinite (joint_match_distance_))
    throw KinematicsException ("kinematic structure: the joint match distance must be non-negative");
  if (!(coincident_joint_distance_ >= 0.0) || !std::isfinite (coincident_joint_distance_))
    throw KinematicsException ("kinematic structure: the coincident joint distance must be non-negative");
  if (!(minimum_articulation_ >= 0.0 && minimum_articulation_ < 180.0))
    throw KinematicsException ("kinematic structure: the minimum articulation must be in [0, 180) degrees");
  if (!(minimum_bone_length_ >= 0.0) || !std::isfinite (minimum_bone_length_))
    throw KinematicsException ("kinematic structure: the minimum bone length must be non-negative");
  if (minimum_intervals_seen_ < 1)
    throw KinematicsException ("kinematic structure: a joint must be seen in at least one interval");
  if (!(minimum_fit_gain_ >= 0.0) || !std::isfinite (minimum_fit_gain_))
    throw KinematicsException ("kinematic structure: the minimum fit gain must be non-negative");
  if (!(minimum_bend_ >= 0.0 && minimum_bend_ < 180.0))
    throw KinematicsException ("kinematic structure: the minimum bend must be in [0, 180) degrees");
  structure = KinematicStructure ();

  // Step III.i.
  KinematicConeEstimator cone_estimator = cones_;
  cone_estimator.setInputIntervals (intervals_);
  cone_estimator.setProgressCallback (progress_);
  cone_estimator.estimate (structure.cones);

  // Step III.ii, then 6.3.1 per interval and the identification of joints across intervals.
  CylinderSettings settings;
  settings.theta_r = structure.cones.theta_r;
  settings.fit_method = cones_.getRigidFitMethod ();
  settings.noise_floor = cones_.getNoiseFloor ();
  settings.frame_step = cones_.getFrameStep ();
  settings.compare_with_reference = cones_.getCompareWithReference ();
  settings.symmetric_seed = cones_.getSymmetricSeedTest ();
  settings.min_piece_vertices = cones_.getMinPieceVertices ();
  settings.overlap_fraction = overlap_fraction_;
  const double min_bend = minimum_bend_ * M_PI / 180.0;
  RigidAreaSplitSettings split_settings;
  split_settings.min_bend = min_bend;
  JointAreaSplitSettings joint_split_settings;
  joint_split_settings.min_bend = min_bend;
  const int frame_count = intervals_.back ()->interval.end + 1;
  const double radius = joint_match_distance_ * intervals_.front ()->referenceMesh ().boundingBoxDiagonal ();
  std::vector<GlobalJoint> global;
  std::vector<PartialStructure> partials;
  for (std::size_t i = 0; i < intervals_.size (); ++i)
  {
    const AlignedInterval& interval = *intervals_[i];
    structure.segmentations.push_back (growKinematicCylinders (interval, structure.cones.intervals[i], settings));
    if (split_two_part_areas_)
      splitTwoPartAreas (interval, structure.segmentations.back (), split_settings);
    if (split_joint_areas_)
      splitCompoundJointAreas (interval, structure.segmentations.back (), joint_split_settings);
    partials.push_back (partialStructure (interval, structure.segmentations.back (), structure.cones.intervals[i], min_bend,
                                          minimum_fit_gain_, coincident_joint_distance_, fit_parts_to_input_));
    const std::string name =
        "interval [" + std::to_string (interval.interval.begin) + ", " + std::to_string (interval.interval.end) + "]";
    if (partials.back ().joints.empty ())
      structure.warnings.push_back (name + ": no non-rigid area, so no joint is measured there");
    if (partials.back ().all_stiff)
      structure.warnings.push_back (name + ": every joint bends less than " + formatDegrees (minimum_bend_)
                                    + " degrees (setMinimumBend); all are kept, though some may be noise");
    identifyJoints (partials.back (), interval.interval.begin, radius, global);
    if (i > 0)
      carryUnmeasuredJoints (*intervals_[i - 1], interval, partials.back (), global);
    reportProgress (progress_, "cylinders", i + 1, intervals_.size ());
  }
  const int min_seen = std::min (minimum_intervals_seen_, static_cast<int> (intervals_.size ()));
  if (!dropJointsSeenInFewIntervals (partials, structure.segmentations, global, min_seen))
    structure.warnings.push_back ("every joint was measured in fewer than " + std::to_string (min_seen)
                                  + " intervals (setMinimumIntervalsSeen); all are kept, though some may be noise");

  // Segmentation areas name their joint by its number in the whole sequence.
  for (std::size_t i = 0; i < partials.size (); ++i)
    for (SurfaceArea& area : structure.segmentations[i].areas)
      if (area.joint >= 0)
        area.joint = partials[i].joints[area.joint].global;

  const int joint_count = static_cast<int> (global.size ());
  structure.is_tip.resize (global.size ());
  std::transform (global.begin (), global.end (), structure.is_tip.begin (), [] (const GlobalJoint& g) { return g.tip; });
  if (std::find (structure.is_tip.begin (), structure.is_tip.end (), false) == structure.is_tip.end ())
    throw KinematicsException ("kinematic structure: no joint found: no interval has a non-rigid area (the body "
                               "did not bend, or theta_r is too high for this motion)");

  // Measured tracks and the candidate bones of the whole sequence.
  JointTracks tracks (static_cast<std::size_t> (frame_count),
                      std::vector<Skeleton::Position> (static_cast<std::size_t> (joint_count)));
  std::set<std::pair<int, int>> candidate_set;
  for (std::size_t i = 0; i < partials.size (); ++i)
  {
    const int begin = intervals_[i]->interval.begin;
    for (const LocalJoint& joint : partials[i].joints)
      for (std::size_t f = 0; f < joint.positions.size (); ++f)
        tracks[begin + f][joint.global] = joint.positions[f];
    for (const auto& [a, b] : partials[i].bones)
    {
      const int ga = partials[i].joints[a].global, gb = partials[i].joints[b].global;
      if (ga != gb)
        candidate_set.emplace (std::min (ga, gb), std::max (ga, gb));
    }
  }
  std::vector<std::pair<int, int>> candidates (candidate_set.begin (), candidate_set.end ());
  bridgeJointGroups (tracks, structure.is_tip, candidates);

  // Section 6.3.2: the tree.
  std::vector<Eigen::Vector3d> surface_centroids;
  for (const AlignedInterval::ConstPtr& interval : intervals_)
    for (int f = 0; f < interval->frames.size (); ++f)
      surface_centroids.push_back (interval->frames[f].vertices ().colwise ().mean ().transpose ());
  const int root = chooseRoot (tracks, structure.is_tip, surface_centroids);
  std::vector<int> parent = spanningTreeByLengthVariation (joint_count, candidates, tracks, root, structure.is_tip);

  // Beyond the paper: a bone shorter than Step III can resolve joins one joint measured twice.
  // United first, so that the straight-joint test reads each joint once.
  const double min_bone_length = minimum_bone_length_ * intervals_.front ()->referenceMesh ().boundingBoxDiagonal ();
  const std::vector<std::pair<int, int>> united = uniteShortBones (tracks, structure.is_tip, parent, min_bone_length);
  for (const auto& [removed, kept] : united)
    for (IntervalSegmentation& segmentation : structure.segmentations)
      for (SurfaceArea& area : segmentation.areas)
        if (area.joint == removed)
          area.joint = kept;

  // Beyond the paper: a joint that hardly bends, inside one limb or in line with its neighbours,
  // is a cut inside one segment. Not where nothing bends (a capture of someone standing still):
  // there, as with the stiff joints, a cut cannot be told from a joint by its bend.
  const bool nothing_bends = std::all_of (partials.begin (), partials.end (),
                                          [] (const PartialStructure& partial) { return partial.all_stiff; });
  // Measured with Step II's noise, a bend must hold over a few frames: the angle's 5% tails are
  // trimmed and it is read through a running median; measured exactly, every frame counts.
  const bool exact = measuredExactly (intervals_);
  std::vector<int> limb (global.size ());
  std::transform (global.begin (), global.end (), limb.begin (), [] (const GlobalJoint& g) { return g.track; });
  const int straight = nothing_bends ? 0
                                     : removeStraightJoints (tracks, limb, structure.is_tip, parent, minimum_articulation_,
                                                             exact ? 0.0 : 0.05, kDefaultStraightMeanAngle,
                                                             exact ? 1 : kDefaultBendMedianFrames);
  structure.short_bones_united = static_cast<int> (united.size ());
  structure.straight_joints_removed = straight;
  if (straight > 0 || !united.empty ())
    dropRemovedJoints (parent, tracks, structure);

  // Beyond the paper: a joint that a whole interval did not measure goes where the surface round
  // it carried it there, not where the fixed-length skeleton's smoothness alone would guess.
  const std::vector<std::vector<bool>> carried = carryJointsThroughUnmeasuredIntervals (intervals_, structure.is_tip, tracks);
  auto measured = std::make_shared<Skeleton> ();
  int tips = 0, joints = 0;
  for (int j = 0; j < static_cast<int> (parent.size ()); ++j)
    measured->joints.push_back ({j, structure.is_tip[j] ? "leaf_" + std::to_string (tips++) : "joint_" + std::to_string (joints++), parent[j]});
  for (int j = 0; j < static_cast<int> (parent.size ()); ++j)
    if (parent[j] >= 0)
      measured->bones.push_back ({parent[j], j, meanJointDistance (tracks, parent[j], j)});
  measured->positions = tracks;
  for (const AlignedInterval::ConstPtr& interval : intervals_)
    measured->intervals.push_back (interval->interval);
  reportProgress (progress_, "skeleton", 1, 2);

  // Fixed bone lengths (after de Aguiar et al. 2006); hidden joints inferred.
  BoneLengthOptimizer optimizer = bones_;
  optimizer.setInputSkeleton (measured);
  optimizer.optimize (structure.skeleton);
  structure.measured = *measured;
  structure.skeleton.inferred = optimizer.getInferred ();
  for (std::size_t f = 0; f < carried.size (); ++f)
    for (std::size_t j = 0; j < carried[f].size (); ++j)
      if (carried[f][j])
      {
        structure.skeleton.inferred[f][j] = true;
        ++structure.carried_positions;
      }
  structure.bone_fit_rms = optimizer.getResidualRms ();
  reportProgress (progress_, "skeleton", 2, 2);
}

}  // namespace kinematics
}  // namespace pcl
