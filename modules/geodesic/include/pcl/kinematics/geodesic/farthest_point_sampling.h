#pragma once

#include <pcl/kinematics/geodesic/geodesic_distance.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Base vertices picked by geodesic farthest-point sampling, with what the sampling
  * computed on the way: the distance field of every base and the geodesic Voronoi cell of
  * every vertex.
  */
struct FarthestPointSamples
{
  /** \brief The base vertices, in the order they were picked. */
  std::vector<int> bases;
  /** \brief fields[k][v]: geodesic distance from bases[k] to v (kUnreachable across components). */
  std::vector<Eigen::VectorXd> fields;
  /** \brief Index into bases of the base nearest to each vertex (its Voronoi cell). */
  std::vector<int> cell_of;
};

/** \brief Geodesic farthest-point sampling of \a count bases spread over every connected
  * component in proportion to its area (at least one per component; all vertices of a
  * component with fewer vertices than its share).
  *
  * Each new base is the vertex farthest from all earlier bases of its component, so the K
  * distance fields it needs are the same K fields a sampled mu uses: no solve is done twice.
  */
FarthestPointSamples
sampleFarthestPoints (GeodesicDistance& geodesic, int count);

}  // namespace kinematics
}  // namespace pcl
