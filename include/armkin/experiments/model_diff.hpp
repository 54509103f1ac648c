// model-diff: where two model files of one arm disagree, and what explains it.
//
// Both models are compared at the same joint readings q over random poses within the limits of
// both: first the raw gap of the tool frames, then joint by joint with each model's base frame
// aligned (the lesson's body-by-body walk: the first row beyond rounding names where the
// difference starts), then a least-squares fit (armkin/kinematic_fit.hpp) of what commonly
// differs between two files of one arm: per joint a zero offset and a direction, a fixed base
// transform and a fixed tool transform. What the fit leaves is either rounding (same arm) or a
// geometric difference, which is then located on one link.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "armkin/experiments/params.hpp"
#include "armkin/kinematic_fit.hpp"
#include "armkin/spatial.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

enum class FitKind {
  kNone,    // only the raw gap and the joint table
  kZeros,   // per joint a zero offset and a sign
  kFrames,  // a fixed base and a fixed tool transform
  kAll,     // both
};
inline constexpr EnumName<FitKind> kFitKindNames[] = {
    {FitKind::kNone, "none"}, {FitKind::kZeros, "zeros"}, {FitKind::kFrames, "frames"}, {FitKind::kAll, "all"}};
// "none", "zeros", "frames" or "all"; throws InputError naming them.
FitKind parse_fit_kind(const std::string& name);
const char* to_string(FitKind kind);

struct ModelDiffConfig {
  std::string model_a, model_b;  // model files (an empty path is refused)
  std::string frame_a = "gripperframe", frame_b = "gripperframe";  // a site or a body of each
  // Pairs (joint of A, joint of B); empty: the joints on both paths, matched by name.
  std::vector<std::pair<std::string, std::string>> joint_map;
  int poses = 2000;
  uint64_t seed = 1;
  FitKind fit = FitKind::kAll;
  // A PNG of model A at the worst raw pose, both tool frames and the gap between them (none: no
  // picture); written through the one writer (armkin/files.hpp).
  std::optional<std::string> render;
};

// Beyond these, a gap is a difference and not rounding (URDF files round angles to six digits:
// 1.5708 for pi/2 moves a frame by a few micrometres).
inline constexpr double kRoundingM = 1e-5;
inline constexpr double kRoundingDeg = 0.01;
// A slide's fitted zero is a length the file states, not an angle that URDF rounds to six digits:
// beyond this (the doubles' rounding of a fitted length) it is named in the verdict. 10 um of
// kRoundingM called a 5 um slide zero "rounding".
inline constexpr double kSlideZeroFloorM = 1e-9;
// The most poses the search for a rank-deficient fit's poses_needed tries.
inline constexpr int kMaxPosesNeeded = 10000;

struct GapSummary {
  double median_m = 0;            // tool point |p_B - p_A|, median over poses
  double worst_m = 0;             // and worst
  double worst_rotation_deg = 0;  // largest angle of R_A^T R_B, degrees
  int worst_pose = -1;            // the pose of worst_m
  std::vector<double> worst_q;    // its coordinates (B's readings, map order)
};

struct JointRow {
  std::string a, b;               // joint names in A and B
  double anchor_gap_m = 0;        // worst over poses of the anchor distance, bases aligned
  double axis_gap_deg = 0;        // worst over poses of the angle between the axes
  double range_a[2]{}, range_b[2]{};  // sampling ranges (rad or m)
  bool limited_a = false, limited_b = false;
  bool slide = false;             // both are slides (m), else both hinges (rad)
  bool diverges = false;          // beyond kRoundingM or kRoundingDeg
};

// One group of parameters that the poses cannot tell apart (a null direction of the fit's
// Jacobian), with its combined value where armkin knows the symmetry.
struct Unidentifiable {
  std::vector<std::string> params;  // e.g. "shoulder_pan offset", "base rz", "base x", "base y"
  std::string meaning;              // e.g. "a base turn about shoulder_pan's axis is the same motion"
  bool has_combined = false;
  double combined = 0;              // rad: reported as the joint's offset, the frame carries none
  std::string combined_in;          // the parameter that carries it
};

struct FitReport {
  FitKind kind = FitKind::kNone;
  std::vector<double> joint_offsets_rad;  // (joints) A's angle = sign * B's reading + offset
  std::vector<int> joint_signs;           // (joints) +1 or -1
  // B's world in A's world (the fitted base, inverted so that both frames read "B in A").
  Vec3 base_xyz_m{}, base_rotvec_rad{};
  // B's tool frame relative to A's, in the frame of the body that carries A's tool frame:
  // xyz = p_B - p_A and rotvec of R_B R_A^T, both in that body's axes.
  Vec3 tool_xyz_m{}, tool_rotvec_rad{};
  std::string tool_body;  // that body's name
  int rank = 0, params = 0;
  // The rank the parameters have on well-spread poses. A fit whose rank is below it is not
  // determined by its poses: the verdict then names no fitted value, only poses_needed, the
  // least --poses whose poses (this seed's, which every count shares) give the fit's Jacobian at
  // the model's values that rank (at most kMaxPosesNeeded; 0 when the rank is full).
  int identifiable = 0;
  int poses_needed = 0;
  bool rank_deficient() const { return params > 0 && rank < identifiable; }
  std::vector<double> singular_values;
  std::vector<Unidentifiable> unidentifiable;
  int starts = 0;
};

// When the fit leaves a geometric difference: the first diverging joint's body, with its
// position offset fitted as well.
struct LinkFinding {
  bool present = false;
  std::string joint;      // the first joint beyond rounding (after the fit's own parameters)
  std::string body;       // the body that carries it; its offset from its parent was fitted
  // Fitted change of that offset, in the parent body's frame. When joint zeros are fitted too and
  // the joints before and after the link are parallel, only its length (and its component along
  // the axes) is determined: the shift is then one of several equivalent ones (see rank).
  Vec3 shift_m{};
  double length_change_m = 0;  // |pos + shift| - |pos|
  double after_median_m = 0, after_worst_m = 0;  // what remains with the shift fitted too
  int rank = 0, params = 0;  // of that fit
};

struct ModelDiffResult {
  std::string model_a, model_b, frame_a, frame_b;
  std::vector<std::pair<std::string, std::string>> joint_map;  // as used
  int poses = 0;
  uint64_t seed = 0;
  GapSummary raw;
  std::vector<JointRow> joints;
  double tool_gap_m = 0, tool_rotation_gap_deg = 0;  // the tool row of the table, bases aligned
  bool tool_diverges = false;
  std::string first_divergence;  // a joint name (A's), "tool", or empty when nothing diverges
  FitReport fit;
  GapSummary after_fit;          // the tool-point gap left by the fit (none: the raw gap)
  LinkFinding link;
  std::string verdict;           // one line, marked: "{poses}" (to_json spells it for the face)
  std::string render;            // the picture written (config.render), "" for none
};

// The most poses model-diff takes.
inline constexpr int kMaxModelDiffPoses = 1000000;

// Throws InputError for what needs no model: poses outside 1..1000000, an empty path or frame.
// run_model_diff calls it first; the CLI calls it before it reads a model (one line on stderr).
// Later, with the models: a pair of joints of different types, joint ranges that do not overlap,
// a fit with fewer residuals than parameters.
void check_model_diff_config(const ModelDiffConfig& config);
// With config.render, before any work (the spec's check, and run_model_diff's first): ParamError
// naming {render} for a target the one writer refuses (check_output_target: either model or a file
// it includes among the inputs) or a build without the renderer.
void check_model_diff_picture(const ModelDiffConfig& config);
// The picture of config.render: model A at r's worst raw pose, both tool frames as triads (B's
// shorter), a rod between the two tool points labelled with the gap, an inset close to the tool
// (src/experiments/model_diff/picture.cpp). run_model_diff draws it last.
void draw_model_diff(const ModelDiffConfig& config, const ModelDiffResult& r);
ModelDiffResult run_model_diff(const ModelDiffConfig& config);

// The --json object; the verdict's parameters in the face's spelling (none: Python's names).
nlohmann::json to_json(const ModelDiffResult& r, const ParamSpelling& spell = nullptr);
template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<ModelDiffConfig, ModelDiffResult>& model_diff_spec();  // src/experiments/model_diff/spec.cpp
// "slide", "hinge", ...
const char* joint_type_text(JointType type);
// How model-diff names a joint in its tables, JSON and messages: its name, or "#<joint id>
// (unnamed)" for a joint without one (which is then matched, and given to --joint-map, by it).
std::string joint_label(const std::string& name, int joint_id);

// Parses "a1:b1,a2:b2". Throws InputError on an entry without exactly one ':' or an empty name.
std::vector<std::pair<std::string, std::string>> parse_joint_map(const std::string& text);

}  // namespace armkin::experiments
