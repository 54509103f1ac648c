#include "armkin/mujoco/messages.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>

#include "armkin/error.hpp"

namespace armkin::mj {

namespace {

// The sink the handlers report to. Guarded by g_mutex; set and cleared only by MessageSink.
std::mutex g_mutex;
MessageSink* g_sink = nullptr;

void on_warning(const char* msg) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_sink) g_sink->add_warning(one_line(msg ? msg : ""));
}

// MuJoCo's error handler must not return into the code that failed: leave by an exception,
// which the caller sees as bad input (every mju_error armkin can reach comes from the model or
// from the sizes it asks for).
[[noreturn]] void on_error(const char* msg) { throw InputError("MuJoCo error: " + one_line(msg ? msg : "")); }

}  // namespace

std::string one_line(const std::string& text) {
  std::string s = text;
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  const auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(' ');
  std::string out;
  for (size_t i = first; i <= last; ++i)  // runs of spaces become one
    if (s[i] != ' ' || out.empty() || out.back() != ' ') out += s[i];
  return out;
}

MessageSink::MessageSink() {
  std::lock_guard<std::mutex> lock(g_mutex);
  previous_ = g_sink;
  previous_warning_ = mju_user_warning;
  previous_error_ = mju_user_error;
  g_sink = this;
  mju_user_warning = on_warning;
  mju_user_error = on_error;
}

MessageSink::~MessageSink() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_sink = previous_;
  mju_user_warning = previous_warning_;
  mju_user_error = previous_error_;
}

void MessageSink::add_warning(std::string text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::find(warnings_.begin(), warnings_.end(), text) == warnings_.end()) warnings_.push_back(std::move(text));
}

std::vector<std::string> MessageSink::warnings() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return warnings_;
}

void MessageSink::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  warnings_.clear();
}

}  // namespace armkin::mj
