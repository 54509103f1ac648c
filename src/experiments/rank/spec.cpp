// rank's spec: its fields (bound to RankConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

namespace {
nlohmann::json singular_json(const experiments::SingularStats& s) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}};
}
}  // namespace

namespace {
nlohmann::json ranks_json(const std::vector<experiments::RankCount>& counts) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : counts) j.push_back({{"rank", c.rank}, {"poses", c.poses}});
  return j;
}
}  // namespace

namespace {
nlohmann::json nearest_json(const std::vector<experiments::SingularPose>& poses,
                            const std::vector<std::string>& joints) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : poses) {
    nlohmann::json q = nlohmann::json::object();
    for (size_t c = 0; c < joints.size(); ++c) q[joints[c]] = p.q[c];
    j.push_back({{"pose", p.pose},
                 {"min_singular_full", p.min_singular_full},
                 {"min_singular_position", p.min_singular_position},
                 {"q", q}});
  }
  return j;
}
}  // namespace

nlohmann::json to_json(const experiments::RankResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "rank"},
            {"rel_tol", r.rel_tol},
            {"rank_full", r.rank_full},
            {"rank_position", r.rank_position},
            {"ranks_full", ranks_json(r.ranks_full)},
            {"ranks_position", ranks_json(r.ranks_position)},
            {"min_singular", singular_json(r.min_singular)},
            {"min_singular_position", singular_json(r.min_singular_position)},
            {"nearest_full", nearest_json(r.nearest_full, r.run.joints)},
            {"nearest_position", nearest_json(r.nearest_position, r.run.joints)}});
  return j;
}


const Spec<RankConfig, RankResult>& rank_spec() {
  static const Spec<RankConfig, RankResult> spec({"rank", "rank and smallest singular value of the Jacobian",
                                                  poses_and_seed<RankConfig>(kMaxPoses), run_rank});
  return spec;
}

}  // namespace armkin::experiments
