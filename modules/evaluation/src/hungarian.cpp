#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/evaluation/hungarian.h>

#include <limits>

namespace pcl {
namespace kinematics {
namespace evaluation {
namespace {

/** Rows-to-columns assignment for rows <= cols: the shortest-augmenting-path form of the
  * Hungarian method (Kuhn-Munkres with Jonker-Volgenant style potentials). Rows are added one
  * at a time; each addition runs a Dijkstra-like search over the reduced costs
  * cost(i, j) - u(i) - v(j) >= 0, so the whole solve is O(rows^2 * cols).
  * Index 0 of the column arrays is a virtual column that holds the row being inserted.
  */
std::vector<int>
assignRowsToColumns (const Eigen::MatrixXd& cost)
{
  const int n = static_cast<int> (cost.rows ());
  const int m = static_cast<int> (cost.cols ());
  const double infinity = std::numeric_limits<double>::infinity ();
  std::vector<double> u (n + 1, 0.0), v (m + 1, 0.0);
  std::vector<int> row_of_column (m + 1, 0);  // 1-based row held by column j, 0 = free
  std::vector<int> previous_column (m + 1, 0);
  for (int i = 1; i <= n; ++i)
  {
    row_of_column[0] = i;
    int current = 0;
    std::vector<double> slack (m + 1, infinity);
    std::vector<bool> visited (m + 1, false);
    do
    {
      visited[current] = true;
      const int row = row_of_column[current];
      double delta = infinity;
      int next = 0;
      for (int j = 1; j <= m; ++j)
      {
        if (visited[j])
          continue;
        const double reduced = cost (row - 1, j - 1) - u[row] - v[j];
        if (reduced < slack[j])
        {
          slack[j] = reduced;
          previous_column[j] = current;
        }
        if (slack[j] < delta)
        {
          delta = slack[j];
          next = j;
        }
      }
      for (int j = 0; j <= m; ++j)
      {
        if (visited[j])
        {
          u[row_of_column[j]] += delta;
          v[j] -= delta;
        }
        else
          slack[j] -= delta;
      }
      current = next;
    } while (row_of_column[current] != 0);
    // Flip the augmenting path back to the virtual column.
    do
    {
      const int previous = previous_column[current];
      row_of_column[current] = row_of_column[previous];
      current = previous;
    } while (current != 0);
  }
  std::vector<int> column_of_row (n, kUnassigned);
  for (int j = 1; j <= m; ++j)
    if (row_of_column[j] != 0)
      column_of_row[row_of_column[j] - 1] = j - 1;
  return column_of_row;
}

}  // namespace

std::vector<int>
solveAssignment (const Eigen::MatrixXd& cost)
{
  if (!cost.allFinite ())
    throw KinematicsException ("solveAssignment: the cost matrix has a NaN or infinite entry");
  if (cost.rows () == 0 || cost.cols () == 0)
    return std::vector<int> (static_cast<std::size_t> (cost.rows ()), kUnassigned);
  if (cost.rows () <= cost.cols ())
    return assignRowsToColumns (cost);
  // More rows than columns: assign the columns to rows instead and invert the answer.
  const Eigen::MatrixXd transposed = cost.transpose ();
  const std::vector<int> row_of_column = assignRowsToColumns (transposed);
  std::vector<int> column_of_row (static_cast<std::size_t> (cost.rows ()), kUnassigned);
  for (std::size_t c = 0; c < row_of_column.size (); ++c)
    column_of_row[row_of_column[c]] = static_cast<int> (c);
  return column_of_row;
}

double
assignmentCost (const Eigen::MatrixXd& cost, const std::vector<int>& assignment)
{
  double total = 0.0;
  for (std::size_t r = 0; r < assignment.size (); ++r)
    if (assignment[r] != kUnassigned)
      total += cost (static_cast<Eigen::Index> (r), assignment[r]);
  return total;
}

}  // namespace evaluation
}  // namespace kinematics
}  // namespace pcl
