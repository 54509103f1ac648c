// rank's run: the Jacobian's rank and smallest singular values over random poses.
#include "armkin/experiments/jacobian.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/reference.hpp"
#include "armkin/fk.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"

namespace armkin::experiments {
namespace {

int numerical_rank(const Eigen::VectorXd& sigma, double rel_tol) {
  if (sigma.size() == 0) return 0;
  const double cutoff = rel_tol * sigma(0);  // JacobiSVD sorts them in decreasing order
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) rank += sigma(i) > cutoff;
  return rank;
}

// seen[rank] is the number of poses with that rank; the ranks seen, ascending.
std::vector<RankCount> counts(const std::vector<int>& seen) {
  std::vector<RankCount> out;
  for (size_t rank = 0; rank < seen.size(); ++rank)
    if (seen[rank] > 0) out.push_back({static_cast<int>(rank), seen[rank]});
  return out;
}

// The most common rank; on a tie, the higher one.
int most_common(const std::vector<int>& seen) {
  int best = 0;
  for (size_t rank = 0; rank < seen.size(); ++rank)
    if (seen[rank] > 0 && seen[rank] >= seen[best]) best = static_cast<int>(rank);
  return best;
}

SingularStats stats_of(const std::vector<double>& v) {
  return {median(v), *std::min_element(v.begin(), v.end()), max_of(v)};
}

// The count poses with the smallest key, smallest first (the earlier pose on a tie).
std::vector<SingularPose> nearest(const std::vector<double>& key, const std::vector<double>& min_full,
                                  const std::vector<double>& min_position, const std::vector<double>& qs,
                                  int dof, int count) {
  std::vector<int> order(key.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&key](int a, int b) { return key[a] < key[b]; });
  order.resize(std::min<size_t>(order.size(), std::max(count, 0)));
  std::vector<SingularPose> out;
  for (int k : order) {
    const double* q = qs.data() + static_cast<size_t>(k) * dof;
    out.push_back({k, min_full[k], min_position[k], std::vector<double>(q, q + dof)});
  }
  return out;
}

}  // namespace

RankResult run_rank(const RankConfig& config) {
  check_count("{poses}"_marks, config.poses, kMaxPoses);
  if (!(std::isfinite(config.rel_tol) && config.rel_tol > 0 && config.rel_tol < 1))
    throw InputError("the rank tolerance must be a number in (0, 1)");
  mj::Arm arm = mj::load_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  const int n = chain.dof();

  RankResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  r.dof = n;
  r.rel_tol = config.rel_tol;

  Rng rng(config.seed);
  FkWorkspace ws(chain);
  const size_t dof = static_cast<size_t>(n);
  const MemoryRequest memory = count_memory("{poses}"_marks, config.poses, 8.0 * (dof + 2), "for their joint coordinates");
  std::vector<double> qs(config.poses * dof), jac(6 * dof);
  // jacobian() writes row-major jacp then jacr, so the buffer is the 6 x n matrix [jacp; jacr].
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J_map(
      jac.data(), 6, n);
  Eigen::MatrixXd J(6, n), Jp(3, n);  // column-major copies, so that compute() makes no temporary
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_full(6, n), svd_position(3, n);
  // Counts by rank, sized for every possible rank so that the loop never allocates.
  std::vector<int> seen_full(std::min(6, n) + 1), seen_position(std::min(3, n) + 1);
  std::vector<double> min_full(config.poses), min_position(config.poses);
  for (int k = 0; k < config.poses; ++k) {
    double* q = qs.data() + k * dof;
    sample_q(chain, rng, q);
    forward_kinematics(chain, q, ws);
    jacobian(chain, ws, jac.data(), jac.data() + 3 * dof);
    J = J_map;
    Jp = J_map.topRows(3);
    svd_full.compute(J);
    svd_position.compute(Jp);
    // Singular values come sorted in decreasing order: the last is the smallest.
    const Eigen::VectorXd& s_full = svd_full.singularValues();
    const Eigen::VectorXd& s_pos = svd_position.singularValues();
    ++seen_full[numerical_rank(s_full, config.rel_tol)];
    ++seen_position[numerical_rank(s_pos, config.rel_tol)];
    min_full[k] = s_full(s_full.size() - 1);
    min_position[k] = s_pos(s_pos.size() - 1);
  }
  r.rank_full = most_common(seen_full);
  r.rank_position = most_common(seen_position);
  r.ranks_full = counts(seen_full);
  r.ranks_position = counts(seen_position);
  r.min_singular = stats_of(min_full);
  r.min_singular_position = stats_of(min_position);
  r.nearest_full = nearest(min_full, min_full, min_position, qs, n, config.nearest);
  r.nearest_position = nearest(min_position, min_full, min_position, qs, n, config.nearest);
  return r;
}

}  // namespace armkin::experiments
