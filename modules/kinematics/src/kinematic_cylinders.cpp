#include <pcl/kinematics/kinematics/kinematic_cylinders.h>

#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/kinematics/annulus_clustering.h>
#include <pcl/kinematics/kinematics/annulus_partition.h>

#include <algorithm>
#include <deque>

namespace pcl {
namespace kinematics {
namespace {

/** The sub-mesh of the vertices \a keep (faces with all three corners kept), and each of its
  * vertices' index in \a mesh. */
TriangleMesh
inducedSubMesh (const TriangleMesh& mesh, const std::vector<bool>& keep, std::vector<int>& global_of_local)
{
  std::vector<int> local_of_global (keep.size (), -1);
  global_of_local.clear ();
  for (std::size_t v = 0; v < keep.size (); ++v)
    if (keep[v])
    {
      local_of_global[v] = static_cast<int> (global_of_local.size ());
      global_of_local.push_back (static_cast<int> (v));
    }
  Vertices vertices (static_cast<Eigen::Index> (global_of_local.size ()), 3);
  for (std::size_t i = 0; i < global_of_local.size (); ++i)
    vertices.row (static_cast<Eigen::Index> (i)) = mesh.vertices ().row (global_of_local[i]);
  std::vector<Eigen::Vector3i> kept_faces;
  for (Eigen::Index f = 0; f < mesh.faces ().rows (); ++f)
  {
    const Eigen::Vector3i face = mesh.faces ().row (f).transpose ();
    if (keep[face[0]] && keep[face[1]] && keep[face[2]])
      kept_faces.emplace_back (local_of_global[face[0]], local_of_global[face[1]], local_of_global[face[2]]);
  }
  Faces faces (static_cast<Eigen::Index> (kept_faces.size ()), 3);
  for (std::size_t f = 0; f < kept_faces.size (); ++f)
    faces.row (static_cast<Eigen::Index> (f)) = kept_faces[f].transpose ();
  return TriangleMesh (std::move (vertices), std::move (faces));
}

/** Fraction of \a vertices that lie in more than one cone. */
double
overlapFraction (const std::vector<int>& vertices, const std::vector<int>& cone_cover)
{
  if (vertices.empty ())
    return 0.0;
  const auto shared = std::count_if (vertices.begin (), vertices.end (), [&] (int v) { return cone_cover[v] > 1; });
  return static_cast<double> (shared) / static_cast<double> (vertices.size ());
}

/** A cone or cylinder: its areas (indices into IntervalSegmentation::areas, from the leaf
  * outward) and the annulus width its extensions use. */
struct Chain
{
  std::vector<int> areas;
  double width = 0.0;
};

/** An extension of a chain into the undefined area (section 6.2.2, Fig. 14). */
struct Extension
{
  int chain = -1;
  Cone annuli;  // vertex indices of the whole reference mesh
};

/** Section 6.2.2: the annuli of the undefined area (\a sub, whose vertex i is reference vertex
  * global_of_local[i]) grown from the undefined vertices next to \a outer, the outermost area
  * of a chain; empty when the chain does not touch the undefined area. */
Cone
extendChain (const TriangleMesh& reference, const TriangleMesh& sub, const std::vector<int>& local_of_global,
             const std::vector<int>& global_of_local, const std::vector<int>& outer, double width,
             int min_piece_vertices)
{
  const MeshTopology& topology = reference.topology ();
  std::vector<int> seeds;
  for (int v : outer)
    for (int i = topology.neighborOffsets ()[v]; i < topology.neighborOffsets ()[v + 1]; ++i)
    {
      const int w = topology.neighbors ()[i];
      if (local_of_global[w] >= 0)
        seeds.push_back (local_of_global[w]);
    }
  std::sort (seeds.begin (), seeds.end ());
  seeds.erase (std::unique (seeds.begin (), seeds.end ()), seeds.end ());
  if (seeds.empty ())
    return {};
  // Where a chain touches the undefined area in several places, it is extended from the
  // longest stretch of border: the annuli of one extension must stay one generalized cylinder.
  std::vector<std::vector<int>> pieces = connectedPieces (sub, seeds);
  const auto largest = std::max_element (pieces.begin (), pieces.end (),
                                         [] (const auto& a, const auto& b) { return a.size () < b.size (); });
  GeodesicDistance geodesic (sub, GeodesicMethod::FastMarching);
  Eigen::VectorXd distances;
  geodesic.compute (*largest, distances);
  Cone local = partitionCone (sub, distances, largest->front (), width, min_piece_vertices);
  Cone extension;
  extension.width = width;
  extension.ends_at_branch = local.ends_at_branch;
  extension.leaf_vertex = global_of_local[local.leaf_vertex];
  for (const std::vector<int>& annulus : local.annuli)
  {
    std::vector<int> global;
    for (int v : annulus)
      global.push_back (global_of_local[v]);
    std::sort (global.begin (), global.end ());
    extension.annuli.push_back (std::move (global));
  }
  return extension;
}

/** Labels every vertex with one area (a non-rigid one before a rigid one where areas overlap),
  * then gives each vertex no area reached the label of its nearest labelled neighbour along
  * mesh edges. */
std::vector<int>
labelVertices (const TriangleMesh& reference, const std::vector<SurfaceArea>& areas)
{
  std::vector<int> labels (static_cast<std::size_t> (reference.vertexCount ()), -1);
  std::vector<bool> labelled_non_rigid (labels.size (), false);
  for (const SurfaceArea& area : areas)
    labelArea (area.vertices, area.label, area.kind == AreaKind::NonRigid, labels, labelled_non_rigid);
  const MeshTopology& topology = reference.topology ();
  std::deque<int> queue;
  for (int v = 0; v < reference.vertexCount (); ++v)
    if (labels[v] >= 0)
      queue.push_back (v);
  while (!queue.empty ())
  {
    const int v = queue.front ();
    queue.pop_front ();
    for (int i = topology.neighborOffsets ()[v]; i < topology.neighborOffsets ()[v + 1]; ++i)
    {
      const int w = topology.neighbors ()[i];
      if (labels[w] < 0)
      {
        labels[w] = labels[v];
        queue.push_back (w);
      }
    }
  }
  return labels;
}

}  // namespace

IntervalSegmentation
growKinematicCylinders (const AlignedInterval& interval, const IntervalCones& cones,
                        const CylinderSettings& settings)
{
  const TriangleMesh& reference = interval.referenceMesh ();
  const int n = reference.vertexCount ();
  IntervalSegmentation segmentation;
  segmentation.interval = interval.interval;
  segmentation.reference_frame = interval.reference_frame;

  // Section 6.2.1: how many cones cover each vertex.
  std::vector<int> cone_cover (static_cast<std::size_t> (n), 0);
  for (const KinematicCone& cone : cones.cones)
    for (const std::vector<int>& annulus : cone.cone.annuli)
      for (int v : annulus)
        ++cone_cover[v];

  // Section 6.2.2: each cone keeps its areas up to its first overlapping rigid area; that area
  // and everything beyond it (the trunk the cone ran into) becomes undefined. The leaf's own
  // area always stays.
  std::vector<Chain> chains;
  std::vector<bool> defined (static_cast<std::size_t> (n), false);
  for (std::size_t c = 0; c < cones.cones.size (); ++c)
  {
    const KinematicCone& cone = cones.cones[c];
    Chain chain;
    chain.width = cone.cone.width;
    for (std::size_t a = 0; a < cone.areas.size (); ++a)
    {
      const ConeArea& source = cone.areas[a];
      if (a > 0 && source.kind == AreaKind::Rigid
          && overlapFraction (source.vertices, cone_cover) > settings.overlap_fraction)
        break;
      SurfaceArea area;
      area.label = static_cast<int> (segmentation.areas.size ());
      area.kind = source.kind;
      area.chain_kind = ChainKind::Cone;
      area.chain = static_cast<int> (c);
      area.vertices = source.vertices;
      for (int v : area.vertices)
        defined[v] = true;
      chain.areas.push_back (area.label);
      segmentation.areas.push_back (std::move (area));
    }
    chains.push_back (std::move (chain));
  }

  // Sections 6.2.3-6.2.4: grow cylinders until nothing undefined is left or nothing can grow.
  const double floor_per_vertex = settings.noise_floor * reference.boundingBoxDiagonal ();
  const std::vector<std::pair<int, int>> pairs = motionFramePairs (
      interval.frames.size (), settings.frame_step,
      settings.compare_with_reference ? interval.reference_frame - interval.interval.begin : -1);
  while (std::find (defined.begin (), defined.end (), false) != defined.end ())
  {
    std::vector<bool> undefined (defined.size ());
    std::transform (defined.begin (), defined.end (), undefined.begin (), [] (bool d) { return !d; });
    std::vector<int> global_of_local;
    const TriangleMesh sub = inducedSubMesh (reference, undefined, global_of_local);
    std::vector<int> local_of_global (static_cast<std::size_t> (n), -1);
    for (std::size_t i = 0; i < global_of_local.size (); ++i)
      local_of_global[global_of_local[i]] = static_cast<int> (i);

    // Section 6.2.3: the extension of widest geodesic range holds the longest, most probable bone.
    Extension best;
    for (std::size_t c = 0; c < chains.size (); ++c)
    {
      if (chains[c].areas.empty ())
        continue;
      const std::vector<int>& outer = segmentation.areas[chains[c].areas.back ()].vertices;
      Cone extension = extendChain (reference, sub, local_of_global, global_of_local, outer,
                                    chains[c].width, settings.min_piece_vertices);
      if (extension.annulusCount () > best.annuli.annulusCount ())
        best = {static_cast<int> (c), std::move (extension)};
    }
    // One annulus cannot be clustered (eq. 12 compares neighbours); such leftovers (crumbs
    // between the chains, a cap of the trunk) join their nearest area below instead of
    // becoming a cylinder whose one-area motion is fitted to a handful of vertices.
    if (best.chain < 0 || best.annuli.annulusCount () < 2)
      break;

    // Clustered like a cone (6.1.2.3); A^0 of a cylinder borders the chain it extends.
    AnnulusMotion motion (interval.frames, best.annuli, settings.fit_method, floor_per_vertex, pairs);
    const std::vector<AnnulusRange> clusters = clusterAnnuli (motion, settings.theta_r, settings.symmetric_seed, nullptr);
    int next_label = static_cast<int> (segmentation.areas.size ());
    const std::vector<ConeArea> areas
        = areasFromFlags (nonRigidFlags (clusters, best.annuli.annulusCount ()), best.annuli, next_label);
    Chain cylinder;
    cylinder.width = best.annuli.width;
    for (const ConeArea& source : areas)
    {
      SurfaceArea area;
      area.label = source.label;
      area.kind = source.kind;
      area.chain_kind = ChainKind::Cylinder;
      area.chain = static_cast<int> (chains.size ());
      area.vertices = source.vertices;
      for (int v : area.vertices)
        defined[v] = true;
      cylinder.areas.push_back (area.label);
      segmentation.areas.push_back (std::move (area));
    }
    chains.push_back (std::move (cylinder));
    ++segmentation.cylinder_count;
  }
  segmentation.labels = labelVertices (reference, segmentation.areas);
  // What no cone or cylinder reached now belongs to the area that labelled it.
  for (int v = 0; v < n; ++v)
    if (!defined[v] && segmentation.labels[v] >= 0)
      segmentation.areas[segmentation.labels[v]].vertices.push_back (v);
  for (SurfaceArea& area : segmentation.areas)
    std::sort (area.vertices.begin (), area.vertices.end ());
  return segmentation;
}

}  // namespace kinematics
}  // namespace pcl
