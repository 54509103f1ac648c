#include "armkin/experiments/limits.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <thread>

#include "armkin/error.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/random.hpp"
#include "armkin/spatial.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {
[[noreturn]] void refuse_count(const std::string& flag, const std::string& value, long long max) {
  throw ParamError(flag + " must be from 1 to " + std::to_string(max) + ", got " + value);
}
}  // namespace

void check_count(const std::string& flag, long long value, long long max) {
  if (value < 1 || value > max) refuse_count(flag, std::to_string(value), max);
}

void check_threads(long long threads) { check_count("{threads}"_marks, threads, kMaxThreads); }

void refuse_threads(const std::string& text) { refuse_count("{threads}"_marks, text, kMaxThreads); }

int default_threads(long long items) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return items >= kParallelFrom ? std::min(cores, kMaxThreads) : 1;
}

void check_target_range(const double* p_W, long count, const std::string& name) {
  static_assert(kMaxTargetM == 1e6, "the message below says 1e6 m");
  for (long i = 0; i < count; ++i)
    if (!(std::fabs(p_W[i]) <= kMaxTargetM))
      throw ParamError(param_mark(name) + " is too far: each coordinate must be within 1e6 m of the origin, got " +
                       number_text(p_W[i]) + (count > 3 ? " (row " + std::to_string(i / 3) + ")" : ""));
}

void check_joint_limits(const Chain& chain, const double* q, const std::string& name) {
  for (int c = 0; c < chain.dof(); ++c) {
    const Range r = limit_range(chain, c);
    if (!std::isfinite(q[c]) || q[c] < r.lower || q[c] > r.upper)
      throw ParamError(param_mark(name) + " " + chain.coord_names()[c] + " = " + number_text(q[c]) +
                       " is outside its limits [" + number_text(r.lower) + ", " + number_text(r.upper) + "]");
  }
}

void check_direction(const IkDirection& d, const std::string& name) {
  const std::string flag = param_mark(name);
  if (d.axis < 0 || d.axis > 2) throw ParamError("unknown axis " + std::to_string(d.axis) + " in " + flag + "; axes: x, y, z");
  for (double v : d.direction_W)
    if (!std::isfinite(v)) throw ParamError(flag + " must be three finite numbers");
  Vec3 unit;
  if (!normalized(d.direction_W, unit)) throw ParamError(flag + " must not be the zero vector");
}

namespace {

// The bytes mapped now (VmSize), from /proc/self/statm; -1 when unknown.
double mapped_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return -1;
  unsigned long long pages = 0;
  const bool ok = std::fscanf(f, "%llu", &pages) == 1;
  std::fclose(f);
  const long page = sysconf(_SC_PAGE_SIZE);
  return ok && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : -1;
}

struct Request {
  double bytes;
  std::string head, detail, tail;
};
thread_local std::optional<Request> t_request;  // the live (or just failed) MemoryRequest

}  // namespace

MemoryBudget memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const double phys = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 8e9;
  MemoryBudget b{phys / 2, "half this machine's memory"};
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    const double mapped = mapped_bytes();
    const double room = static_cast<double>(as.rlim_cur) - (mapped > 0 ? mapped : 0);
    if (room < b.bytes) b = {room > 0 ? room : 0, "the address-space limit (ulimit -v) less what is mapped"};
  }
  return b;
}

std::string human_bytes(double b) {
  return b >= 1e9 ? format_number("%.3g GB", b / 1e9) : format_number("%.3g MB", b / 1e6);
}

MemoryRequest::MemoryRequest(double bytes, std::string head, std::string detail, std::string tail)
    : exceptions_(std::uncaught_exceptions()) {
  const MemoryBudget budget = memory_budget();
  if (!(bytes <= budget.bytes))
    throw MemoryLimitError(head + " " + human_bytes(bytes) + detail + ", over the " + human_bytes(budget.bytes) +
                           " allowed (" + budget.why + ")" + tail);
  t_request = Request{bytes, std::move(head), std::move(detail), std::move(tail)};
}

MemoryRequest::~MemoryRequest() {
  if (std::uncaught_exceptions() == exceptions_) t_request.reset();
}

MemoryRequest count_memory(const std::string& flag, long long count, double bytes_each, const std::string& what) {
  return MemoryRequest(static_cast<double>(count) * bytes_each, flag + " " + std::to_string(count) + " need", " " + what);
}

MemoryLimitError out_of_memory() {
  std::optional<Request> r;
  r.swap(t_request);
  if (!r) return MemoryLimitError("out of memory: the input asks for more than this process could allocate");
  return MemoryLimitError(r->head + " " + human_bytes(r->bytes) + r->detail +
                          ", more than this process could allocate (out of memory)" + r->tail);
}

}  // namespace armkin::experiments
