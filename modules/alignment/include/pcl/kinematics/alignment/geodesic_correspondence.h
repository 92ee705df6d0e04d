#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <limits>
#include <memory>

namespace pcl {
namespace kinematics {

/** \brief Row-major N x L array of geodesic coordinates: row v holds the geodesic distances
  * of vertex v to the L leaves of its interval (Mukasa et al. 2014, eq. (4)).
  */
using GeodesicCoordinates = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/** \brief Vertex correspondence between two frames of an interval by nearest geodesic
  * coordinates (Mukasa et al. 2014, eqs. (5)-(6)): each source vertex (a reference-mesh
  * vertex) is matched to the target vertex whose geodesic coordinates are nearest in the
  * Euclidean norm of R^L.
  *
  * The search is exact: a FLANN single k-d tree (KDTreeSingleIndex, eps = 0) over the target
  * rows, built once per setInputTarget() and reused for every query; L can be any number of
  * leaves from 1 up. determineReciprocalCorrespondences() also builds a tree over the source
  * rows (once per setInputSource()) and keeps only mutual nearest neighbours.
  *
  * \code
  * pcl::kinematics::GeodesicCorrespondence correspondence;
  * correspondence.setInputSource (reference_coordinates);   // fixed for the interval
  * correspondence.setInputTarget (frame_coordinates);       // per frame
  * Eigen::VectorXi match;
  * Eigen::VectorXd distance;
  * correspondence.determineCorrespondences (match, distance);
  * \endcode
  */
class GeodesicCorrespondence
{
public:
  using Ptr = std::shared_ptr<GeodesicCorrespondence>;
  using ConstPtr = std::shared_ptr<const GeodesicCorrespondence>;

  /** \brief No source, no target yet. */
  GeodesicCorrespondence ();
  /** \brief Releases the trees. */
  ~GeodesicCorrespondence ();
  /** \brief Moves the coordinates and the trees. */
  GeodesicCorrespondence (GeodesicCorrespondence&& other) noexcept;
  /** \brief Moves the coordinates and the trees. */
  GeodesicCorrespondence&
  operator= (GeodesicCorrespondence&& other) noexcept;
  GeodesicCorrespondence (const GeodesicCorrespondence&) = delete;
  GeodesicCorrespondence&
  operator= (const GeodesicCorrespondence&) = delete;

  /** \brief Sets the query rows (one per reference vertex).
    * \throws KinematicsException when there are no columns or a value is not finite.
    */
  void
  setInputSource (GeodesicCoordinates source);

  /** \brief The query rows. */
  const GeodesicCoordinates&
  getInputSource () const { return source_; }

  /** \brief Sets the rows searched (one per vertex of the target frame); the k-d tree over
    * them is built on the next search.
    * \throws KinematicsException when there are no rows or columns or a value is not finite.
    */
  void
  setInputTarget (GeodesicCoordinates target);

  /** \brief The searched rows. */
  const GeodesicCoordinates&
  getInputTarget () const { return target_; }

  /** \brief Sets the largest number of points in a k-d tree leaf (default 10, FLANN's).
    * Affects speed only, never the result. Applies to trees built afterwards.
    * \throws KinematicsException when below 1.
    */
  void
  setMaxLeafSize (int size);

  /** \brief The largest number of points in a k-d tree leaf (default 10). */
  int
  getMaxLeafSize () const { return max_leaf_size_; }

  /** \brief Eq. (5): for each source row s the target row t(s) nearest to it, with the
    * distance of eq. (6), ||x(s) - x(t(s))||.
    * \param[out] indices t(s) for every source row, or -1 where the distance exceeds
    * \a max_distance
    * \param[out] distances the distance to the nearest target row (also where the index is -1)
    * \param[in] max_distance matches farther than this are rejected (default: none)
    * \throws KinematicsException when the source or the target is missing or their column
    * counts differ.
    */
  void
  determineCorrespondences (Eigen::VectorXi& indices, Eigen::VectorXd& distances,
                            double max_distance = std::numeric_limits<double>::infinity ());

  /** \brief As determineCorrespondences(), keeping only mutual nearest neighbours: t(s) is
    * kept when no other source row is strictly nearer to it than s; elsewhere the index is -1.
    * \param[out] indices t(s) where mutual (and within \a max_distance), else -1
    * \param[out] distances the forward distance ||x(s) - x(t(s))|| for every source row
    * \param[in] max_distance matches farther than this are rejected (default: none)
    * \throws KinematicsException as determineCorrespondences().
    */
  void determineReciprocalCorrespondences (Eigen::VectorXi& indices, Eigen::VectorXd& distances,
                                           double max_distance
                                           = std::numeric_limits<double>::infinity ());

  /** \brief Number of k-d trees built over target rows so far (one per setInputTarget()
    * that was searched, however many searches followed).
    */
  int
  getTargetTreeBuildCount () const { return target_tree_builds_; }

private:
  struct Tree;

  void
  checkInputs () const;

  /** The tree over the target rows, built on first use after setInputTarget(). */
  const Tree&
  targetTree ();

  GeodesicCoordinates source_;
  GeodesicCoordinates target_;
  int max_leaf_size_ = 10;
  int target_tree_builds_ = 0;
  std::unique_ptr<Tree> source_tree_;
  std::unique_ptr<Tree> target_tree_;
};

/** \brief Eq. (5) made robust to ambiguous coordinates: the points of a torso's or a limb's
  * cross-section lie at almost the same distances from every leaf, so nearest coordinates
  * alone let the match slide round the body from frame to frame. For each reference row v the
  * match is the frame row t that minimises
  *   |reference(v) - frame(t)|^2 / L + guess_weight |positions(t) - guess(v)|^2
  * (L leaves: the squared coordinate distance per leaf, plus the squared distance from where
  * the vertex is expected, e.g. its position in the neighbouring frame). Over all rows t, this
  * is one exact nearest-neighbour search in R^(L+3) among the rows (x / sqrt (L),
  * sqrt (guess_weight) p). With \a guess_weight 0 it is GeodesicCorrespondence's match.
  * \param[in] reference the reference vertices' geodesic coordinates (N x L)
  * \param[in] frame the target frame's geodesic coordinates (M x L)
  * \param[in] positions the target frame's vertex positions (M rows)
  * \param[in] guess where each reference vertex is expected in the target frame (N rows)
  * \param[in] guess_weight weight of the squared distance from the guess
  * \param[out] match the frame row of each reference row
  * \param[out] distance eq. (6) of each match, |reference(v) - frame(match(v))|
  * \throws KinematicsException on a size mismatch, a negative or non-finite weight, and as
  * GeodesicCorrespondence.
  */
void
matchNearGuess (const GeodesicCoordinates& reference, const GeodesicCoordinates& frame, const Vertices& positions,
                const Vertices& guess, double guess_weight, Eigen::VectorXi& match, Eigen::VectorXd& distance);

}  // namespace kinematics
}  // namespace pcl
