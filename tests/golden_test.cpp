// The golden copy: every experiment, run as a user runs it with --json (small counts, seeds 1 and
// 7), against the output stored in tests/golden/. It guards "no figure changes" across refactors.
//
// How a run is compared with its golden file:
//   - strings, booleans, integers (counts, poses, iterations, groups, indices) and array lengths:
//     identical (a rounding-level figure printed in a string, such as the ladder's "4.4e-16 N m",
//     as the lesson's rows below); a key missing on either side is a difference;
//   - floats: equal to a relative 1e-6 (finer than any figure the tables print);
//   - rounding-level floats (|golden| < 1e-9: FK and Jacobian gaps against MuJoCo, IK residuals):
//     only the threshold they sit under must hold: 1e-15, 1e-14, 1e-12 or 1e-9, the first that is
//     at least twice the golden value (so 2.7e-16 m must stay under 1e-15 m);
//   - wall-clock fields (kExcluded below) are not stored and not compared;
//   - the model path is stored relative to the source tree.
// ARMKIN_BINARY_OVERRIDE=path runs another build's armkin against the same files (cli_helpers.hpp).
// The lesson's rows are compared from its JSON (results.json's "sections", which the terminal,
// report.html and report.md print): each row's label, the lesson's figure, ours, our spread and the
// verdict, and each section's setting; a figure's numbers must print the same (the rounding-level
// ones under the same threshold as above). The prose (titles, the whys, the damping's note) is
// dropped on both sides (drop_prose): rewording the report needs no regeneration.
//
// The cases whose output depends on the MuJoCo version are stored per version
// (tests/golden/mujoco-X.Y.Z/): the Release pass checks the default build's (PyPI's MuJoCo), the
// sanitized pass Debian's 2.2.2. A version with no folder fails; it never passes unchecked.
//
// When your change alters a field on purpose (a renamed key, a new field, a different count),
// regenerate the files, then read the diff and say in your commit which fields changed and why:
//   ARMKIN_UPDATE_GOLDEN=1 build/tests/golden_test            # all cases
//   ARMKIN_UPDATE_GOLDEN=1 build/tests/golden_test --gtest_filter='*ik_batch*'   # some
//   git diff tests/golden/
// In update mode each test writes its file and is reported as skipped, so a normal run is needed
// afterwards to see it pass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "armkin/mujoco/version.hpp"
#include "cli_helpers.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using armkin::test::run_armkin;
using armkin::test::RunResult;
using armkin::test::slurp;
using nlohmann::json;

struct Case {
  std::string name;  // file stem in tests/golden/
  std::string args;  // without --seed and --json
  bool needs_kdl = false;
  // Depends on the MuJoCo version (its version string, the gaps against it, the physics): stored
  // per version in tests/golden/mujoco-X.Y.Z/, checked by the build that links that version.
  bool per_version = false;
};

// Small counts, so that the whole set runs in seconds; together they touch every experiment and
// every per-item array the JSON carries.
const std::vector<Case> kCases = {
    {"fk_diff", "fk-diff --poses 200 --per-body", false, true},
    {"break", "break --all-pairs --poses 200"},
    {"jacobian_diff", "jacobian-diff --poses 100", false, true},
    {"eps_sweep", "eps-sweep --poses 20"},
    {"rank", "rank --poses 100"},
    {"ik_single", "ik --target 0.2,0,0.15"},
    {"ik_single_direction", "ik --target 0.25,0.05,0.1 --direction z:0,0,-1"},
    {"ik_batch", "ik --targets 40"},
    {"ik_batch_dls", "ik --targets 40 --method dls"},
    {"ik_batch_usable", "ik --targets 40 --usable"},
    {"ik_compare_kdl", "ik --compare-kdl --targets 16", true},
    {"settle", "settle --targets 10 --seconds 1 --per-pose", false, true},
    {"settle_gravity_comp", "settle --targets 10 --seconds 1 --gravity-comp", false, true},
    {"kp_sweep", "kp-sweep --targets 6 --seconds 0.5", false, true},
    {"ladder", "ladder --targets 10 --seconds 1", false, true},
    {"lesson_quick", "lesson --quick --seeds 3", false, true},
};

// Wall-clock fields: a key with one of these names is dropped wherever it appears, except
// "seconds", which is wall time only at the top of the lesson's results (elsewhere it is the
// simulated time per pose).
const std::vector<std::string> kExcluded = {"median_time_us", "median_us", "total_seconds", "lma_us",
                                            "nr_jl_us"};

bool update_mode() {
  const char* v = std::getenv("ARMKIN_UPDATE_GOLDEN");
  return v && *v && std::string(v) != "0";
}

fs::path golden_dir() { return fs::path(ARMKIN_SOURCE_DIR) / "tests" / "golden"; }
// Where a case's files are: the version's folder for the cases that depend on it.
fs::path golden_dir(const Case& c) {
  return c.per_version ? golden_dir() / ("mujoco-" + armkin::mj::version()) : golden_dir();
}

// The embedded models' paths differ by checkout (and by install prefix): keep what follows models/.
std::string relative_paths(const std::string& text) {
  static const std::regex checkout(R"([^\s"'`]*/models/)");
  return std::regex_replace(text, checkout, "$$SOURCE/models/");
}

// The lesson's pictures are left out on both sides: whether they are drawn depends on the machine
// (libOSMesa), and what they show (files, cameras, pixel points) is cmd_lesson_test.cpp's.
void drop_pictures(json& j) {
  if (!j.is_object() || j.value("command", "") != "lesson") return;
  j.erase("pictures");
  j.erase("pictures_note");
}

// The lesson sections' prose: titles and whys, on both sides.
void drop_prose(json& j) {
  if (!j.is_object() || j.value("command", "") != "lesson" || !j.contains("sections")) return;
  for (auto& s : j["sections"]) {
    s.erase("title");
    s.erase("why");
    if (s.contains("setting") && s["setting"].is_object()) s["setting"].erase("damping_lambda_note");
    for (auto& r : s["rows"]) r.erase("why");
  }
}

void normalise(json& j, bool top) {
  if (j.is_object()) {
    for (const auto& key : kExcluded) j.erase(key);
    if (top && j.value("command", "") == "lesson") j.erase("seconds");
    if (top) drop_pictures(j);
    if (top) drop_prose(j);
    for (auto& [key, value] : j.items()) normalise(value, false);
  } else if (j.is_array()) {
    for (auto& v : j) normalise(v, false);
  } else if (j.is_string()) {
    j = relative_paths(j.get<std::string>());
  }
}

// The threshold a rounding-level golden value sits under.
double rounding_threshold(double golden) {
  for (double t : {1e-15, 1e-14, 1e-12, 1e-9})
    if (t >= 2 * std::abs(golden)) return t;
  return 1e-9;
}

bool same_number(double golden, double now) {
  if (std::abs(golden) < 1e-9) return std::abs(now) < rounding_threshold(golden);
  return std::abs(now - golden) <= 1e-6 * std::abs(golden);
}

void compare_words(const std::string& golden, const std::string& now, const std::string& where,
                   std::vector<std::string>& out);

void compare(const json& golden, const json& now, const std::string& path, std::vector<std::string>& out) {
  auto differ = [&](const std::string& what) {
    if (out.size() < 30) out.push_back(path + ": " + what);
  };
  if (golden.is_number_float() || now.is_number_float()) {
    if (!golden.is_number() || !now.is_number())
      differ("golden " + golden.dump() + ", now " + now.dump());
    else if (!same_number(golden.get<double>(), now.get<double>()))
      differ("golden " + golden.dump() + ", now " + now.dump());
    return;
  }
  if (golden.is_number_integer() && now.is_number_integer()) {  // signed or not, as parsed
    if (golden.dump() != now.dump()) differ("golden " + golden.dump() + ", now " + now.dump());
    return;
  }
  if (golden.type() != now.type()) return differ("golden " + golden.dump() + ", now " + now.dump());
  if (golden.is_object()) {
    for (const auto& [key, value] : golden.items()) {
      if (!now.contains(key))
        differ("key '" + key + "' is gone");
      else
        compare(value, now[key], path + "/" + key, out);
    }
    for (const auto& [key, value] : now.items())
      if (!golden.contains(key)) differ("new key '" + key + "'");
  } else if (golden.is_array()) {
    if (golden.size() != now.size())
      return differ("golden has " + std::to_string(golden.size()) + " entries, now " + std::to_string(now.size()));
    for (size_t i = 0; i < golden.size(); ++i) compare(golden[i], now[i], path + "/" + std::to_string(i), out);
  } else if (golden.is_string()) {  // a figure printed in a string: as the report's rows are compared
    compare_words(golden.get<std::string>(), now.get<std::string>(), path, out);
  } else if (golden != now) {
    differ("golden " + golden.dump() + ", now " + now.dump());
  }
}

// Word by word; a word that is a number (optionally with a sign, a unit or punctuation after it
// is split off by the regex) is compared as a printed figure.
void compare_words(const std::string& golden, const std::string& now, const std::string& where,
                   std::vector<std::string>& out) {
  static const std::regex word(R"([-+]?\d+(\.\d+)?([eE][-+]?\d+)?|[^\s\d]+|\d+)");
  auto words = [](const std::string& s) {
    std::vector<std::string> w;
    for (auto it = std::sregex_iterator(s.begin(), s.end(), word); it != std::sregex_iterator(); ++it)
      w.push_back(it->str());
    return w;
  };
  const auto g = words(golden), n = words(now);
  bool same = g.size() == n.size();
  for (size_t i = 0; same && i < g.size(); ++i) {
    if (g[i] == n[i]) continue;
    char* end_g = nullptr;
    char* end_n = nullptr;
    const double vg = std::strtod(g[i].c_str(), &end_g), vn = std::strtod(n[i].c_str(), &end_n);
    const bool numbers = *end_g == '\0' && *end_n == '\0' && !g[i].empty() && !n[i].empty();
    same = numbers && std::abs(vg) < 1e-9 && std::abs(vn) < rounding_threshold(vg);
  }
  if (!same && out.size() < 30) out.push_back(where + ": golden '" + golden + "', now '" + now + "'");
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

struct Param {
  Case c;
  int seed;
};

class Golden : public ::testing::TestWithParam<Param> {};

TEST_P(Golden, MatchesTheStoredRun) {
  const auto& [c, seed] = GetParam();
#ifndef ARMKIN_HAVE_KDL
  if (c.needs_kdl) GTEST_SKIP() << "this build has no KDL";
#endif
  const std::string stem = c.name + "-seed" + std::to_string(seed);
  const fs::path out_dir = armkin::test::test_temp_dir() / "golden";
  std::string args = c.args + " --seed " + std::to_string(seed) + " --json";
  const bool lesson = c.args.rfind("lesson", 0) == 0;
  if (lesson) args += " --out " + out_dir.string();
  const RunResult r = run_armkin(args);
  // ik --target exits 1 when it finds no solution, and still prints its JSON: the code is stored.
  ASSERT_TRUE(r.code == 0 || r.code == 1) << "armkin " << args << "\n" << r.err;
  json now = r.json();
  normalise(now, true);
  now["exit_code"] = r.code;
  fs::remove_all(out_dir);

  const fs::path json_file = golden_dir(c) / (stem + ".json");
  if (update_mode()) {
    write(json_file, now.dump(2) + "\n");
    GTEST_SKIP() << "wrote " << json_file;
  }
  ASSERT_TRUE(fs::exists(json_file)) << json_file << " is missing; see the comment at the top of golden_test.cpp";
  std::vector<std::string> diffs;
  json golden = json::parse(slurp(json_file));
  drop_pictures(golden);
  drop_prose(golden);
  compare(golden, now, "", diffs);
  std::string all;
  for (const auto& d : diffs) all += "\n  " + d;
  EXPECT_TRUE(diffs.empty()) << "armkin " << args << " differs from " << json_file << ":" << all
                             << "\nIf the change is intended, regenerate (see golden_test.cpp).";
}

std::vector<Param> params() {
  std::vector<Param> p;
  for (const auto& c : kCases)
    for (int seed : {1, 7}) p.push_back({c, seed});
  return p;
}

INSTANTIATE_TEST_SUITE_P(Runs, Golden, ::testing::ValuesIn(params()), [](const auto& info) {
  return info.param.c.name + "_seed" + std::to_string(info.param.seed);
});

// The comparison itself must be able to fail.
TEST(GoldenCompare, SeesEveryKindOfDifference) {
  std::vector<std::string> d;
  compare(json{{"n", 3}, {"x", 0.25}, {"gap", 2.7e-16}, {"s", "a"}, {"v", {1, 2}}},
          json{{"n", 4}, {"x", 0.2501}, {"gap", 1.1e-15}, {"s", "b"}, {"v", {1}}, {"extra", 1}}, "", d);
  EXPECT_EQ(d.size(), 6u);  // n, x, gap over its 1e-15 threshold, s, v's length, the new key
  d.clear();
  compare(json{{"x", 0.25}, {"gap", 2.7e-16}, {"zero", 0.0}}, json{{"x", 0.25 * (1 + 1e-9)}, {"gap", 9e-16}, {"zero", 5e-16}},
          "", d);
  EXPECT_TRUE(d.empty());
  d.clear();
  compare_words("2.72e-16 m, median 0.218 mm", "3.1e-16 m, median 0.219 mm", "cell", d);
  EXPECT_EQ(d.size(), 1u);  // 0.218 -> 0.219; the rounding-level gap stays under 1e-15
  d.clear();
  compare(json{{"gap", "6.66e-16 N m"}, {"ours", "0.27 mm"}, {"unit", "6.66e-16 N m"}},
          json{{"gap", "4.44e-16 N m"}, {"ours", "0.28 mm"}, {"unit", "4.44e-16 N"}}, "", d);
  EXPECT_EQ(d.size(), 2u);  // a figure in a string as in a row: 0.27 -> 0.28 and the lost "m" seen
}

// The lesson's rows: a figure, ours, the spread or a verdict that changes is seen; the prose (the
// titles and whys) is not compared.
TEST(GoldenCompare, SeesTheLessonRowsAndNotTheProse) {
  const json golden = json::parse(R"({"command": "lesson", "sections": [{"id": "settle", "title": "T", "why": "w",
      "setting": {"method": "dls", "damping_lambda_note": "n"},
      "rows": [{"quantity": "gap", "lesson": "0.22 mm", "ours": "0.218 mm", "verdict": "within our spread",
                "spread": {"seeds": 3, "median": 2.2e-4, "p10": 2e-4, "p90": 2.4e-4}, "why": null},
               {"quantity": "fk", "lesson": "3.5e-16 m", "ours": "2.7e-16 m", "verdict": "agrees", "spread": null}]}]})");
  auto diffs = [&](const std::function<void(json&)>& change) {
    json g = golden, n = golden;
    change(n);
    normalise(n, true);
    normalise(g, true);
    std::vector<std::string> d;
    compare(g, n, "", d);
    return d.size();
  };
  EXPECT_EQ(diffs([](json&) {}), 0u);
  EXPECT_EQ(diffs([](json& n) {
              n["sections"][0]["title"] = "other words";
              n["sections"][0]["why"] = "reworded";
              n["sections"][0]["setting"]["damping_lambda_note"] = "reworded";
              n["sections"][0]["rows"][0]["why"] = "a new why";
            }),
            0u);
  EXPECT_EQ(diffs([](json& n) { n["sections"][0]["rows"][0]["ours"] = "0.219 mm"; }), 1u);
  EXPECT_EQ(diffs([](json& n) { n["sections"][0]["rows"][1]["ours"] = "3.1e-16 m"; }), 0u);  // under 1e-15
  EXPECT_EQ(diffs([](json& n) { n["sections"][0]["rows"][0]["verdict"] = "outside our spread"; }), 1u);
  EXPECT_EQ(diffs([](json& n) { n["sections"][0]["rows"][0]["spread"]["p90"] = 2.5e-4; }), 1u);
  EXPECT_EQ(diffs([](json& n) { n["sections"][0]["setting"]["method"] = "default"; }), 1u);
  EXPECT_EQ(diffs([](json& n) { n["sections"][0]["rows"].erase(1); }), 1u);
}

}  // namespace
