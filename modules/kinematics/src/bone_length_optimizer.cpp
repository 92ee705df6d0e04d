#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/kinematics/bone_length_optimizer.h>

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <ceres/sphere_manifold.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace kinematics {
namespace {

/** For each joint, the joints from the root's child down to it: the bones whose directions
  * and lengths place it. */
std::vector<std::vector<int>>
pathsFromRoot (const Skeleton& skeleton)
{
  std::vector<std::vector<int>> paths (skeleton.jointCount ());
  for (int j = 0; j < skeleton.jointCount (); ++j)
  {
    for (int k = j; skeleton.joints[k].parent >= 0; k = skeleton.joints[k].parent)
      paths[j].push_back (k);
    std::reverse (paths[j].begin (), paths[j].end ());
  }
  return paths;
}

/** The measured position of joint j minus the one the fixed-length skeleton gives it:
  * root + sum over the bones on its path of length x direction. Parameter blocks: the root
  * (3), then (length (1), direction (3)) per bone of the path. */
struct JointResidual
{
  Eigen::Vector3d measured;
  int bones;

  template <typename T>
  bool
  operator() (T const* const* parameters, T* residual) const
  {
    T position[3] = {parameters[0][0], parameters[0][1], parameters[0][2]};
    for (int b = 0; b < bones; ++b)
    {
      const T length = parameters[1 + 2 * b][0];
      const T* direction = parameters[2 + 2 * b];
      for (int c = 0; c < 3; ++c)
        position[c] += length * direction[c];
    }
    for (int c = 0; c < 3; ++c)
      residual[c] = position[c] - T (measured[c]);
    return true;
  }
};

/** How much a bone's turning changes over three consecutive frames (its angular acceleration,
  * weighted): smooth motion costs little, so a direction missing in a few frames is filled by
  * a smooth continuation of the frames around it rather than held still. */
struct TurnChangeResidual
{
  double weight;

  template <typename T>
  bool
  operator() (const T* before, const T* now, const T* after, T* residual) const
  {
    for (int c = 0; c < 3; ++c)
      residual[c] = T (weight) * (after[c] - T (2) * now[c] + before[c]);
    return true;
  }
};

}  // namespace

void
BoneLengthOptimizer::optimize (Skeleton& output)
{
  if (!input_)
    throw KinematicsException ("bone-length optimisation without an input skeleton");
  const Skeleton& input = *input_;
  input.validate ();
  const int frames = input.frameCount ();
  const int joints = input.jointCount ();
  const int root = input.root ();
  if (frames == 0 || root < 0)
    throw KinematicsException ("bone-length optimisation needs at least one frame and a root");

  // Every joint needs a measurement somewhere, and its mean position for the fallbacks below.
  std::vector<Eigen::Vector3d> mean (joints, Eigen::Vector3d::Zero ());
  for (int j = 0; j < joints; ++j)
  {
    int count = 0;
    for (int f = 0; f < frames; ++f)
      if (input.positions[f][j])
      {
        mean[j] += *input.positions[f][j];
        ++count;
      }
    if (count == 0)
      throw KinematicsException ("joint " + std::to_string (j) + " ('" + input.joints[j].name +
                                 "') is not measured in any frame");
    mean[j] /= count;
  }

  // Start: each bone's median measured length, each frame's measured directions (carried over
  // from the nearest frame where a joint is missing), the measured root.
  std::vector<double> length (joints, 0.0);
  std::vector<std::vector<Eigen::Vector3d>> direction (frames, std::vector<Eigen::Vector3d> (joints, Eigen::Vector3d::UnitX ()));
  for (int j = 0; j < joints; ++j)
  {
    const int p = input.joints[j].parent;
    if (p < 0)
      continue;
    std::vector<double> measured_lengths;
    std::vector<int> known_frames;
    for (int f = 0; f < frames; ++f)
      if (input.positions[f][j] && input.positions[f][p])
      {
        const Eigen::Vector3d offset = *input.positions[f][j] - *input.positions[f][p];
        if (offset.norm () > 0.0)
        {
          measured_lengths.push_back (offset.norm ());
          direction[f][j] = offset.normalized ();
          known_frames.push_back (f);
        }
      }
    const Eigen::Vector3d mean_offset = mean[j] - mean[p];
    length[j] = measured_lengths.empty () ? mean_offset.norm () : median (measured_lengths);
    for (int f = 0; f < frames; ++f)
    {
      if (std::binary_search (known_frames.begin (), known_frames.end (), f))
        continue;
      if (known_frames.empty ())
      {
        direction[f][j] = mean_offset.norm () > 0.0 ? mean_offset.normalized () : Eigen::Vector3d::UnitX ();
        continue;
      }
      const auto next = std::lower_bound (known_frames.begin (), known_frames.end (), f);
      const int nearest = next == known_frames.end () ? known_frames.back ()
                          : next == known_frames.begin () || *next - f < f - *(next - 1) ? *next
                                                                                         : *(next - 1);
      direction[f][j] = direction[nearest][j];
    }
  }
  const std::vector<std::vector<int>> paths = pathsFromRoot (input);
  std::vector<Eigen::Vector3d> root_position (frames);
  for (int f = 0; f < frames; ++f)
  {
    root_position[f] = input.positions[f][root] ? *input.positions[f][root] : (f > 0 ? root_position[f - 1] : mean[root]);
    if (!input.positions[f][root])
      for (int j = 0; j < joints; ++j)
        if (input.positions[f][j])
        {
          // Place the root so that the first measured joint sits where it was measured.
          Eigen::Vector3d offset = Eigen::Vector3d::Zero ();
          for (int b : paths[j])
            offset += length[b] * direction[f][b];
          root_position[f] = *input.positions[f][j] - offset;
          break;
        }
  }

  double mean_length = 0.0;
  for (int j = 0; j < joints; ++j)
    mean_length += length[j] / std::max (1, joints - 1);

  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem (problem_options);
  ceres::SphereManifold<3> unit_sphere;
  int residual_count = 0;
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < joints; ++j)
    {
      if (!input.positions[f][j])
        continue;
      auto* cost = new ceres::DynamicAutoDiffCostFunction<JointResidual, 4> (
          new JointResidual{*input.positions[f][j], static_cast<int> (paths[j].size ())});
      std::vector<double*> blocks{root_position[f].data ()};
      cost->AddParameterBlock (3);
      for (int b : paths[j])
      {
        cost->AddParameterBlock (1);
        cost->AddParameterBlock (3);
        blocks.push_back (&length[b]);
        blocks.push_back (direction[f][b].data ());
      }
      cost->SetNumResiduals (3);
      problem.AddResidualBlock (cost, nullptr, blocks);
      ++residual_count;
    }
  const double turn_weight = smoothness_weight_ * mean_length;
  for (int j = 0; j < joints; ++j)
  {
    if (j == root)
      continue;
    for (int f = 1; f + 1 < frames; ++f)
      problem.AddResidualBlock (
          new ceres::AutoDiffCostFunction<TurnChangeResidual, 3, 3, 3, 3> (new TurnChangeResidual{turn_weight}),
          nullptr, direction[f - 1][j].data (), direction[f][j].data (), direction[f + 1][j].data ());
    for (int f = 0; f < frames; ++f)
      if (problem.HasParameterBlock (direction[f][j].data ()))
        problem.SetManifold (direction[f][j].data (), &unit_sphere);
    if (problem.HasParameterBlock (&length[j]))
      problem.SetParameterLowerBound (&length[j], 0, 0.0);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations_;
  options.num_threads = 2;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve (options, &problem, &summary);
  if (!summary.IsSolutionUsable ())
    throw KinematicsException ("bone-length optimisation failed: " + summary.message);

  // The result: the fixed-length skeleton of every frame.
  output = input;
  output.bones.clear ();
  for (int j = 0; j < joints; ++j)
    if (j != root)
      output.bones.push_back ({input.joints[j].parent, j, length[j]});
  inferred_.assign (frames, std::vector<bool> (joints, false));
  double squared = 0.0;
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < joints; ++j)
    {
      Eigen::Vector3d position = root_position[f];
      for (int b : paths[j])
        position += length[b] * direction[f][b].normalized ();
      inferred_[f][j] = !input.positions[f][j];
      if (input.positions[f][j])
        squared += (position - *input.positions[f][j]).squaredNorm ();
      output.positions[f][j] = position;
    }
  residual_rms_ = std::sqrt (squared / std::max (1, residual_count));
}

}  // namespace kinematics
}  // namespace pcl
