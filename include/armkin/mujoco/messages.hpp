// MuJoCo's own messages (mju_warning, mju_error), taken off stdout. MuJoCo prints a warning on
// stdout by default (the XML parser's "XML contains a 'NaN'", a simulation's first instability),
// which would break a command's JSON; and its default error handler exits the process.
#pragma once

#include <mutex>
#include <string>
#include <vector>

namespace armkin::mj {

// While a MessageSink is alive, MuJoCo's warnings are collected here (each distinct text once,
// in the order they first appeared) and MuJoCo's errors throw InputError("MuJoCo error: ...")
// from inside the MuJoCo call that raised them. The previous handlers come back on destruction.
// One sink at a time per process (a nested one takes over until it ends); thread-safe, so that
// experiments on worker threads report to it too. The library never prints them: the caller
// decides (the command line prints the warnings on stderr once the command has succeeded).
class MessageSink {
 public:
  MessageSink();
  ~MessageSink();
  MessageSink(const MessageSink&) = delete;
  MessageSink& operator=(const MessageSink&) = delete;

  std::vector<std::string> warnings() const;
  void clear();

  // Used by the handlers; public so that they need no friendship.
  void add_warning(std::string text);

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> warnings_;
  MessageSink* previous_ = nullptr;
  void (*previous_warning_)(const char*) = nullptr;
  void (*previous_error_)(const char*) = nullptr;
};

// MuJoCo's text on one line: newlines and tabs become spaces, the ends are trimmed.
std::string one_line(const std::string& text);

}  // namespace armkin::mj
