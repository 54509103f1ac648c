// Experiment 1: armkin's FK against mj_kinematics, and the same FK broken on purpose.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/run_info.hpp"

namespace armkin::experiments {

// Where armkin's chain gets its numbers: MuJoCo's compiled model (body_pos, body_quat, ...), or
// the model file's text as written (armkin/mjcf_text.hpp), the compiled model then being only
// the reference it is diffed against.
enum class OffsetsFrom { kCompiled, kText };
// "compiled" or "text"; throws InputError naming both.
OffsetsFrom parse_offsets_from(const std::string& name);
const char* to_string(OffsetsFrom o);

// Who reads the model file for armkin's side of fk-diff.
enum class Reader {
  kMujoco,   // the chain comes from the model MuJoCo compiled (the reference's own arrays)
  kUrdfdom,  // a URDF read by urdfdom, without MuJoCo (armkin/urdf.hpp): two independent readings
};

// "mujoco" or "urdfdom". Throws InputError for any other name, listing the valid ones.
Reader parse_reader(const std::string& name);
std::string reader_name(Reader reader);

struct FkDiffConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  int poses = 2000;
  uint64_t seed = 1;
  OffsetsFrom offsets_from = OffsetsFrom::kCompiled;
  Reader reader = Reader::kMujoco;
};

struct FrameGap {
  std::string body;
  double position_m = 0;  // |p_WB(armkin) - data.xpos|, Euclidean, m
  double rotation = 0;    // max |R_WB(armkin) - data.xmat| over entries
};

struct FkDiffResult {
  RunInfo run;  // model, end frame, joints, poses, seed
  std::string mujoco_version;
  std::string reader = "mujoco";  // who read the file for armkin's chain: "mujoco" or "urdfdom"
  OffsetsFrom offsets_from = OffsetsFrom::kCompiled;
  // With offsets from the text: the largest difference between a chain number read from the
  // text (body pos/quat, joint axis/pos/qpos0, site pos/quat, after normalisation) and the same
  // number as MuJoCo compiled it; NaN otherwise.
  double text_vs_compiled = 0;
  // armkin's FK (the default, fast kernel) against MuJoCo:
  double worst_position_m = 0;   // max over poses of |p_WE(armkin) - site_xpos|, m
  int worst_position_pose = -1;  // index of the pose that gave it
  double worst_rotation = 0;     // max over poses of the largest |R entry| gap
  int worst_rotation_pose = -1;
  double worst_axis = 0;         // max over poses and joints of |axis_W - data.xaxis|
  double worst_anchor_m = 0;     // max over poses and joints of |anchor_W - data.xanchor|, m
  std::vector<double> worst_q;   // the coordinates of the worst-position pose
  // The same poses through FkKernel::kMujoco (mj_kinematics' own operations, in its order):
  double mujoco_kernel_worst_position_m = 0;
  double mujoco_kernel_worst_rotation = 0;
  // Frame by frame at the worst-position pose, from the MuJoCo-order kernel (the only one that
  // computes MuJoCo's body frames): chain order, the end frame last.
  std::vector<FrameGap> per_body;
};

FkDiffResult run_fk_diff(const FkDiffConfig& config);

// fk-diff's parameters (besides the chain), its config from their values (checked: ParamError
// names the parameter), and one run as the JSON object --json prints.
const ExperimentParams& fk_diff_params();
FkDiffConfig fk_diff_config(const Args& args);
nlohmann::json run_fk_diff_json(const Args& args);

struct BreakConfig {
  std::string model;
  ChainSpec chain;
  std::optional<std::array<int, 2>> swap;  // none: upper_arm with lower_arm if present
  bool all_pairs = false;
  int poses = 2000;
  uint64_t seed = 1;
};

struct SwapResult {
  int i = 0, j = 0;
  std::string name_i, name_j;
  double median_m = 0;  // median over poses of |p_WE(broken) - p_WE(intact)|
  double worst_m = 0;
};

struct BreakResult {
  RunInfo run;  // model, end frame, joints, poses, seed
  std::vector<std::string> offsets;  // chain order, the end frame last
  SwapResult swap;                // the requested (or default) swap
  std::vector<SwapResult> pairs;  // with all_pairs: every i < j
};

BreakResult run_break(const BreakConfig& config);

const ExperimentParams& break_params();
BreakConfig break_config(const Args& args);
nlohmann::json run_break_json(const Args& args);

}  // namespace armkin::experiments
