#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace armkin::cli {

Progress::Progress(int steps) : Progress(steps, isatty(STDERR_FILENO) != 0) {}

Progress::Progress(int steps, bool enabled) : steps_(steps), enabled_(enabled) {
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

Progress::~Progress() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Progress::step(const std::string& name) {
  std::lock_guard lock(mutex_);
  ++step_;
  name_ = name;
  done_ = total_ = 0;
  started_ = Clock::now();
}

void Progress::done(const std::string& name, int64_t done, int64_t total) {
  std::lock_guard lock(mutex_);
  if (name != name_) {
    name_ = name;
    started_ = Clock::now();
  }
  done_ = done;
  total_ = total;
}

void Progress::loop() {
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return stop_; })) {
    const double t = std::chrono::duration<double>(Clock::now() - started_).count();
    if (t >= 1.0 && !name_.empty()) draw(t);
  }
  if (drawn_) std::fputs("\r\033[K", stderr);
}

// Called with the lock held.
void Progress::draw(double t) {
  constexpr int kWidth = 24;
  // The bar: the steps finished, or the current job's share.
  const double part = total_ > 0                ? static_cast<double>(done_) / static_cast<double>(total_)
                      : steps_ > 0 ? static_cast<double>(step_ - 1) / steps_
                                   : 0.0;
  const int filled = std::clamp(static_cast<int>(kWidth * part), 0, kWidth - 1);
  static const char* const kSpin = "|/-\\";
  const int spin = static_cast<int>(t * 8) % 4;
  const std::string count = steps_ > 0    ? std::to_string(step_) + "/" + std::to_string(steps_) + " "
                            : total_ > 0 ? std::to_string(static_cast<int>(100 * part)) + "% "
                                         : std::string();
  std::fprintf(stderr, "\r\033[K[%s%c%s] %s%s  %.1f s", std::string(filled, '#').c_str(), kSpin[spin],
               std::string(kWidth - filled - 1, '.').c_str(), count.c_str(), name_.c_str(), t);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace armkin::cli
