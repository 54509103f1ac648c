// The one progress display on stderr (`armkin lesson`, `armkin workspace`): silent unless stderr
// is a terminal, and drawn only once the current step has run for a second.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace armkin::cli {

class Progress {
 public:
  // `steps`: how many step() calls make the whole run (0: one job, told by done()).
  explicit Progress(int steps = 0);
  Progress(int steps, bool enabled);  // enabled false: draws nothing (tests, pipes)
  ~Progress();                        // stops drawing and clears the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // The next step starts.
  void step(const std::string& name);
  // How far the current step is (thread-safe; called from the work's own threads).
  void done(const std::string& name, int64_t done, int64_t total);

 private:
  void loop();
  void draw(double t);
  using Clock = std::chrono::steady_clock;
  const int steps_;
  const bool enabled_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, drawn_ = false;
  int step_ = 0;
  std::string name_;
  int64_t done_ = 0, total_ = 0;
  Clock::time_point started_ = Clock::now();
  std::thread thread_;
};

}  // namespace armkin::cli
