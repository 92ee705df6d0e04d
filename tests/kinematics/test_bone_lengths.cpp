// Fixed bone lengths (section 6.3): noisy, partly hidden joint tracks of a generated body in,
// one length per bone and complete per-frame positions out.
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/bone_length_optimizer.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <gtest/gtest.h>

#include <iostream>
#include <random>

using namespace pcl::kinematics;

namespace {

Skeleton
groundTruth (const std::string& preset, int seed, int frames)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (frames);
  generator.setSeed (seed);
  generator.setFixedConnectivity (true);  // only the skeleton is used: the quickest surfaces
  synthetic::SyntheticSequence sequence;
  generator.generate (sequence);
  return sequence.ground_truth;
}

/** The truth with Gaussian noise of \a sigma on every position. */
Skeleton
measure (const Skeleton& truth, double sigma, std::mt19937& rng)
{
  std::normal_distribution<double> noise (0.0, sigma);
  Skeleton measured = truth;
  for (auto& frame : measured.positions)
    for (auto& position : frame)
      *position += Eigen::Vector3d (noise (rng), noise (rng), noise (rng));
  return measured;
}

/** The tip (leaf joint) that travels farthest over the sequence: the hardest to fill in. */
int
mostMovingTip (const Skeleton& skeleton)
{
  int best = -1;
  double longest = -1.0;
  for (int j = 0; j < skeleton.jointCount (); ++j)
  {
    if (skeleton.degree (j) != 1 || skeleton.joints[j].parent < 0)
      continue;
    double travel = 0.0;
    for (int f = 1; f < skeleton.frameCount (); ++f)
      travel += (*skeleton.positions[f][j] - *skeleton.positions[f - 1][j]).norm ();
    if (travel > longest)
    {
      longest = travel;
      best = j;
    }
  }
  return best;
}

}  // namespace

TEST (BoneLengthOptimizer, FixesLengthsAndDenoisesNoisyTracks)
{
  for (const char* preset : {"human", "quadruped"})
  {
    const Skeleton truth = groundTruth (preset, 4242, 30);
    const double diagonal = *truth.bbox_diagonal;
    std::mt19937 rng (17);
    const Skeleton measured = measure (truth, 0.005 * diagonal, rng);

    BoneLengthOptimizer optimizer;
    optimizer.setInputSkeleton (std::make_shared<Skeleton> (measured));
    Skeleton fixed;
    optimizer.optimize (fixed);
    ASSERT_NO_THROW (fixed.validate ());
    ASSERT_EQ (fixed.bones.size (), truth.bones.size ());

    double measured_error = 0.0, fixed_error = 0.0;
    int count = 0;
    for (int f = 0; f < truth.frameCount (); ++f)
    {
      for (const SkeletonBone& bone : fixed.bones)
        EXPECT_NEAR ((*fixed.positions[f][bone.child] - *fixed.positions[f][bone.parent]).norm (), bone.length,
                     1e-9 * diagonal);
      for (int j = 0; j < truth.jointCount (); ++j)
      {
        measured_error += (*measured.positions[f][j] - *truth.positions[f][j]).norm ();
        fixed_error += (*fixed.positions[f][j] - *truth.positions[f][j]).norm ();
        ++count;
      }
    }
    for (std::size_t b = 0; b < truth.bones.size (); ++b)
      EXPECT_NEAR (fixed.bones[b].length, truth.bones[b].length, 0.005 * diagonal) << preset << " bone " << b;
    // Fixed lengths take out part of the noise.
    EXPECT_LT (fixed_error, 0.85 * measured_error) << preset;
    std::cout << preset << ": mean joint error " << 100.0 * measured_error / count / diagonal << "% of the diagonal measured, "
              << 100.0 * fixed_error / count / diagonal << "% with fixed lengths\n";
    EXPECT_LT (optimizer.getResidualRms (), 0.01 * diagonal);
  }
}

TEST (BoneLengthOptimizer, InfersAHiddenTipFromTheNeighbouringFrames)
{
  const Skeleton truth = groundTruth ("human", 5151, 30);
  const double diagonal = *truth.bbox_diagonal;
  std::mt19937 rng (23);
  Skeleton measured = measure (truth, 0.002 * diagonal, rng);
  const int tip = mostMovingTip (truth);
  ASSERT_GE (tip, 0);
  for (int f = 12; f < 16; ++f)
    measured.positions[f][tip].reset ();  // hidden, as a hand in contact is

  BoneLengthOptimizer optimizer;
  optimizer.setInputSkeleton (std::make_shared<Skeleton> (measured));
  Skeleton fixed;
  optimizer.optimize (fixed);
  for (int f = 0; f < truth.frameCount (); ++f)
  {
    ASSERT_TRUE (fixed.positions[f][tip].has_value ());
    EXPECT_EQ (optimizer.getInferred ()[f][tip], f >= 12 && f < 16);
  }
  for (int f = 12; f < 16; ++f)
  {
    const double error = (*fixed.positions[f][tip] - *truth.positions[f][tip]).norm () / diagonal;
    EXPECT_LT (error, 0.02) << "frame " << f;
    std::cout << "hidden tip '" << truth.joints[tip].name << "' frame " << f << ": " << 100.0 * error << "% of the diagonal\n";
  }
}

TEST (BoneLengthOptimizer, RejectsAJointThatIsNeverMeasured)
{
  Skeleton skeleton;
  skeleton.joints = {{0, "root", -1}, {1, "a", 0}, {2, "b", 1}};
  skeleton.bones = {{0, 1, 1.0}, {1, 2, 1.0}};
  skeleton.positions = {{Eigen::Vector3d::Zero (), Eigen::Vector3d::UnitX (), std::nullopt},
                        {Eigen::Vector3d::Zero (), Eigen::Vector3d::UnitY (), std::nullopt}};
  BoneLengthOptimizer optimizer;
  optimizer.setInputSkeleton (std::make_shared<Skeleton> (skeleton));
  Skeleton fixed;
  EXPECT_THROW (optimizer.optimize (fixed), KinematicsException);
  BoneLengthOptimizer empty;
  EXPECT_THROW (empty.optimize (fixed), KinematicsException);
}
