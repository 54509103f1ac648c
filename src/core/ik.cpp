#include "armkin/ik.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "armkin/error.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/random.hpp"
#include "armkin/text.hpp"

namespace armkin {

namespace {
constexpr EnumName<IkStatus> kIkStatusNames[] = {
    {IkStatus::kSolved, "solved"},           {IkStatus::kNotConverged, "not_converged"},
    {IkStatus::kUnreachable, "unreachable"}, {IkStatus::kInvalidInput, "invalid_input"},
    {IkStatus::kWrongWorkspace, "wrong_workspace"}};
constexpr EnumName<IkMethod> kIkMethodNames[] = {{IkMethod::kDefault, "default"}, {IkMethod::kDls, "dls"}};
}  // namespace

const char* to_string(IkStatus s) { return name_of(kIkStatusNames, s); }
const char* to_string(IkMethod m) { return name_of(kIkMethodNames, m); }
IkMethod parse_ik_method(const std::string& name) { return parse_name(kIkMethodNames, name, "IK method", "methods"); }

IkOptions IkOptions::default_solver() { return IkOptions{}; }

IkOptions IkOptions::dls() {
  IkOptions o;
  o.method = IkMethod::kDls;
  // lambda and the restart budget chosen so that the preset lands on the lesson's table
  // (198/200 solved, median 16 iterations, median residual 0.05 mm at 0.1 mm tolerance).
  o.lambda = 0.05;
  o.tolerance = 1e-4;  // the lesson's 0.1 mm
  o.tolerance_rad = 1e-4;
  o.max_iterations = 100;
  o.max_restarts = 20;
  o.seed_candidates = 1;
  return o;
}

IkOptions IkOptions::preset(IkMethod m) {
  return m == IkMethod::kDls ? dls() : default_solver();
}

std::shared_ptr<const IkSeedTable> make_ik_seed_table(const Chain& chain, int samples) {
  auto table = std::make_shared<IkSeedTable>();
  IkSeedTable& t = *table;
  const int n = chain.dof();
  t.dof = n;
  t.chain_fingerprint = fingerprint(chain);
  if (samples <= 0) return table;

  // A fixed generator: the table, and so every answer, is the same on every run.
  const int m = samples;
  FkWorkspace fk(chain);
  Rng rng(0x5eed7ab1eULL);
  std::vector<double> qs(static_cast<size_t>(m) * n);
  std::vector<Vec3> ps(m);
  std::vector<Mat3> Rs(m);
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int i = 0; i < m; ++i) {
    double* qi = &qs[static_cast<size_t>(i) * n];
    sample_q(chain, rng, qi);
    // Every other sample hugs some limits: folded and stretched poses have small basins of
    // attraction at the edges of the workspace, and uniform samples rarely land in them.
    if (i % 2 == 1) {
      for (int c = 0; c < n; ++c) {
        const Range r = sample_range(chain, c);
        const double u = rng.uniform();
        const double edge = 0.05 * (r.upper - r.lower) * rng.uniform();
        if (u < 0.15) qi[c] = r.lower + edge;
        else if (u < 0.3) qi[c] = r.upper - edge;
      }
    }
    forward_kinematics(chain, &qs[static_cast<size_t>(i) * n], fk);
    ps[i] = fk.p_WE;
    Rs[i] = fk.R_WE;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], ps[i][k]);
      hi[k] = std::max(hi[k], ps[i][k]);
    }
  }
  // About two samples per cell of the bounding box; the reachable part holds more.
  int g = 1;
  while ((g + 1) * (g + 1) * (g + 1) * 2 <= m) ++g;
  const double span = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-9});
  t.samples = m;
  t.grid = g;
  t.cell = span * (1 + 1e-9) / g;
  t.lower = lo;
  auto cell_of = [&t](const Vec3& p) {
    int idx[3];
    for (int k = 0; k < 3; ++k)
      idx[k] = std::clamp(static_cast<int>(std::floor((p[k] - t.lower[k]) / t.cell)), 0, t.grid - 1);
    return (idx[2] * t.grid + idx[1]) * t.grid + idx[0];
  };
  // Counting sort of the samples by cell.
  const int ncell = g * g * g;
  t.cell_start.assign(ncell + 1, 0);
  std::vector<int> cells(m);
  for (int i = 0; i < m; ++i) cells[i] = cell_of(ps[i]), ++t.cell_start[cells[i] + 1];
  for (int c = 0; c < ncell; ++c) t.cell_start[c + 1] += t.cell_start[c];
  std::vector<int> fill(t.cell_start.begin(), t.cell_start.end() - 1);
  t.q.resize(static_cast<size_t>(m) * n);
  t.p_WE.resize(m);
  t.R_WE.resize(m);
  for (int i = 0; i < m; ++i) {
    const int d = fill[cells[i]]++;
    std::copy_n(&qs[static_cast<size_t>(i) * n], n, &t.q[static_cast<size_t>(d) * n]);
    t.p_WE[d] = ps[i];
    t.R_WE[d] = Rs[i];
  }
  return table;
}

IkWorkspace::IkWorkspace(const Chain& chain, int seed_table_samples)
    : IkWorkspace(chain, make_ik_seed_table(chain, seed_table_samples)) {}

IkWorkspace::IkWorkspace(const Chain& chain, std::shared_ptr<const IkSeedTable> seed_table)
    : chain_fingerprint(fingerprint(chain)),
      fk(chain),
      table(std::move(seed_table)),
      jacr(3 * chain.dof()),
      J(6 * chain.dof()),
      q(chain.dof()),
      q_try(chain.dof()),
      dq(chain.dof()),
      grad(chain.dof()),
      lower(chain.dof()),
      upper(chain.dof()),
      free(chain.dof()),
      free_index(chain.dof()),
      rhs(chain.dof()),
      A(std::max(6, chain.dof()) * std::max(6, chain.dof())) {
  if (!table || table->dof != chain.dof())
    throw InputError("the IK seed table was made for a chain with " + std::to_string(table ? table->dof : -1) +
                     " coordinates, not " + std::to_string(chain.dof()));
  if (table->chain_fingerprint != chain_fingerprint)
    throw InputError("the IK seed table was made for another chain");
  for (int c = 0; c < chain.dof(); ++c) {
    const Range r = limit_range(chain, c);
    lower[c] = r.lower;
    upper[c] = r.upper;
  }
}

namespace {

constexpr int kMaxRows = 6;

bool finite3(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Two unit vectors completing a to an orthonormal basis.
void perpendicular_basis(const Vec3& a, Vec3& u, Vec3& v) {
  const Vec3 helper = std::abs(a[0]) < 0.6 ? Vec3{1, 0, 0}
                      : std::abs(a[1]) < 0.6 ? Vec3{0, 1, 0}
                                             : Vec3{0, 0, 1};
  u = cross(a, helper);
  const double n = norm(u);
  u = {u[0] / n, u[1] / n, u[2] / n};
  v = cross(a, u);
}

// The task's error at one pose: e (rows values, the rotation rows weighted to metres).
struct TaskEval {
  double e[kMaxRows];
  int rows = 3;
  double pos = 0;  // |position error|, m
  double rot = 0;  // direction / rotation error, rad
  double cost = 0;  // 1/2 |e|^2
};

// What is asked: 3 rows (position), 5 (and a direction) or 6 (and a rotation).
struct Task {
  const Chain* chain;
  const IkTarget* target;
  Vec3 dir{};       // the target direction, normalised
  double wr = 0.1;  // rotation_weight, m/rad
  int rows = 3;
};

// Scores the pose (p_WE, R_WE) and, with want_jacobian, writes the task's Jacobian rows into
// ws.J from ws.fk, which must then hold the same pose.
void evaluate_pose(const Task& t, const Vec3& p_WE, const Mat3& R_WE, IkWorkspace& ws,
                   bool want_jacobian, TaskEval& out) {
  const int n = t.chain->dof();
  const FkWorkspace& fk = ws.fk;
  const Vec3 ep = sub(t.target->p_WE, p_WE);
  out.rows = t.rows;
  out.e[0] = ep[0];
  out.e[1] = ep[1];
  out.e[2] = ep[2];
  out.pos = norm(ep);
  out.rot = 0;
  // The position rows straight into J's first three rows (the same row-major layout).
  if (want_jacobian) jacobian(*t.chain, fk, ws.J.data(), t.rows > 3 ? ws.jacr.data() : nullptr);

  if (t.rows == 5) {
    // Rotation that carries the current axis a onto the target direction d: a x d scaled to
    // the angle. It is perpendicular to a, so its two components on a basis (u, v) of a's
    // normal plane are all of it; spin about a itself moves nothing.
    const int k = t.target->axis;
    const Mat3& R = R_WE;
    const Vec3 a{R[k], R[3 + k], R[6 + k]};
    const Vec3 w = cross(a, t.dir);
    const double s = norm(w), c = dot(a, t.dir);
    const double angle = std::atan2(s, c);
    Vec3 u, v;
    perpendicular_basis(a, u, v);
    Vec3 omega{0, 0, 0};
    if (s > 1e-300) {
      omega = {w[0] * angle / s, w[1] * angle / s, w[2] * angle / s};
    } else if (c < 0) {
      omega = {u[0] * angle, u[1] * angle, u[2] * angle};  // antiparallel: any normal will do
    }
    out.rot = angle;
    out.e[3] = t.wr * dot(u, omega);
    out.e[4] = t.wr * dot(v, omega);
    if (want_jacobian) {
      for (int col = 0; col < n; ++col) {
        const Vec3 jr{ws.jacr[col], ws.jacr[n + col], ws.jacr[2 * n + col]};
        ws.J[3 * n + col] = t.wr * dot(u, jr);
        ws.J[4 * n + col] = t.wr * dot(v, jr);
      }
    }
  } else if (t.rows == 6) {
    // World-frame rotation error log(R_target R_WE^T).
    const Mat3& A = t.target->R_WE;
    const Mat3& B = R_WE;
    Mat3 Rerr;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        Rerr[3 * i + j] = A[3 * i] * B[3 * j] + A[3 * i + 1] * B[3 * j + 1] + A[3 * i + 2] * B[3 * j + 2];
    const Vec3 omega = rotvec_from_matrix(Rerr);
    out.rot = norm(omega);
    for (int r = 0; r < 3; ++r) out.e[3 + r] = t.wr * omega[r];
    if (want_jacobian)
      for (int i = 0; i < 3 * n; ++i) ws.J[3 * n + i] = t.wr * ws.jacr[i];
  }
  double c2 = 0;
  for (int r = 0; r < out.rows; ++r) c2 += out.e[r] * out.e[r];
  out.cost = 0.5 * c2;
}

void evaluate(const Task& t, IkWorkspace& ws, bool want_jacobian, TaskEval& out) {
  evaluate_pose(t, ws.fk.p_WE, ws.fk.R_WE, ws, want_jacobian, out);
}

// The seed table's best sample for the target among the cells around the target's cell at
// Chebyshev distance `ring` (0: the cell itself), scored by the task error of the stored pose.
// With `pick` >= 0, the pick-th sample found in that ring instead (for restarts). Returns the
// sample index, or -1 when the ring is empty.
int table_seed(const Task& t, IkWorkspace& ws, int ring, int pick) {
  const IkSeedTable& tb = *ws.table;
  if (tb.samples == 0) return -1;
  int idx[3];
  for (int k = 0; k < 3; ++k)
    idx[k] = static_cast<int>(std::floor((t.target->p_WE[k] - tb.lower[k]) / tb.cell));
  // A target outside the sampled box starts from the nearest boundary cell.
  for (int k = 0; k < 3; ++k) idx[k] = std::clamp(idx[k], 0, tb.grid - 1);
  int best = -1, seen = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  TaskEval ev;
  for (int dz = -ring; dz <= ring; ++dz)
    for (int dy = -ring; dy <= ring; ++dy)
      for (int dx = -ring; dx <= ring; ++dx) {
        if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
        const int x = idx[0] + dx, y = idx[1] + dy, z = idx[2] + dz;
        if (x < 0 || y < 0 || z < 0 || x >= tb.grid || y >= tb.grid || z >= tb.grid) continue;
        const int c = (z * tb.grid + y) * tb.grid + x;
        for (int i = tb.cell_start[c]; i < tb.cell_start[c + 1]; ++i, ++seen) {
          if (pick >= 0) {
            if (seen == pick) return i;
            continue;
          }
          evaluate_pose(t, tb.p_WE[i], tb.R_WE[i], ws, false, ev);
          if (ev.cost < best_cost) best_cost = ev.cost, best = i;
        }
      }
  if (pick >= 0 && seen > 0) return table_seed(t, ws, ring, pick % seen);
  return best;
}

// Cholesky solve of the SPD n x n system A x = b in place (A lower triangle, b becomes x; n <= 6).
// Hand-written rather than Eigen::LLT on purpose: Eigen sums in another (vectorised) order, which
// moves IK solutions by rounding, and through floor contact that changes counts of the lesson's
// settle and kp-sweep runs (tests/golden_test.cpp caught it); the published figures must not move.
bool cholesky_solve(double* A, int n, double* b) {
  for (int j = 0; j < n; ++j) {
    double d = A[j * n + j];
    for (int k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
    if (!(d > 0)) return false;
    d = std::sqrt(d);
    A[j * n + j] = d;
    for (int i = j + 1; i < n; ++i) {
      double s = A[i * n + j];
      for (int k = 0; k < j; ++k) s -= A[i * n + k] * A[j * n + k];
      A[i * n + j] = s / d;
    }
  }
  for (int i = 0; i < n; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= A[i * n + k] * b[k];
    b[i] = s / A[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int k = i + 1; k < n; ++k) s -= A[k * n + i] * b[k];
    b[i] = s / A[i * n + i];
  }
  return true;
}

// The damped step with the held columns of J removed: J_F^T (J_F J_F^T + mu I)^-1 e when there
// are at least as many free joints as rows (the smallest joint motion), otherwise the same step
// written as (J_F^T J_F + mu I)^-1 J_F^T e, which stays well conditioned when the chain has
// fewer joints than the task has rows. Returns false when the system is not positive definite
// (only for non-finite numbers, since mu > 0).
bool damped_step(const double* J, int rows, int n, const unsigned char* free, const double* e,
                 double mu, IkWorkspace& ws, double* dq) {
  int nfree = 0;
  for (int c = 0; c < n; ++c) nfree += free[c];
  double* A = ws.A.data();
  if (nfree >= rows) {
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j <= i; ++j) {
        double s = 0;
        for (int c = 0; c < n; ++c)
          if (free[c]) s += J[i * n + c] * J[j * n + c];
        A[i * rows + j] = s;
      }
      A[i * rows + i] += mu;
    }
    double y[kMaxRows];
    std::copy(e, e + rows, y);
    if (!cholesky_solve(A, rows, y)) return false;
    for (int c = 0; c < n; ++c) {
      double s = 0;
      if (free[c])
        for (int r = 0; r < rows; ++r) s += J[r * n + c] * y[r];
      dq[c] = s;
    }
    return true;
  }
  // Normal equations over the free columns only (packed), then scattered back.
  int* idx = ws.free_index.data();
  int f = 0;
  for (int c = 0; c < n; ++c)
    if (free[c]) idx[f++] = c;
  double* b = ws.rhs.data();
  for (int i = 0; i < f; ++i) {
    for (int j = 0; j <= i; ++j) {
      double s = 0;
      for (int r = 0; r < rows; ++r) s += J[r * n + idx[i]] * J[r * n + idx[j]];
      A[i * f + j] = s;
    }
    A[i * f + i] += mu;
    double s = 0;
    for (int r = 0; r < rows; ++r) s += J[r * n + idx[i]] * e[r];
    b[i] = s;
  }
  if (f > 0 && !cholesky_solve(A, f, b)) return false;
  std::fill(dq, dq + n, 0.0);
  for (int i = 0; i < f; ++i) dq[idx[i]] = b[i];
  return true;
}

void clip_into(const IkWorkspace& ws, int n, double* q) {
  for (int c = 0; c < n; ++c) q[c] = std::clamp(q[c], ws.lower[c], ws.upper[c]);
}

bool within_tolerance(const TaskEval& ev, const IkOptions& o) {
  return ev.pos <= o.tolerance && (ev.rows == 3 || ev.rot <= o.tolerance_rad);
}

// How an attempt ended.
enum class AttemptEnd { kSolved, kStationary, kBudget };

// The lesson's solver: a fixed-damping step, clipped into the limits, from q (in ws.q).
AttemptEnd attempt_dls(const Task& t, const IkOptions& o, IkWorkspace& ws, TaskEval& ev,
                       int& iterations) {
  const int n = t.chain->dof();
  std::fill(ws.free.begin(), ws.free.end(), 1);
  const double mu = o.lambda * o.lambda;
  double prev = std::numeric_limits<double>::infinity();
  int flat = 0;
  for (int it = 0;; ++it) {
    forward_kinematics(*t.chain, ws.q.data(), ws.fk);
    evaluate(t, ws, true, ev);
    if (within_tolerance(ev, o)) return AttemptEnd::kSolved;
    if (it == o.max_iterations) return AttemptEnd::kBudget;
    // A fixed-damping solver has no notion of stationarity beyond "the error stopped moving".
    flat = (prev - ev.cost <= 1e-12 * prev) ? flat + 1 : 0;
    if (flat >= 5) return AttemptEnd::kStationary;
    prev = ev.cost;
    if (!damped_step(ws.J.data(), ev.rows, n, ws.free.data(), ev.e, mu, ws, ws.dq.data()))
      return AttemptEnd::kStationary;
    for (int c = 0; c < n; ++c) ws.q[c] += ws.dq[c];
    clip_into(ws, n, ws.q.data());
    ++iterations;
  }
}

// Levenberg-Marquardt with damping that adapts to the error and to step success, an active set
// for the limits (a joint at a limit whose descent direction points outward is held, so the
// other joints take up the motion instead of the step being clipped away), and Gauss-Newton
// steps near the solution that take the residual to rounding level.
AttemptEnd attempt_lm(const Task& t, const IkOptions& o, IkWorkspace& ws, TaskEval& ev,
                      int& iterations) {
  const int n = t.chain->dof();
  const int rows = t.rows;
  TaskEval trial;
  forward_kinematics(*t.chain, ws.q.data(), ws.fk);
  evaluate(t, ws, true, ev);
  double scale = 1.0;  // multiplies the error-proportional part of the damping
  const double floor = o.lambda * o.lambda * 1e-6;
  int slow = 0;
  double history[8];  // the cost of the last 8 iterations, to tell crawling from converging
  for (int it = 0;; ++it) {
    if (within_tolerance(ev, o)) return AttemptEnd::kSolved;
    history[it % 8] = ev.cost;
    if (it >= o.max_iterations) {
      // Out of budget while crawling (less than 0.1 % in 8 iterations) is a stationary point
      // in all but name, typically the stretched-out arm pointing at a target beyond reach.
      const bool crawling = it >= 8 && history[(it + 1) % 8] - ev.cost < 1e-3 * ev.cost;
      return crawling ? AttemptEnd::kStationary : AttemptEnd::kBudget;
    }
    ++iterations;

    // Descent direction J^T e and the active set.
    double gmax = 0;
    for (int c = 0; c < n; ++c) {
      double g = 0;
      for (int r = 0; r < rows; ++r) g += ws.J[r * n + c] * ev.e[r];
      ws.grad[c] = g;
      const bool at_lower = ws.q[c] <= ws.lower[c] && g < 0;
      const bool at_upper = ws.q[c] >= ws.upper[c] && g > 0;
      ws.free[c] = !(at_lower || at_upper);
      if (ws.free[c]) gmax = std::max(gmax, std::abs(g));
    }
    // A constrained stationary point short of the target: nothing left to descend.
    if (gmax <= 1e-15 * std::sqrt(2 * ev.cost) + 1e-300) return AttemptEnd::kStationary;

    // Damping proportional to the squared error (Yamane-Nakamura / Sugihara), so that far from
    // the target steps are short and near it they become Gauss-Newton.
    bool accepted = false;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      const double mu = scale * 2 * ev.cost + floor;
      if (!damped_step(ws.J.data(), rows, n, ws.free.data(), ev.e, mu, ws, ws.dq.data()))
        return AttemptEnd::kStationary;
      for (int c = 0; c < n; ++c)
        ws.q_try[c] = std::clamp(ws.q[c] + ws.dq[c], ws.lower[c], ws.upper[c]);
      forward_kinematics(*t.chain, ws.q_try.data(), ws.fk);
      evaluate(t, ws, false, trial);
      if (trial.cost < ev.cost) {
        accepted = true;
        slow = (trial.cost > 0.999999 * ev.cost) ? slow + 1 : 0;
        scale = std::max(scale * 0.25, 1e-6);
      } else {
        scale *= 8;
        if (tries > 0) ++iterations;  // each further trial costs an FK
      }
    }
    if (!accepted || slow >= 4) {
      // Restore the best point of this attempt in ws.fk for the caller.
      forward_kinematics(*t.chain, ws.q.data(), ws.fk);
      return AttemptEnd::kStationary;
    }
    std::swap(ws.q, ws.q_try);
    // The accepted point's FK is in ws.fk; add its Jacobian.
    evaluate(t, ws, true, ev);
  }
}

}  // namespace

void ik_residual(const Chain& chain, const IkTarget& target, const double* q, IkWorkspace& ws,
                 double* position_m, double* rotation_rad) {
  Task t{&chain, &target};
  t.rows = target.has_rotation ? 6 : target.has_direction ? 5 : 3;
  if (t.rows == 5 && !normalized(target.direction_W, t.dir)) t.dir = {NAN, NAN, NAN};
  if (!ws.fk.fits(chain) || ws.q.size() != static_cast<size_t>(chain.dof())) {
    if (position_m) *position_m = NAN;
    if (rotation_rad) *rotation_rad = NAN;
    return;
  }
  forward_kinematics(chain, q, ws.fk);
  TaskEval ev;
  evaluate(t, ws, false, ev);
  if (position_m) *position_m = ev.pos;
  if (rotation_rad) *rotation_rad = ev.rot;
}

std::string rotation_target_problem(const Mat3& R) {
  for (double v : R)
    if (!std::isfinite(v)) return "is not finite; a rotation matrix has finite entries";
  // The largest entry of R^T R - I, and the determinant.
  double off = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double d = R[i] * R[j] + R[3 + i] * R[3 + j] + R[6 + i] * R[6 + j] - (i == j ? 1.0 : 0.0);
      off = std::max(off, std::fabs(d));
    }
  const double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                     R[2] * (R[3] * R[7] - R[4] * R[6]);
  char buf[160];
  if (!(off <= kRotationTolerance)) {
    std::snprintf(buf, sizeof buf, "is not a rotation matrix: not orthonormal (largest entry of R^T R - I is %.3g; "
                  "the tolerance is 1e-6)", off);
    return buf;
  }
  if (!(std::fabs(det - 1) <= kRotationTolerance)) {
    std::snprintf(buf, sizeof buf, "is not a rotation matrix: its determinant is %.6g, not +1 (a reflection)", det);
    return buf;
  }
  return "";
}

bool IkWorkspace::fits(const Chain& chain) const {
  const size_t n = static_cast<size_t>(chain.dof());
  const size_t m = static_cast<size_t>(std::max(6, chain.dof()));
  return chain_fingerprint == fingerprint(chain) && fk.fits(chain) && jacr.size() == 3 * n &&
         J.size() == 6 * n && q.size() == n && q_try.size() == n && dq.size() == n && grad.size() == n &&
         lower.size() == n && upper.size() == n && free.size() == n && free_index.size() == n && rhs.size() == n &&
         A.size() == m * m && table && table->chain_fingerprint == chain_fingerprint &&
         table->q.size() == static_cast<size_t>(table->samples) * n;
}

namespace {

// The task solve_ik is asked, checked: false for a non-finite or out-of-range input (the
// direction is normalised here, overflow-safe).
bool make_task(const Chain& chain, const IkTarget& target, const double* q_init, const IkOptions& o,
               const IkWorkspace& ws, Task& t) {
  const int n = chain.dof();
  bool valid = finite3(target.p_WE) && o.tolerance > 0 && o.tolerance_rad > 0 &&
               o.max_iterations >= 0 && o.max_restarts >= 0 && o.lambda >= 0 &&
               o.rotation_weight > 0 && static_cast<int>(ws.q.size()) == n;
  t = Task{&chain, &target};
  t.wr = o.rotation_weight;
  t.rows = target.has_rotation ? 6 : target.has_direction ? 5 : 3;
  if (t.rows == 5)
    valid = valid && normalized(target.direction_W, t.dir) && target.axis >= 0 && target.axis <= 2;
  if (t.rows == 6) valid = valid && rotation_target_problem(target.R_WE).empty();
  if (q_init)
    for (int c = 0; c < n; ++c)
      valid = valid && std::isfinite(q_init[c]) && q_init[c] >= ws.lower[c] && q_init[c] <= ws.upper[c];
  return valid;
}

// The seed of one attempt, into ws.q: the caller's q_init first; otherwise (and on restarts)
// random samples within the limits, of which the default solver keeps the one with the smallest
// task error, alternating with stored samples of the seed table near the target.
void seed_attempt(const Task& t, const IkOptions& o, const double* q_init, int attempt, Rng& rng,
                  IkWorkspace& ws, TaskEval& ev) {
  const Chain& chain = *t.chain;
  const int n = chain.dof();
  const bool lm = o.method == IkMethod::kDefault;
  const int first_table = q_init ? 1 : 0;
  int from_table = -1;
  if (attempt == 0 && q_init) {
    std::copy(q_init, q_init + n, ws.q.begin());
    return;
  }
  if (lm && attempt == first_table) {
    // The best stored sample in the target's cell, else in the ring around it.
    from_table = table_seed(t, ws, 0, -1);
    if (from_table < 0) from_table = table_seed(t, ws, 1, -1);
  } else if (lm && (attempt - first_table) % 2 == 1) {
    // Another stored sample near the target (the ring around its cell: a different branch more
    // often than not).
    from_table = table_seed(t, ws, 1, static_cast<int>(rng.next() % 4096));
  }
  if (from_table >= 0) {
    std::copy_n(&ws.table->q[static_cast<size_t>(from_table) * n], n, ws.q.begin());
    return;
  }
  const int k = lm ? std::max(o.seed_candidates, 1) : 1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int s = 0; s < k; ++s) {
    sample_q(chain, rng, ws.q_try.data());
    clip_into(ws, n, ws.q_try.data());
    if (k > 1) {
      forward_kinematics(chain, ws.q_try.data(), ws.fk);
      evaluate(t, ws, false, ev);
    } else {
      ev.cost = 0;
    }
    if (ev.cost < best_cost) {
      best_cost = ev.cost;
      std::copy(ws.q_try.begin(), ws.q_try.end(), ws.q.begin());
    }
  }
}

// ws.q and its error become the answer so far (the one copy of an attempt into the result).
void keep_attempt(const IkWorkspace& ws, const TaskEval& ev, int attempt_iterations, IkResult& out) {
  std::copy(ws.q.begin(), ws.q.end(), out.q.begin());
  out.residual = ev.pos;
  out.residual_rad = ev.rot;
  out.last_attempt_iterations = attempt_iterations;
}

}  // namespace

void solve_ik(const Chain& chain, const IkTarget& target, const double* q_init,
              const IkOptions& o, IkWorkspace& ws, IkResult& out) {
  const int n = chain.dof();
  if (static_cast<int>(out.q.size()) != n) out.q.resize(n);
  if (!ws.fits(chain)) {
    std::fill(out.q.begin(), out.q.end(), std::numeric_limits<double>::quiet_NaN());
    out = IkResult{IkStatus::kWrongWorkspace, std::move(out.q), 0, 0, 0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::quiet_NaN(), 0};
    return;
  }
  out.iterations = 0;
  out.restarts = 0;
  out.rejected = 0;
  out.residual = std::numeric_limits<double>::infinity();
  out.residual_rad = 0;
  out.last_attempt_iterations = 0;

  // On invalid input q is a point within the limits (the middle of each range).
  for (int c = 0; c < n; ++c) {
    const Range r = sample_range(chain, c);
    out.q[c] = 0.5 * (r.lower + r.upper);
  }
  Task t{&chain, &target};
  if (!make_task(chain, target, q_init, o, ws, t)) {
    out.status = IkStatus::kInvalidInput;
    return;
  }

  Rng rng(o.seed);
  TaskEval ev;
  double best_cost = std::numeric_limits<double>::infinity();
  bool all_stationary = true;
  bool have_rejected = false;  // a solution the acceptance callback turned down is in out
  for (int attempt = 0; attempt <= o.max_restarts; ++attempt) {
    out.restarts = attempt;
    seed_attempt(t, o, q_init, attempt, rng, ws, ev);
    const int before = out.iterations;
    const AttemptEnd end = o.method == IkMethod::kDefault ? attempt_lm(t, o, ws, ev, out.iterations)
                                                         : attempt_dls(t, o, ws, ev, out.iterations);
    if (end == AttemptEnd::kBudget) all_stationary = false;
    if (end == AttemptEnd::kSolved) {
      const bool accepted = o.accept == nullptr || o.accept(ws.q.data(), o.accept_user);
      // Reachable but not usable: the first such solution is kept as the closest one.
      if (accepted || !have_rejected) keep_attempt(ws, ev, out.iterations - before, out);
      if (accepted) {
        out.status = IkStatus::kSolved;
        return;
      }
      ++out.rejected;
      have_rejected = true;
      continue;
    }
    if (!have_rejected && ev.cost < best_cost) {
      best_cost = ev.cost;
      keep_attempt(ws, ev, out.iterations - before, out);
    }
  }
  out.status = (have_rejected || all_stationary) ? IkStatus::kUnreachable : IkStatus::kNotConverged;
}

}  // namespace armkin
