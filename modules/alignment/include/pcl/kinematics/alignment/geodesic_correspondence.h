#pragma once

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

  /** \brief The \a k target rows nearest to each source row, nearest first: the candidates
    * among which a caller can choose by other evidence where geodesic coordinates are
    * ambiguous (a torso's front and back lie at almost the same distances from every leaf).
    * \param[in] k candidates per source row (fewer when the target has fewer rows)
    * \param[out] indices source rows x min(k, target rows), row-major
    * \param[out] distances the distances of eq. (6) to those candidates
    * \throws KinematicsException as determineCorrespondences(), or when \a k < 1.
    */
  void
  determineCandidates (int k, Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& indices,
                       Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& distances);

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

}  // namespace kinematics
}  // namespace pcl
