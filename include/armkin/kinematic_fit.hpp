// Least-squares fit of named kinematic parameters to observed end-frame poses.
//
// The model is one chain with a few parameters around it:
//   X_WE_observed(q) ~ X_base * X_WE_chain(s .* q + offset; body shifts) * X_tool,
// where s is a per-coordinate sign (+1 or -1), offset a per-coordinate zero offset, X_base a fixed
// transform in front of the chain's world and X_tool a fixed transform after its end frame. The
// fit is Levenberg-Marquardt over the chosen parameters, with armkin's analytic Jacobian for the
// joint columns, from several starts (closed-form frame alignment, quarter turns and sign flips
// of each joint), keeping the best. After the fit, the rank of the fit's Jacobian (SVD of the
// column-scaled Jacobian) says which parameters the observations identify; each null direction
// is reported as a group of parameters that only their combination moves.
//
// model-diff fits one model of an arm to poses of another; calibration (experiments/calibrate.hpp)
// fits a model to measured tool points or poses. Both are this one engine. Calibration uses three
// extensions: absolute Euler-angle parameters for small rotations (base, tool, each body), residual
// rows for points or poses (FitOptions::rows), and a fit restricted to the identifiable subspace
// (FitOptions::hold_unidentifiable) with standard errors from the residual.
#pragma once

#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/spatial.hpp"

namespace armkin {

enum class ParamKind {
  kJointOffset,      // index: chain coordinate
  kBaseTranslation,  // axis: x, y, z of the observed world
  kBaseRotation,     // axis: a turn about the observed world's x, y, z (left perturbation)
  kToolTranslation,  // axis: in the chain's end frame
  kToolRotation,     // axis: a turn about the tool frame's own x, y, z (right perturbation)
  kBodyShift,        // index: chain offset (Chain::link_offset numbering, not the end frame); axis: in
                     // the parent body's frame; added to that body's position
  // Absolute angles (rad) of R0 Rx(a) Ry(b) Rz(c), axis 0, 1, 2 for a, b, c, after the nominal
  // rotation R0. Unlike the incremental rotations above, the value is a coordinate: a parameter
  // that is not fitted stays exactly at its value. z comes last, next to what follows the frame,
  // so that a body's rz is exactly its joint's zero when the joint turns about the body's z axis
  // through its origin (the SO-101's every joint).
  kBaseEuler,   // the chain's world turned about the first joint's anchor (base_pivot)
  kToolEuler,   // the tool frame turned about its own origin
  kBodyEuler,   // index: chain offset; the body turned about its own origin, in its own axes
};

struct KinematicParam {
  ParamKind kind = ParamKind::kJointOffset;
  int index = 0;
  int axis = 0;
  std::string name;  // e.g. "shoulder_pan offset", "base rz", "tool x", "lower_arm y"
};

// True when the parameter is a length (m): a translation, or the offset of a slide joint's
// coordinate; false for an angle (rad). Every report's unit comes from here.
bool is_length(const Chain& chain, const KinematicParam& p);

// Parameter lists for the common cases, named from the chain.
std::vector<KinematicParam> joint_offset_params(const Chain& chain);
std::vector<KinematicParam> frame_params();  // base x y z rx ry rz, tool x y z rx ry rz
std::vector<KinematicParam> body_shift_params(const Chain& chain, int offset_index);

// The values of every parameter, fitted or not.
struct KinematicParams {
  std::vector<double> offset;  // (dof) rad or m: the chain coordinate is sign * q + offset
  std::vector<int> sign;       // (dof) +1 or -1
  Transform base;              // X_base: the chain's world in the observed world
  Transform tool;              // X_tool: the observed end frame in the chain's end frame
  std::vector<Vec3> body_shift;  // (chain offsets, the end frame excluded) m, in the parent frame
  Vec3 base_euler{};             // rad, kBaseEuler: X_base is then base * (turn about the pivot)
  Vec3 tool_euler{};             // rad, kToolEuler: R_tool is then tool.R * E(tool_euler)
  std::vector<Vec3> body_euler;  // (chain offsets, the end frame excluded) rad, kBodyEuler
  static KinematicParams identity(const Chain& chain);
};

// The value of a coordinate parameter within values (a joint offset, a translation or an Euler
// angle). Throws InputError for an incremental rotation (kBaseRotation, kToolRotation), which
// has no value of its own.
double& param_value(KinematicParams& values, const KinematicParam& p);

// Rx(e[0]) Ry(e[1]) Rz(e[2]), and its quaternion.
Mat3 euler_matrix(const Vec3& e);
Quat euler_quat(const Vec3& e);
// The point the base Euler angles turn about: the first joint's anchor in the chain's world.
Vec3 base_pivot(const Chain& chain);
// The whole base and tool transforms of values (incremental and Euler parts together):
// p_observed = X_base * X_WE_chain * X_tool.
Transform effective_base(const Chain& chain, const KinematicParams& values);
Transform effective_tool(const KinematicParams& values);
// The chain with values' body shifts and body Euler angles applied to its offsets.
Chain with_body_params(const Chain& chain, const KinematicParams& values);

// Observed poses: for pose k, coordinates q[k * dof ...], end frame p_WE[k], R_WE[k].
struct PoseObservations {
  int dof = 0;
  std::vector<double> q;
  std::vector<Vec3> p_WE;
  std::vector<Mat3> R_WE;
  int size() const { return static_cast<int>(p_WE.size()); }
};

// What each observed pose contributes to the residual.
enum class ResidualRows {
  kPoseMatrix,  // 12 rows: position (m), then rotation_weight_m * (R_pred - R_obs), entry by entry
  kPoint,       // 3 rows: the tool point (m); orientations are ignored
  kPose,        // 6 rows: position (m), then rotation_weight_m * rotvec(R_pred R_obs^T)
};
int rows_per_pose(ResidualRows rows);

struct FitOptions {
  int max_iterations = 200;        // per Levenberg-Marquardt run
  double rotation_weight_m = 0.1;  // weight of the orientation rows, m (per rad for kPose)
  ResidualRows rows = ResidualRows::kPoseMatrix;
  // Find the null directions at the first start (on every pose), hold one parameter of each at its
  // start value, and fit only the others, from the first start, without the start search: the
  // fit then moves only within the identifiable subspace, and the standard errors come from the
  // residual. FitResult::held and the NullGroups' reduced weights say which were held.
  bool hold_unidentifiable = false;
  int screening_poses = 200;       // starts are compared on this many poses, the best polished on all
  bool search_starts = true;       // quarter turns and sign flips of each joint, frame alignment
  double rank_tolerance = 1e-9;    // singular values below this times the largest are null
};

// A set of parameters that only their combination moves (one null direction of the Jacobian).
// With hold_unidentifiable, each group is one held parameter (params[0], weight 1) and the fitted
// parameters that carry its effect: moving the held one by d and each other by weights[i] * d
// changes no residual, to first order; the fitted values are then the combined values.
struct NullGroup {
  std::vector<int> params;      // indices into the parameter list
  std::vector<double> weights;  // the null vector's components on them (largest magnitude 1, or
                                // the held one's 1 with hold_unidentifiable), in parameter units
  int held = -1;                // with hold_unidentifiable: the held parameter (= params[0])
};

// The rank analysis on its own: singular values of the column-scaled Jacobian (each column
// divided by its norm, so that metres and radians weigh alike) at values.
struct Identifiability {
  int rank = 0;
  std::vector<double> singular_values;  // largest first
  double condition = 0;                 // largest / smallest of the rank nonzero ones
  std::vector<NullGroup> unidentifiable;  // in the reduced form above
  std::vector<int> held;                  // one parameter per null direction, the last in list order
};
Identifiability identifiability(const Chain& chain, const std::vector<KinematicParam>& params,
                                const PoseObservations& obs, const KinematicParams& values,
                                const FitOptions& options = {});

struct FitResult {
  KinematicParams values;
  double cost = 0;          // sum of squared residuals (m^2)
  int iterations = 0;       // of the run that gave the result
  int starts = 0;           // how many starts were tried
  int rank = 0;             // of the fit's Jacobian at the result
  std::vector<double> singular_values;  // of the column-scaled Jacobian, largest first
  std::vector<NullGroup> unidentifiable;
  // hold_unidentifiable only: the held parameters, the condition number, and per parameter the
  // standard error (NaN when held, or when there are no more residual rows than fitted ones),
  // sigma^2 (J^T J)^-1 over the fitted ones with sigma^2 = cost / (rows - fitted).
  std::vector<int> held;
  double condition = 0;
  int residual_rows = 0;
  double sigma = 0;  // residual scale per row (m for position rows)
  std::vector<double> standard_error;
};

// Predicted end frame of the parametrised chain for observed coordinates q (dof values).
void predict_pose(const Chain& chain, const KinematicParams& values, const double* q, Vec3& p_WE,
                  Mat3& R_WE);

// The fit's residuals (rows_per_pose(options.rows) per pose) and their Jacobian (row-major, rows x
// params) at values, on every pose: what the fit minimises, for tests of its derivatives. Returns
// the sum of squares.
double fit_residuals(const Chain& chain, const std::vector<KinematicParam>& params, const PoseObservations& obs,
                     const KinematicParams& values, const FitOptions& options, std::vector<double>* residuals,
                     std::vector<double>* jacobian);

// Fits params to obs, from start (and, with options.search_starts, from the candidates described
// at the top of this file). Signs are searched only when joint offsets are fitted. Throws
// InputError when obs is empty or its dof is not the chain's.
FitResult fit_kinematic_params(const Chain& chain, const std::vector<KinematicParam>& params,
                               const PoseObservations& obs, const std::vector<KinematicParams>& starts,
                               const FitOptions& options = {});

// The closed-form frame estimate for fixed joint parameters: base and tool rotations by
// alternating orthogonal Procrustes (Kabsch) on the observed and predicted orientations, then both
// translations by linear least squares. Returns values with base and tool replaced.
KinematicParams align_frames(const Chain& chain, const KinematicParams& values, const PoseObservations& obs,
                             int max_poses);

}  // namespace armkin
