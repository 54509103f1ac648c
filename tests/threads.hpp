// The threads of this process, for the tests that check a pool leaves none behind.
#pragma once

#include <dirent.h>

#include <chrono>
#include <thread>

namespace armkin::test {

// The entries of /proc/self/task, or -1 when it cannot be read.
inline int live_threads() {
  int n = 0;
  DIR* d = opendir("/proc/self/task");
  if (!d) return -1;
  while (const dirent* e = readdir(d)) n += e->d_name[0] != '.';
  closedir(d);
  return n;
}

// live_threads() once it equals `expected`, or after 2 s whatever it is then. A joined thread
// can still be listed for a moment: pthread_join returns when the kernel clears the thread's id
// on exit, before the kernel removes the thread from /proc/self/task.
inline int live_threads_settled(int expected) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  int n = live_threads();
  while (n != expected && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    n = live_threads();
  }
  return n;
}

}  // namespace armkin::test
