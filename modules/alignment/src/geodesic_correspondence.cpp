#include <pcl/kinematics/alignment/geodesic_correspondence.h>
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>
#include <utility>

namespace pcl {
namespace kinematics {

/** An exact k-d tree (eps = 0) over the rows of one coordinate array. FLANN reorders a copy
  * of the rows into tree order, so the tree does not depend on the array staying put.
  */
struct GeodesicCorrespondence::Tree
{
  Tree (const GeodesicCoordinates& rows, int max_leaf_size)
    : index (flann::Matrix<double> (const_cast<double*> (rows.data ()),
                                    static_cast<std::size_t> (rows.rows ()),
                                    static_cast<std::size_t> (rows.cols ())),
             flann::KDTreeSingleIndexParams (max_leaf_size, true))
  {
    index.buildIndex ();
  }

  /** Squared distance to and index of the row nearest to \a query (eq. (6) squared). */
  void
  nearest (const double* query, flann::KNNSimpleResultSet<double>& result, int& match,
           double& squared_distance) const
  {
    result.clear ();
    index.findNeighbors (result, query, params);
    std::size_t found = 0;
    result.copy (&found, &squared_distance, 1);
    match = static_cast<int> (found);
  }

  flann::KDTreeSingleIndex<flann::L2<double>> index;
  /** eps = 0: exact search (KDTreeSingleIndex ignores "checks"). */
  flann::SearchParams params{-1, 0.0f, true};
};

namespace {

void
checkCoordinates (const GeodesicCoordinates& coordinates, const char* which)
{
  if (coordinates.cols () < 1)
    throw KinematicsException (std::string ("GeodesicCorrespondence: the ") + which +
                               " coordinates have no columns (at least one leaf is needed)");
  for (Eigen::Index v = 0; v < coordinates.rows (); ++v)
    if (!coordinates.row (v).allFinite ())
      throw KinematicsException (std::string ("GeodesicCorrespondence: the ") + which +
                                 " coordinates of vertex " + std::to_string (v) +
                                 " are not finite");
}

}  // namespace

GeodesicCorrespondence::GeodesicCorrespondence () = default;
GeodesicCorrespondence::~GeodesicCorrespondence () = default;
GeodesicCorrespondence::GeodesicCorrespondence (GeodesicCorrespondence&& other) noexcept = default;
GeodesicCorrespondence&
GeodesicCorrespondence::operator= (GeodesicCorrespondence&& other) noexcept = default;

void
GeodesicCorrespondence::setInputSource (GeodesicCoordinates source)
{
  checkCoordinates (source, "source");
  source_ = std::move (source);
  source_tree_.reset ();
}

void
GeodesicCorrespondence::setInputTarget (GeodesicCoordinates target)
{
  checkCoordinates (target, "target");
  if (target.rows () < 1)
    throw KinematicsException ("GeodesicCorrespondence: the target has no vertices");
  target_ = std::move (target);
  target_tree_.reset ();
}

void
GeodesicCorrespondence::setMaxLeafSize (int size)
{
  if (size < 1)
    throw KinematicsException (
        "GeodesicCorrespondence: the k-d tree leaf size must be at least 1, not "
        + std::to_string (size));
  max_leaf_size_ = size;
}

void
GeodesicCorrespondence::checkInputs () const
{
  if (target_.rows () == 0)
    throw KinematicsException ("GeodesicCorrespondence: no target (call setInputTarget first)");
  if (source_.cols () == 0)
    throw KinematicsException ("GeodesicCorrespondence: no source (call setInputSource first)");
  if (source_.cols () != target_.cols ())
    throw KinematicsException (
        "GeodesicCorrespondence: the source has " + std::to_string (source_.cols ())
        + " geodesic coordinates per vertex, the target " + std::to_string (target_.cols ())
        + " (the leaf counts must agree)");
}

const GeodesicCorrespondence::Tree&
GeodesicCorrespondence::targetTree ()
{
  if (!target_tree_)
  {
    target_tree_ = std::make_unique<Tree> (target_, max_leaf_size_);
    ++target_tree_builds_;
  }
  return *target_tree_;
}

void
GeodesicCorrespondence::determineCorrespondences (Eigen::VectorXi& indices,
                                                  Eigen::VectorXd& distances, double max_distance)
{
  checkInputs ();
  const Tree& tree = targetTree ();
  const Eigen::Index n = source_.rows ();
  indices.resize (n);
  distances.resize (n);
  flann::KNNSimpleResultSet<double> result (1);
  for (Eigen::Index s = 0; s < n; ++s)
  {
    // Eq. (5): the target vertex of nearest geodesic coordinates; eq. (6) is its distance.
    int match = -1;
    double squared = 0.0;
    tree.nearest (source_.row (s).data (), result, match, squared);
    distances[s] = std::sqrt (squared);
    indices[s] = distances[s] <= max_distance ? match : -1;
  }
}

void
GeodesicCorrespondence::determineReciprocalCorrespondences (Eigen::VectorXi& indices,
                                                            Eigen::VectorXd& distances,
                                                            double max_distance)
{
  determineCorrespondences (indices, distances, max_distance);
  if (indices.size () == 0)
    return;
  if (!source_tree_)
    source_tree_ = std::make_unique<Tree> (source_, max_leaf_size_);
  flann::KNNSimpleResultSet<double> result (1);
  for (Eigen::Index s = 0; s < indices.size (); ++s)
  {
    if (indices[s] < 0)
      continue;
    int back = -1;
    double squared = 0.0;
    source_tree_->nearest (target_.row (indices[s]).data (), result, back, squared);
    // Mutual unless another source row is strictly nearer to the target (ties are mutual).
    if (back != static_cast<int> (s) && std::sqrt (squared) < distances[s])
      indices[s] = -1;
  }
}

// Eq. (5) with a motion prior: the joint search is explained in the header.
void
matchNearGuess (const GeodesicCoordinates& reference, const GeodesicCoordinates& frame, const Vertices& positions,
                const Vertices& guess, double guess_weight, Eigen::VectorXi& match, Eigen::VectorXd& distance)
{
  if (guess.rows () != reference.rows () || positions.rows () != frame.rows ())
    throw KinematicsException ("matchNearGuess: " + std::to_string (guess.rows ()) + " guesses for " +
                               std::to_string (reference.rows ()) + " reference rows, " +
                               std::to_string (positions.rows ()) + " positions for " +
                               std::to_string (frame.rows ()) + " frame rows");
  if (reference.cols () < 1 || reference.cols () != frame.cols ())
    throw KinematicsException ("matchNearGuess: " + std::to_string (reference.cols ()) +
                               " reference coordinates per vertex, " + std::to_string (frame.cols ()) +
                               " in the frame (one per leaf; the leaf counts must agree)");
  if (!(guess_weight >= 0.0) || !std::isfinite (guess_weight))
    throw KinematicsException ("matchNearGuess: the guess weight must be non-negative and finite");
  GeodesicCorrespondence correspondence;
  if (guess_weight == 0.0)
  {
    correspondence.setInputSource (reference);
    correspondence.setInputTarget (frame);
    correspondence.determineCorrespondences (match, distance);
    return;
  }
  const Eigen::Index leaves = reference.cols ();
  const double coordinate_scale = 1.0 / std::sqrt (static_cast<double> (leaves));
  const double position_scale = std::sqrt (guess_weight);
  const auto joined = [&] (const GeodesicCoordinates& x, const Vertices& p) {
    GeodesicCoordinates rows (x.rows (), leaves + 3);
    rows.leftCols (leaves) = coordinate_scale * x;
    rows.rightCols (3) = position_scale * p;
    return rows;
  };
  correspondence.setInputSource (joined (reference, guess));
  correspondence.setInputTarget (joined (frame, positions));
  Eigen::VectorXd joint_distance;
  correspondence.determineCorrespondences (match, joint_distance);
  distance.resize (reference.rows ());
  for (Eigen::Index v = 0; v < reference.rows (); ++v)
    distance[v] = (reference.row (v) - frame.row (match[v])).norm ();
}

}  // namespace kinematics
}  // namespace pcl
