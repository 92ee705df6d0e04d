#pragma once

#include <pcl/kinematics/common/skeleton.h>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Step III.iii's last step (paper section 6.3, after de Aguiar et al. 2006): one
  * length per bone for the whole sequence, and per-frame joint positions that keep those
  * lengths exactly while staying as close as possible to the measured joints.
  *
  * Every frame's skeleton is parameterised by its root position and one unit direction per
  * bone (p_child = p_parent + length x direction), so the lengths hold by construction; Ceres
  * minimises the squared distances to the measured positions, plus a small penalty on how
  * much each bone's turning changes from frame to frame (its angular acceleration). That
  * penalty is what fills
  * joints that were not measured in a frame (a tip hidden by contact, the paper's Fig. 22):
  * they follow the fixed-length skeleton of the neighbouring frames, and getInferred () marks
  * them.
  *
  * \code
  * pcl::kinematics::BoneLengthOptimizer optimizer;
  * optimizer.setInputSkeleton (measured);   // tree + centroids, null where unknown
  * pcl::kinematics::Skeleton fixed;
  * optimizer.optimize (fixed);
  * \endcode
  */
class BoneLengthOptimizer
{
public:
  using Ptr = std::shared_ptr<BoneLengthOptimizer>;
  using ConstPtr = std::shared_ptr<const BoneLengthOptimizer>;

  /** \brief The tree and the measured positions (positions[f][j] empty where unknown). Its
    * bone lengths are ignored: they are what is estimated.
    */
  void
  setInputSkeleton (const Skeleton::ConstPtr& skeleton) { input_ = skeleton; }

  /** \brief The input skeleton. */
  const Skeleton::ConstPtr&
  getInputSkeleton () const { return input_; }

  /** \brief Weight of the angular acceleration of bone directions, relative to the position
    * residuals in units of the mean bone length (default 0.05). Larger values smooth more.
    */
  void
  setSmoothnessWeight (double weight) { smoothness_weight_ = weight; }

  /** \brief Weight of the angular acceleration of bone directions. */
  double
  getSmoothnessWeight () const { return smoothness_weight_; }

  /** \brief Most solver iterations (default 100). */
  void
  setMaxIterations (int iterations) { max_iterations_ = iterations; }

  /** \brief Most solver iterations. */
  int
  getMaxIterations () const { return max_iterations_; }

  /** \brief Estimates the lengths and the positions.
    * \param[out] output the input's tree, one length per bone, a position for every joint in
    *            every frame
    * \throws KinematicsException when the input is invalid, has no frame, or a joint is never
    *         measured in any frame (nothing could place it).
    */
  void
  optimize (Skeleton& output);

  /** \brief inferred[f][j]: true where output.positions[f][j] had no measurement. */
  const std::vector<std::vector<bool>>&
  getInferred () const { return inferred_; }

  /** \brief Root-mean-square distance of the fixed-length skeleton from the measured joints. */
  double
  getResidualRms () const { return residual_rms_; }

private:
  Skeleton::ConstPtr input_;
  double smoothness_weight_ = 0.05;
  int max_iterations_ = 100;
  std::vector<std::vector<bool>> inferred_;
  double residual_rms_ = 0.0;
};

}  // namespace kinematics
}  // namespace pcl
