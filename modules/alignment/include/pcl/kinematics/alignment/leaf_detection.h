#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A local maximum of mu found by LeafDetector. */
struct LeafCandidate
{
  /** \brief The vertex. */
  int vertex = -1;
  /** \brief Normalised mu at the vertex (normalizeMu, per component, in [0, 1)). */
  double mu = 0.0;
  /** \brief Topographic prominence of the maximum in normalised mu: how far mu must descend
    * from it, along the surface, before a higher maximum can be reached (the 0-dimensional
    * persistence of the superlevel sets); for the highest maximum of a component, its height
    * above the component's lowest mu.
    */
  double prominence = 0.0;
  /** \brief Normal n of the tip used by eq. (3): the unit vector from the area-weighted
    * centroid of the leaf's geodesic ball (LeafDetector's radius) to the leaf (set by
    * LeafDetector::detect; zero from muMaxima). At a tip this is the outward surface
    * direction; unlike the single vertex normal it does not turn when the maximum moves from
    * one side of a rounded tip to the other, or with the noise of the surface.
    */
  Eigen::Vector3d normal = Eigen::Vector3d::Zero ();
};

/** \brief Leaf detection (Mukasa et al. 2014, section 5.1): leaves are the tips of the
  * extremities, local maxima of mu.
  *
  * "Local" is defined so that noise and small bumps do not make leaves: a vertex is a leaf
  * when (a) mu there is the largest within the geodesic ball of radius getRadius () x
  * sqrt (area of its connected component) around it (computed with
  * GeodesicDistance::computeWithin), and (b) its topographic prominence (LeafCandidate) is at
  * least getMinimumProminence () in normalised mu (normalizeMu). The prominence removes the
  * ripples that noise adds on top of mu; the radius removes a second maximum on the same
  * extremity (a wide tip with two bumps).
  *
  * With the defaults, the generated bodies (tests/alignment) give one leaf per tip of their
  * ground-truth skeleton in every frame tested: human 5 (head, hands, feet), quadruped 6 (feet,
  * head, tail), octopus 9 (the 8 arm tips and the top of the mantle, which is a tip of its
  * skeleton too), snake 2; the real crane capture gives 5.
  *
  * \code
  * pcl::kinematics::LeafDetector detector;
  * std::vector<pcl::kinematics::LeafCandidate> leaves;
  * detector.detect (mesh, mu, leaves);   // mu of Eq. (1), e.g. TopologySegmenter::getMu ()
  * \endcode
  */
class LeafDetector
{
public:
  using Ptr = std::shared_ptr<LeafDetector>;
  using ConstPtr = std::shared_ptr<const LeafDetector>;

  /** \brief Radius of the neighbourhood a leaf must dominate, as a fraction of the square
    * root of its component's area (default 0.1: about a hand's length on a human).
    * \throws KinematicsException unless finite and >= 0.
    */
  void
  setRadius (double fraction);

  /** \brief Neighbourhood radius (fraction of sqrt (area), default 0.1). */
  double
  getRadius () const { return radius_; }

  /** \brief Smallest prominence of a leaf in normalised mu (default 0.03).
    * \throws KinematicsException unless finite and >= 0.
    */
  void
  setMinimumProminence (double prominence);

  /** \brief Smallest prominence of a leaf (default 0.03). */
  double
  getMinimumProminence () const { return minimum_prominence_; }

  /** \brief The leaves of \a mesh given its mu (not normalised; any positive scale), highest
    * mu first.
    * \throws KinematicsException when the mesh is empty or \a mu has the wrong size or a value
    * that is not finite.
    */
  void
  detect (const TriangleMesh& mesh, const Eigen::VectorXd& mu, std::vector<LeafCandidate>& leaves) const;

private:
  double radius_ = 0.1;
  double minimum_prominence_ = 0.03;
};

/** \brief Every local maximum of \a normalized_mu over the one-ring adjacency of \a mesh with
  * its topographic prominence (see LeafCandidate), by one sweep of the vertices in decreasing
  * mu order with a union-find (ties broken by the vertex index).
  */
std::vector<LeafCandidate>
muMaxima (const TriangleMesh& mesh, const Eigen::VectorXd& normalized_mu);

/** \brief One leaf tracked through consecutive frames. */
struct LeafTrack
{
  /** \brief vertices[i]: the leaf's vertex in the i-th frame given to trackLeaves. */
  std::vector<int> vertices;
  /** \brief The first frame (index into the given frames) where it was not found, or -1 when
    * it was tracked through all of them.
    */
  int lost_at = -1;
  /** \brief The frames (indices into the given frames) it was bridged over: where no
    * candidate matched it, its vertex is the vertex nearest to its predicted position (see
    * trackLeaves).
    */
  std::vector<int> bridged;
};

/** \brief Eq. (3): tracks \a leaves[0] frame to frame through \a frames by mutual nearest
  * neighbours in Euclidean space between L(t) and L(t+1), with agreeing normals
  * (n(t) . n(t+1) > 0), propagated from the first frame.
  *
  * Beyond the paper, in two ways:
  * - The mutual matching is repeated on the tracks and candidates that it left unpaired, until
  *   a round pairs none. A tip that moves farther in one frame than to another tip (a hand
  *   leaving the head it touched) has that other tip's candidate as its nearest; the first
  *   round, the paper's, gives that candidate to the other tip and leaves this one unmatched,
  *   although its own candidate is still free.
  * - A track that finds no match is bridged for up to \a max_bridged frames in a row: its
  *   vertex in the next frame is the one nearest to where its vertex in this frame moves with
  *   the tip's last matched velocity (the frame rate is high, so a tip moves little and
  *   smoothly), and the next frame's candidates are tried again from there. A tip's maximum of
  *   mu often jumps for a few frames to the other end of its extremity (heel to toe, the top
  *   of the head to its back), where the normal of eq. (3) points the other way; the paper
  *   then drops the leaf, and the whole limb, for the interval.
  * \param[in] frames the meshes of consecutive frames
  * \param[in] leaves leaves[t]: the leaf vertices of frames[t] (their candidates)
  * \param[in] normals normals[t][k]: the normal n of leaves[t][k]; empty: the vertex normals
  * \param[in] max_bridged longest run of frames a track is bridged over (0: the paper's
  *            tracking, lost at the first frame without a match)
  * \return one track per leaf of the first frame (lost ones included, see LeafTrack::lost_at)
  * \throws KinematicsException when the sizes disagree, a vertex is out of range or
  * \a max_bridged is negative.
  */
std::vector<LeafTrack>
trackLeaves (const std::vector<const TriangleMesh*>& frames, const std::vector<std::vector<int>>& leaves,
             const std::vector<std::vector<Eigen::Vector3d>>& normals = {}, int max_bridged = 0);

}  // namespace kinematics
}  // namespace pcl
