// Runs the armkin executable as a user would and captures its exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>

#include "temp_dir.hpp"

namespace armkin::test {

struct RunResult {
  int code = -1;
  std::string out, err;
  nlohmann::json json() const { return nlohmann::json::parse(out); }
  int err_lines() const {
    int n = 0;
    for (char c : err) n += c == '\n';
    return n;
  }
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The tool under test: this build's, or ARMKIN_BINARY_OVERRIDE (to run the CLI tests, or compare
// the golden copy, against another build).
inline std::string armkin_binary() {
  const char* other = std::getenv("ARMKIN_BINARY_OVERRIDE");
  return other && *other ? other : ARMKIN_BINARY;
}

// args is passed to /bin/sh, so quote as in a shell. wrapper, when given, is a command that runs
// the tool (its arguments follow), e.g. `timeout -s KILL 10` for a case that could hang (a FIFO
// as input): killed, exit code 137.
inline RunResult run_armkin(const std::string& args, const std::string& wrapper = "") {
  static int counter = 0;
  const auto dir = test_temp_dir() / "cli";
  std::filesystem::create_directories(dir);
  const auto out = dir / ("out" + std::to_string(counter));
  const auto err = dir / ("err" + std::to_string(counter++));
  const std::string cmd = (wrapper.empty() ? "" : wrapper + " ") + armkin_binary() + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Bad input: exit code 2, exactly one line on stderr, containing `needle`.
inline void expect_bad_input(const std::string& args, const std::string& needle) {
  SCOPED_TRACE("armkin " + args);
  const RunResult r = run_armkin(args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr: " << r.err;
}

// The --json output of a run that must succeed. A failed run throws, which fails the test with
// the command and its stderr (as ASSERT_EQ on the exit code would).
inline nlohmann::json json_of(const std::string& args) {
  const RunResult r = run_armkin(args);
  if (r.code != 0) throw std::runtime_error("armkin " + args + " exited " + std::to_string(r.code) + ": " + r.err);
  return r.json();
}

// Each of keys is in j (a JSON object).
inline void expect_keys(const nlohmann::json& j, std::initializer_list<const char*> keys) {
  for (const char* key : keys) EXPECT_TRUE(j.contains(key)) << key;
}

}  // namespace armkin::test
