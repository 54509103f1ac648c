// A test seam for BatchWorkspace's failure path (tests/batch_test.cpp). Not part of the public API.
#pragma once

namespace armkin::detail {

// When set, called before worker thread `worker` (1 to threads - 1) is started; it may throw, as
// std::thread's constructor throws std::system_error when the system refuses a thread. Null in
// every program but the tests.
extern void (*batch_before_thread_start)(int worker);

}  // namespace armkin::detail
