// ik's spec: its fields (bound to IkConfig), the mode check, and the JSON of the mode it ran.
#include <nlohmann/json.hpp>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

namespace {
const char* kAxisNames[] = {"x", "y", "z"};

// Values another parameter would silently override: one target runs no batch (its count, KDL's
// comparison, its timing), and the comparison runs KDL's solvers beside armkin's default one
// (no method, no usable check). Refused in both faces, naming both.
void check_exclusive(const Given& given) {
  constexpr const char* kExclusive[][2] = {{"target", "targets"},  {"target", "compare_kdl"}, {"target", "timing"},
                                           {"compare_kdl", "method"}, {"compare_kdl", "usable"}};
  for (const auto& [a, b] : kExclusive)
    if (given(a) && given(b)) throw ParamError("give " + param_mark(a) + " or " + param_mark(b) + ", not both");
}
}  // namespace

nlohmann::json to_json(const experiments::IkSingleResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ik"},
            {"status", to_string(r.ik.status)},
            {"q", r.ik.q},
            {"residual_m", r.ik.residual},
            {"iterations", r.ik.iterations},
            {"restarts", r.ik.restarts},
            {"method", to_string(r.method)},
            {"target", r.target.p_WE},
            {"p_WE", r.p_WE}});
  if (r.target.has_direction) {
    j["direction"] = {{"axis", kAxisNames[r.target.axis]}, {"target", r.target.direction_W}, {"reached", r.axis_W}};
    j["residual_rad"] = r.ik.residual_rad;
  }
  if (r.usable_checked) {
    j["usable"] = r.ik.status == IkStatus::kSolved;
    j["below_floor"] = r.below_floor;
    j["floor_contacts"] = r.floor_contacts;
    j["rejected"] = r.ik.rejected;
  }
  return j;
}

nlohmann::json to_json(const experiments::IkBatchResult& r, bool per_target, bool timing) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ik"},
            {"method", to_string(r.method)},
            {"solved", r.solved},
            {"median_iterations", r.median_iterations},
            {"median_residual_m", r.median_residual_m},
            {"below_floor", r.below_floor},
            {"tolerance_m", r.tolerance_m},
            {"worst_residual_m", r.worst_residual_m}});
  if (timing) j["median_time_us"] = r.median_time_us;
  if (r.usable_checked) {
    j["usable"] = r.usable;
    j["rejected"] = r.rejected;
  }
  if (per_target) {
    j["iterations"] = r.iterations;
    nlohmann::json st = nlohmann::json::array();
    for (IkStatus s : r.status) st.push_back(to_string(s));
    j["status"] = st;
    j["residual_m"] = r.residual_m;
  }
  return j;
}

nlohmann::json to_json(const experiments::IkCompareResult& r, bool timing) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows) {
    rows.push_back({{"solver", row.solver},
                    {"task", row.task},
                    {"seed", row.seed},
                    {"tolerance", row.tolerance},
                    {"targets", row.targets},
                    {"solved", row.solved},
                    {"median_residual_m", row.median_residual_m}});
    if (timing) rows.back()["median_time_us"] = row.median_time_us;
  }
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ik --compare-kdl"}, {"rows", rows}});
  return j;
}


const Spec<IkConfig, IkRunResult>& ik_spec() {
  using C = IkConfig;
  static const Spec<C, IkRunResult> spec({
      .command = "ik",
      .summary = "inverse kinematics: one target, or the lesson's batch of targets",
      .fields = {Field(&C::target, "target", "solve one target X,Y,Z (m, world frame)").unit("m"),
                 Field(&C::direction, "direction", "also point an end-frame axis: AXIS:DX,DY,DZ (axis x, y or z)"),
                 Field(&C::from, "from_", "first seed Q1,...,QN within the limits (default: the solver's seeds)"),
                 ik_method_field<C>("solver: default or dls (the lesson's)"),
                 Field(&C::usable, "usable", "reject solutions in which an arm geom penetrates the floor"),
                 targets_field<C>(kMaxIkTargets, "batch: number of targets (at most 100000)"),
                 seed_field<C>(),
                 Field(&C::compare_kdl, "compare_kdl", "batch: armkin beside Orocos KDL's LMA and NR_JL"),
                 Field(&C::timing, "timing", "batch: add the wall-clock median_time_us to the result (not deterministic)")},
      .run = run_ik,
      .json =
          [](const IkRunResult& r, const C& c) {
            switch (r.mode) {
              case IkMode::kSingle:
                return to_json(r.single);
              case IkMode::kCompareKdl:
                return to_json(r.compare, c.timing);
              case IkMode::kBatch:
                break;
            }
            return to_json(r.batch, true, c.timing);
          },
      .validate =
          [](const C& c, const Given& given) {
            check_exclusive(given);
            ik_mode(c);
          },
  });
  return spec;
}

}  // namespace armkin::experiments
