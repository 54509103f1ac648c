#include "armkin/experiments/limits.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <optional>

#include "armkin/experiments/params.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

void check_count(const std::string& flag, long long value, long long max) {
  if (value < 1 || value > max)
    throw ParamError(flag + " must be from 1 to " + std::to_string(max) + ", got " + std::to_string(value));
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
