#include <pcl/kinematics/alignment/rotation_fit.h>

#include <cmath>
#include <limits>
#include <utility>

namespace pcl {
namespace kinematics {
namespace {

/** Off-diagonal mass, relative to the whole, below which the Jacobi sweeps stop: the
  * eigenvectors are then exact to about this relative accuracy, far below what the ARAP
  * energy (second order in a rotation error) can see.
  */
constexpr double kJacobiTolerance = 1e-13;
/** Cyclic Jacobi on a 3x3 symmetric matrix converges quadratically; more sweeps than this
  * only happen with non-finite input.
  */
constexpr int kMaxJacobiSweeps = 12;

/** One Jacobi rotation in the (p, q) plane that zeroes a(p, q), accumulated into u
  * (a <- J^T a J, u <- u J; Golub & Van Loan, symmetric Schur decomposition).
  */
inline void
jacobiRotate (Eigen::Matrix3d& a, Eigen::Matrix3d& u, int p, int q)
{
  const double apq = a (p, q);
  if (apq == 0.0)
    return;
  const int r = 3 - p - q;
  const double theta = (a (q, q) - a (p, p)) / (2.0 * apq);
  // t = tan of the rotation angle, the smaller root of t^2 + 2 theta t - 1 = 0.
  const double t = std::abs (theta) > 1e150
                       ? 0.5 / theta
                       : std::copysign (1.0, theta) / (std::abs (theta) + std::sqrt (theta * theta + 1.0));
  const double c = 1.0 / std::sqrt (t * t + 1.0);
  const double s = t * c;
  a (p, p) -= t * apq;
  a (q, q) += t * apq;
  a (p, q) = a (q, p) = 0.0;
  const double arp = a (r, p);
  const double arq = a (r, q);
  a (r, p) = a (p, r) = c * arp - s * arq;
  a (r, q) = a (q, r) = s * arp + c * arq;
  for (int i = 0; i < 3; ++i)
  {
    const double up = u (i, p);
    const double uq = u (i, q);
    u (i, p) = c * up - s * uq;
    u (i, q) = s * up + c * uq;
  }
}

/** Givens rotation of rows p and q of b that zeroes b(q, p), accumulated into v so that
  * v * b stays invariant.
  */
inline void
givensZero (Eigen::Matrix3d& b, Eigen::Matrix3d& v, int p, int q)
{
  const double x = b (p, p);
  const double y = b (q, p);
  const double r2 = x * x + y * y;
  if (r2 == 0.0)
    return;
  const double inv = 1.0 / std::sqrt (r2);
  const double c = x * inv;
  const double s = y * inv;
  for (int k = 0; k < 3; ++k)
  {
    const double bp = b (p, k);
    const double bq = b (q, k);
    b (p, k) = c * bp + s * bq;
    b (q, k) = -s * bp + c * bq;
  }
  for (int k = 0; k < 3; ++k)
  {
    const double vp = v (k, p);
    const double vq = v (k, q);
    v (k, p) = c * vp + s * vq;
    v (k, q) = -s * vp + c * vq;
  }
}

/** Swaps eigenpairs i and j, negating one column so that u stays a rotation. */
inline void
swapColumns (Eigen::Vector3d& d, Eigen::Matrix3d& u, int i, int j)
{
  std::swap (d (i), d (j));
  u.col (i).swap (u.col (j));
  u.col (j) = -u.col (j);
}

}  // namespace

SignedSvd3
computeSignedSvd3 (const Eigen::Matrix3d& a, const Eigen::Matrix3d& u_guess)
{
  SignedSvd3 svd;
  // A positive scale changes neither U nor V; it keeps a * a^T clear of overflow/underflow.
  const double scale = a.cwiseAbs ().maxCoeff ();
  if (!(scale > 0.0) || !std::isfinite (scale))
  {
    svd.u.setIdentity ();
    svd.v.setIdentity ();
    svd.singular_values.setZero ();
    if (!std::isfinite (scale))
      svd.singular_values.setConstant (std::numeric_limits<double>::quiet_NaN ());
    return svd;
  }
  const Eigen::Matrix3d m = a / scale;

  // Eigenvectors of m m^T = U Sigma^2 U^T, starting from the guess.
  Eigen::Matrix3d& u = svd.u;
  u = u_guess;
  Eigen::Matrix3d g = u.transpose () * (m * m.transpose ()) * u;
  const double total = g.squaredNorm ();
  for (int sweep = 0; sweep < kMaxJacobiSweeps; ++sweep)
  {
    const double off = g (0, 1) * g (0, 1) + g (0, 2) * g (0, 2) + g (1, 2) * g (1, 2);
    if (off <= kJacobiTolerance * kJacobiTolerance * total)
      break;
    jacobiRotate (g, u, 0, 1);
    jacobiRotate (g, u, 0, 2);
    jacobiRotate (g, u, 1, 2);
  }
  Eigen::Vector3d d (g (0, 0), g (1, 1), g (2, 2));
  if (d (0) < d (1))
    swapColumns (d, u, 0, 1);
  if (d (0) < d (2))
    swapColumns (d, u, 0, 2);
  if (d (1) < d (2))
    swapColumns (d, u, 1, 2);

  // m^T U = V Sigma: a QR by Givens rotations gives V (a rotation) and the signed Sigma
  // (the last diagonal entry takes the sign of det m; rank deficiency is harmless).
  Eigen::Matrix3d b = m.transpose () * u;
  svd.v.setIdentity ();
  givensZero (b, svd.v, 0, 1);
  givensZero (b, svd.v, 0, 2);
  givensZero (b, svd.v, 1, 2);
  svd.singular_values = b.diagonal () * scale;
  return svd;
}

Eigen::Matrix3d
fitRotation (const Eigen::Matrix3d& covariance, const Eigen::Matrix3d& u_guess)
{
  const SignedSvd3 svd = computeSignedSvd3 (covariance, u_guess);
  return svd.v * svd.u.transpose ();
}

}  // namespace kinematics
}  // namespace pcl
