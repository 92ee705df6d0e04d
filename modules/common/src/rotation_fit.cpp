#include <pcl/kinematics/common/rotation_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace pcl {
namespace kinematics {
namespace {

/** A Jacobi rotation is skipped when |g_pq| <= kJacobiTolerance * max (g_pp, g_qq): the
  * rotation fitted from the current U is then off by about that angle (with U rotated by e in
  * the (p, q) plane, R = V U^T is off by e (s_p - s_q) / s_p ~ |g_pq| / (s_p (s_p + s_q)),
  * whatever the gap between the singular values), far below what the ARAP energy, second
  * order in a rotation error, can see. Near-degenerate pairs, common in one-rings (s0 ~ s1),
  * therefore need no extra sweeps.
  */
constexpr double kJacobiTolerance = 1e-12;
/** Off-diagonal entries below this fraction of trace (g) are rounding noise (for example in
  * the null space of a rank-deficient covariance, where any rotation is as good).
  */
constexpr double kJacobiNoise = 1e-15;
/** Cyclic Jacobi on a 3x3 symmetric matrix converges quadratically; more sweeps than this
  * only happen with non-finite input.
  */
constexpr int kMaxJacobiSweeps = 12;

/** One Jacobi rotation in the (p, q) plane that zeroes g(p, q), accumulated into u
  * (g <- J^T g J, u <- u J; Golub & Van Loan, symmetric Schur decomposition), unless g(p, q)
  * is already negligible. Returns whether it rotated.
  */
inline bool
jacobiRotate (Eigen::Matrix3d& g, Eigen::Matrix3d& u, int p, int q, double noise)
{
  const double gpq = g (p, q);
  const double gpp = g (p, p);
  const double gqq = g (q, q);
  if (!(std::abs (gpq) > kJacobiTolerance * std::max (gpp, gqq) + noise))
    return false;
  const int r = 3 - p - q;
  // t = tan of the rotation angle, the smaller root of t^2 + 2 theta t - 1 = 0 with
  // theta = (g_qq - g_pp) / (2 g_pq), written without overflow for tiny g_pq.
  const double d = gqq - gpp;
  double t, c;
  if (std::abs (gpq) < 1e-4 * std::abs (d))
  {
    // Small angle (the usual case when the sweeps start from a good guess): the series of t
    // and cos to the orders below are exact in double precision for |t| < 1e-4.
    const double x = gpq / d;
    t = x * (1.0 - x * x);
    c = 1.0 - t * t * (0.5 - 0.375 * t * t);
  }
  else
  {
    t = 2.0 * gpq * std::copysign (1.0, d) / (std::abs (d) + std::sqrt (d * d + 4.0 * gpq * gpq));
    c = 1.0 / std::sqrt (t * t + 1.0);
  }
  const double s = t * c;
  g (p, p) = gpp - t * gpq;
  g (q, q) = gqq + t * gpq;
  g (p, q) = g (q, p) = 0.0;
  const double grp = g (r, p);
  const double grq = g (r, q);
  g (r, p) = g (p, r) = c * grp - s * grq;
  g (r, q) = g (q, r) = s * grp + c * grq;
  for (int i = 0; i < 3; ++i)
  {
    const double up = u (i, p);
    const double uq = u (i, q);
    u (i, p) = c * up - s * uq;
    u (i, q) = s * up + c * uq;
  }
  return true;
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
  const Eigen::Matrix3d m = a * (1.0 / scale);

  // Eigenvectors of m m^T = U Sigma^2 U^T, starting from the guess.
  Eigen::Matrix3d& u = svd.u;
  u = u_guess;
  Eigen::Matrix3d g = u.transpose () * (m * m.transpose ()) * u;
  const double noise = kJacobiNoise * g.trace ();
  for (int sweep = 0; sweep < kMaxJacobiSweeps; ++sweep)
  {
    const bool r01 = jacobiRotate (g, u, 0, 1, noise);
    const bool r02 = jacobiRotate (g, u, 0, 2, noise);
    const bool r12 = jacobiRotate (g, u, 1, 2, noise);
    if (!r01 && !r02 && !r12)
      break;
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

bool
refineRotation (const Eigen::Matrix3d& covariance, Eigen::Matrix3d& rotation)
{
  // Left perturbations R = cay (w) R_c: with M = R_c S, trace (R S) ~ trace (M) + g.w
  // - w^T H w / 2, g = axial part of M - M^T, H = trace (M) I - sym (M); Newton: w = H^-1 g.
  constexpr int kMaxNewtonSteps = 6;
  constexpr double kConvergedStep = 1e-10;  // rad, predicted error after the last step
  for (int step = 0; step < kMaxNewtonSteps; ++step)
  {
    const Eigen::Matrix3d m = rotation * covariance;
    const Eigen::Vector3d g (m (1, 2) - m (2, 1), m (2, 0) - m (0, 2), m (0, 1) - m (1, 0));
    const double trace = m.trace ();
    const double h00 = trace - m (0, 0), h11 = trace - m (1, 1), h22 = trace - m (2, 2);
    const double h01 = -0.5 * (m (0, 1) + m (1, 0));
    const double h02 = -0.5 * (m (0, 2) + m (2, 0));
    const double h12 = -0.5 * (m (1, 2) + m (2, 1));
    // Sylvester's criterion, relative to the scale so that a nearly singular H also fails.
    const double c00 = h11 * h22 - h12 * h12;
    const double c01 = h02 * h12 - h01 * h22;
    const double c02 = h01 * h12 - h02 * h11;
    const double det = h00 * c00 + h01 * c01 + h02 * c02;
    const double size = std::abs (h00) + std::abs (h11) + std::abs (h22);
    if (!(h00 > 0.0 && h00 * h11 - h01 * h01 > 0.0 && det > 1e-12 * size * size * size))
      return false;
    const double c11 = h00 * h22 - h02 * h02;
    const double c12 = h01 * h02 - h00 * h12;
    const double c22 = h00 * h11 - h01 * h01;
    const double inv = 1.0 / det;
    const Eigen::Vector3d w ((c00 * g[0] + c01 * g[1] + c02 * g[2]) * inv,
                             (c01 * g[0] + c11 * g[1] + c12 * g[2]) * inv,
                             (c02 * g[0] + c12 * g[1] + c22 * g[2]) * inv);
    // Cayley map of w: exactly a rotation, equal to exp (w^) to second order.
    const Eigen::Vector3d v = 0.5 * w;
    Eigen::Matrix3d vhat;
    vhat << 0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0;
    const Eigen::Matrix3d cayley =
        Eigen::Matrix3d::Identity () + (2.0 / (1.0 + v.squaredNorm ())) * (vhat + vhat * vhat);
    rotation = cayley * rotation;
    const double w2 = w.squaredNorm ();
    if (!std::isfinite (w2))
      return false;
    // Quadratic convergence: the error left after this step is about |w|^2 times the ratio of
    // the third to the second derivative, at most size^3 / det (size = trace H >= its largest
    // eigenvalue, det / size^2 <= its smallest).
    if (w2 * size * size * size <= kConvergedStep * det)
      return true;
  }
  return false;
}

}  // namespace kinematics
}  // namespace pcl
