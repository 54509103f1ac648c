// The threads of this process, for the tests that check a pool leaves none behind.
#pragma once

#include <dirent.h>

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

}  // namespace armkin::test
