// Experiment 1: armkin's FK against mj_kinematics, and the same FK broken on purpose.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include <nlohmann/json_fwd.hpp>

#include "armkin/experiments/params.hpp"
#include "armkin/experiments/run_info.hpp"
#include "armkin/text.hpp"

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

inline constexpr EnumName<OffsetsFrom> kOffsetsFromNames[] = {
    {OffsetsFrom::kCompiled, "compiled", "MuJoCo's compiled model"}, {OffsetsFrom::kText, "text", "the model file as written"}};
inline constexpr EnumName<Reader> kReaderNames[] = {{Reader::kMujoco, "mujoco"}, {Reader::kUrdfdom, "urdfdom"}};

template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp

struct FkDiffConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  int poses = 2000;
  uint64_t seed = 1;
  OffsetsFrom offsets_from = OffsetsFrom::kCompiled;
  Reader reader = Reader::kMujoco;
  bool per_body = false;  // the JSON's frame-by-frame gaps at the worst pose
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

// The result as the JSON object --json prints (per_body: the frame-by-frame gaps), and the spec
// (src/experiments/fk_diff/spec.cpp): its fields, its config from a face's values, its run.
nlohmann::json to_json(const FkDiffResult& r, bool per_body = false);
const Spec<FkDiffConfig, FkDiffResult>& fk_diff_spec();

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

nlohmann::json to_json(const BreakResult& r);
const Spec<BreakConfig, BreakResult>& break_spec();

}  // namespace armkin::experiments
