// bench's spec: its fields (bound to BenchConfig; quick picks the budget, the counts given
// replace its own) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/bench.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

namespace {
// A count whose default is the budget's (BenchConfig{} or quick()): set only when given.
template <int BenchConfig::*member>
FieldDecl<BenchConfig> count_field(const char* name, std::string help) {
  Param p{name, ArgKind::kInt, "", "", 1, kMaxBenchCount, {}, std::move(help), "", true};
  return custom_field<BenchConfig>(std::move(p), [name](const Args& args, BenchConfig& c) {
    if (args.given(name)) c.*member = static_cast<int>(args.integer(name));
  });
}
}  // namespace

const Spec<BenchConfig, BenchResult>& bench_spec() {
  using C = BenchConfig;
  const C full{}, quick = C::quick();
  auto budget = [](int full_n, int quick_n) {
    return "default " + std::to_string(full_n) + "; {quick} " + std::to_string(quick_n);
  };
  static const Spec<C, BenchResult> spec({
      .command = "bench",
      .summary = "FK, Jacobian and IK timings beside MuJoCo and KDL, in one run",
      .fields = {seed_field<C>(),
                 count_field<&C::poses>("poses", "random poses for the per-call timings (" +
                                                     budget(full.poses, quick.poses) + ")"),
                 count_field<&C::targets>("targets", "IK targets (" + budget(full.targets, quick.targets) + ")"),
                 custom_field<C>({"quick", ArgKind::kFlag, "", "", 0, 0, {}, "a tiny budget (for tests; the figures are rough)"},
                                 [](const Args& args, C& c) {
                                   if (!args.flag("quick")) return;
                                   C q = C::quick();  // the counts already given stand
                                   q.model = c.model;
                                   q.chain = c.chain;
                                   q.seed = c.seed;
                                   if (args.given("poses")) q.poses = c.poses;
                                   if (args.given("targets")) q.targets = c.targets;
                                   c = q;
                                 }),
                 count_field<&C::batch_poses>("batch_poses", "poses per batch FK run (" +
                                                                 budget(full.batch_poses, quick.batch_poses) + ")")},
      .run = run_bench,
  });
  return spec;
}

}  // namespace armkin::experiments
