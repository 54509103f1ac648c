// Inverse kinematics: one solver API over a chain, with the method chosen in the options.
//
// solve_ik reuses forward_kinematics and jacobian (no second FK). Its joint angles always lie
// within limit_range(); it never reports kSolved unless the task's residual is within the
// tolerance and (with an acceptance callback) the solution was accepted. It allocates nothing
// when out.q already has dof() entries, so it can sit inside a control loop or a benchmark.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/fk.hpp"
#include "armkin/spatial.hpp"

namespace armkin {

enum class IkStatus {
  kSolved,        // residual within tolerance (and accepted, with a callback)
  kNotConverged,  // the iteration / restart budget ran out while the error was still falling
  kUnreachable,   // every attempt stopped at a stationary point short of the target, or every
                  // solution found was rejected by the acceptance callback: q is the closest
  kInvalidInput,  // non-finite target, zero direction, bad axis, q_init outside the limits...
  kWrongWorkspace,  // the workspace was made for another chain: nothing computed, q is NaN
};
const char* to_string(IkStatus s);

enum class IkMethod {
  kDefault,  // Levenberg-Marquardt with error-scaled damping, an active set for the limits,
             // seeds from a binned table of sampled poses; its last steps are Gauss-Newton
  kDls,      // the lesson's solver: J^T (J J^T + lambda^2 I)^-1 e, clipped, random restarts
};
const char* to_string(IkMethod m);
// "default" or "dls"; throws InputError naming the valid methods.
IkMethod parse_ik_method(const std::string& name);

// What to reach. Position always; optionally the world direction of one end-frame axis
// (5 rows), or the full end-frame rotation (6 rows; needs a chain with 6 or more joints to be
// generally feasible). has_rotation overrides has_direction.
struct IkTarget {
  Vec3 p_WE{};             // end-frame origin in W, m
  bool has_direction = false;
  int axis = 2;            // which end-frame axis points: 0 = x, 1 = y, 2 = z
  Vec3 direction_W{};      // where it points, in W; normalised by the solver (must be nonzero)
  bool has_rotation = false;
  Mat3 R_WE{};             // target end-frame rotation in W, row-major
};

// A target rotation must be one: orthonormal (R^T R = I) with determinant +1, each within
// kRotationTolerance (loose enough for a pose built in float32, about 1e-7 per entry). Returns ""
// for a rotation, else what is wrong ("is not orthonormal (|R^T R - I| = 1), ...", "has
// determinant -1, ..."), for the caller's message. solve_ik reports kInvalidInput for a target
// that fails it; the Python module (Arm.ik, armkin.lerobot) raises ValueError with the text.
inline constexpr double kRotationTolerance = 1e-6;
std::string rotation_target_problem(const Mat3& R);

// Optional acceptance test run on each solution that meets the tolerance (for example "no arm
// geom penetrates the floor"). Returning false rejects it, and the solver restarts.
using IkAcceptFn = bool (*)(const double* q, void* user);

struct IkOptions {
  IkMethod method = IkMethod::kDefault;
  double lambda = 1e-3;        // dls: the fixed damping (m); default: lambda^2 * 1e-6 floors the
                               // adaptive damping
  double tolerance = 1e-9;     // position residual, m
  double tolerance_rad = 1e-9; // direction / rotation residual, rad
  double rotation_weight = 0.1;  // m per rad: how a radian of orientation error weighs
  int max_iterations = 40;     // per attempt
  int max_restarts = 50;       // attempts after the first
  int seed_candidates = 8;     // default: random seeds scored per attempt, the best one kept
  uint64_t seed = 1;           // restart generator; the same seed gives the same answer
  IkAcceptFn accept = nullptr;
  void* accept_user = nullptr;

  // The presets. default_solver() equals a default-constructed IkOptions; dls() is the lesson's
  // solver with its tolerance of 0.1 mm.
  static IkOptions default_solver();
  static IkOptions dls();
  static IkOptions preset(IkMethod m);
};

// Seeds for the default solver: configurations sampled within the limits once, binned by the
// end-frame position on a uniform grid, so that a target's first seed already lies a cell away.
// Read-only data of one chain, like the chain itself: built once by make_ik_seed_table and shared
// by every workspace (every batch slot) that solves on that chain.
struct IkSeedTable {
  int dof = 0;                  // the chain's coordinates
  uint64_t chain_fingerprint = 0;  // fingerprint() of the chain it was made for
  int samples = 0;
  int grid = 0;                 // cells per axis
  Vec3 lower{};                 // grid origin in W, m
  double cell = 0;              // cell edge, m
  std::vector<double> q;        // (samples x dof), binned order
  std::vector<Vec3> p_WE;       // (samples) FK of each
  std::vector<Mat3> R_WE;       // (samples)
  std::vector<int> cell_start;  // (grid^3 + 1) samples of cell c are [cell_start[c], cell_start[c+1])
};

inline constexpr int kDefaultSeedTableSamples = 8192;

// The seed table of chain: `samples` FK samples (0: an empty table, and the default solver then
// seeds from random samples only). Deterministic: the same chain gives the same table.
std::shared_ptr<const IkSeedTable> make_ik_seed_table(const Chain& chain,
                                                      int samples = kDefaultSeedTableSamples);

// Every buffer the solver needs, sized once for one chain, and the chain's shared seed table.
struct IkWorkspace {
  // Builds its own table of seed_table_samples samples.
  explicit IkWorkspace(const Chain& chain, int seed_table_samples = kDefaultSeedTableSamples);
  // Shares table (made by make_ik_seed_table for this chain; throws InputError if its size
  // differs).
  IkWorkspace(const Chain& chain, std::shared_ptr<const IkSeedTable> table);
  static constexpr int kDefaultSeedTableSamples = armkin::kDefaultSeedTableSamples;
  uint64_t chain_fingerprint = 0;  // fingerprint() of the chain it was made for
  // Whether ws was made for chain (its fingerprint, its seed table's and every buffer's size);
  // solve_ik checks it on every call and answers kWrongWorkspace otherwise.
  bool fits(const Chain& chain) const;
  FkWorkspace fk;
  std::shared_ptr<const IkSeedTable> table;
  std::vector<double> jacr;          // (3 x dof) row-major, the rotation rows of the end frame
  std::vector<double> J;             // (6 x dof) task Jacobian rows, row-major; the position rows
                                     // are written into it by jacobian() directly
  std::vector<double> q, q_try, dq, grad;  // (dof)
  std::vector<double> lower, upper;  // (dof) limit_range
  std::vector<unsigned char> free;   // (dof) 1: joint moves this step; 0: held at a limit
  std::vector<int> free_index;       // (dof)
  std::vector<double> rhs;           // (dof)
  std::vector<double> A;             // (max(6, dof)^2) the damped normal matrix
};

struct IkResult {
  IkStatus status = IkStatus::kInvalidInput;
  std::vector<double> q;        // (dof) always within the limits; the best found on failure
  int iterations = 0;           // total over all attempts
  int restarts = 0;             // attempts after the first
  int rejected = 0;             // solutions the acceptance callback turned down
  double residual = 0;          // position error |p_WE(q) - target|, m
  double residual_rad = 0;      // direction / rotation error, rad (0 for position only)
  int last_attempt_iterations = 0;  // iterations of the attempt that produced q
};

// Solves target for chain. q_init (dof values within the limits) is the first seed; null lets
// the solver pick its seeds (for the default method, the nearest poses of the seed table, which
// is what makes it fast). out.q is resized to dof() if needed (the only allocation).
void solve_ik(const Chain& chain, const IkTarget& target, const double* q_init,
              const IkOptions& options, IkWorkspace& ws, IkResult& out);

// The error of q against target as solve_ik measures it: position (m) and direction/rotation
// (rad). Uses ws.fk.
void ik_residual(const Chain& chain, const IkTarget& target, const double* q, IkWorkspace& ws,
                 double* position_m, double* rotation_rad);

}  // namespace armkin
