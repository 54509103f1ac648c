// The same seed gives the same bytes: every experiment's --json, run twice with small counts, is
// compared byte for byte. Only bench and an explicit --timing carry wall-clock figures.
#include <filesystem>
#include <string>

#include "cli_helpers.hpp"
#include "temp_dir.hpp"

namespace armkin::test {
namespace {

// `armkin args` run twice: both exit with code (ik exits 1 when the target is not reached) and
// print the same bytes, which it returns.
std::string twice(const std::string& args, int code = 0) {
  SCOPED_TRACE("armkin " + args);
  const RunResult a = run_armkin(args), b = run_armkin(args);
  EXPECT_EQ(a.code, code) << a.err;
  EXPECT_EQ(b.code, code) << b.err;
  EXPECT_FALSE(a.out.empty());
  EXPECT_EQ(a.out, b.out);
  return a.out;
}

// The same bytes twice, and no wall-clock field without --timing.
void same_bytes_twice(const std::string& args, int code = 0) {
  const std::string out = twice(args, code);
  EXPECT_EQ(out.find("time_us"), std::string::npos) << "a wall-clock field without --timing: " << args;
  EXPECT_EQ(out.find("seconds\""), std::string::npos) << "a wall-clock field without --timing: " << args;
}

TEST(JsonDeterminism, GeometryExperiments) {
  same_bytes_twice("fk-diff --poses 50 --seed 7 --per-body --json");
  same_bytes_twice("break --poses 50 --seed 7 --all-pairs --json");
  same_bytes_twice("jacobian-diff --poses 30 --seed 7 --json");
  same_bytes_twice("eps-sweep --poses 10 --seed 7 --json");
  same_bytes_twice("rank --poses 50 --seed 7 --json");
}

TEST(JsonDeterminism, IkExperiments) {
  same_bytes_twice("ik --targets 30 --seed 7 --json");
  same_bytes_twice("ik --targets 10 --seed 7 --method dls --json");
  same_bytes_twice("ik --targets 6 --seed 7 --usable --json");
  same_bytes_twice("ik --target 0.2,0,0.15 --seed 7 --json");
  same_bytes_twice("ik --target 0.2,0,0.15 --direction z:0,0,-1 --seed 7 --json", 1);  // not reachable
#ifdef ARMKIN_HAVE_KDL
  same_bytes_twice("ik --compare-kdl --targets 10 --seed 7 --json");
#endif
}

TEST(JsonDeterminism, TimingComesBackOnlyWhenAskedFor) {
  const RunResult r = run_armkin("ik --targets 5 --timing --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.json().contains("median_time_us"));
}

TEST(JsonDeterminism, PhysicsExperiments) {
  // `seconds` here is the simulated time (a config value), not wall time.
  for (const char* args : {"settle --targets 3 --seconds 0.3 --seed 7 --per-pose --json",
                           "kp-sweep --targets 2 --seconds 0.3 --kp-list 500,2000 --seed 7 --json",
                           "ladder --targets 2 --seconds 0.3 --seed 7 --json"})
    EXPECT_EQ(twice(args).find("time_us"), std::string::npos) << args;
}

TEST(JsonDeterminism, LessonQuick) {
  const auto dir = armkin::test::test_temp_dir() / "determinism";
  const std::string out = twice("lesson --quick --seed 3 --json --out " + dir.string());
  EXPECT_FALSE(nlohmann::json::parse(out).contains("total_seconds"));
  EXPECT_EQ(slurp(dir / "results.json"), out);
  std::filesystem::remove_all(dir);
}

// With --timing, the wall-clock fields are the only ones that differ between two runs of the same
// seeds, and each of them says so in its name ("time" or "seconds"): dropping every such key
// leaves the same JSON. The seeds run on the pool, so this also sees a result that depends on
// which thread ran which seed.
void drop_timing(nlohmann::json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (it.key().find("time") != std::string::npos || it.key().find("seconds") != std::string::npos)
        it = j.erase(it);
      else
        drop_timing(*it++);
    }
  } else if (j.is_array()) {
    for (auto& v : j) drop_timing(v);
  }
}

TEST(JsonDeterminism, LessonSeedsDifferOnlyInTheirTimingFields) {
  const auto dir = armkin::test::test_temp_dir() / "determinism-timing";
  const std::string args = "lesson --quick --seeds 3 --seed 5 --timing --no-render --json --out " + dir.string();
  const RunResult a = run_armkin(args), b = run_armkin(args);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  nlohmann::json ja = a.json(), jb = b.json();
  EXPECT_TRUE(ja.contains("total_seconds"));
  EXPECT_TRUE(ja.contains("seeds_seconds"));
  EXPECT_EQ(ja.at("seeds"), 3);
  drop_timing(ja);
  drop_timing(jb);
  EXPECT_EQ(ja.dump(), jb.dump());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace armkin::test
