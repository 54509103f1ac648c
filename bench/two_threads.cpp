// What this machine's second thread gives (#29, docs/speed.md "Measured (2026-12-21, fourth
// round)"): two loops with no memory traffic, each timed on one thread and then on two at once
// (the caller and a worker that spins between rounds, so no wake-up is timed), in turns:
//   latency: four chains of dependent scalar multiply-adds (waits on each result: one vector
//            unit is plenty, so a thread sharing the core's units barely slows it);
//   vector:  twelve independent 8-lane FMA chains (as many as the vector units can take: a
//            thread sharing them halves it).
// The batch FK kernel is of the second kind. Prints each round's two scalings (2 x the 1-thread
// time over the 2-thread time of twice the work) and their medians. Not built by CMake:
//   g++ -std=c++20 -O2 bench/two_threads.cpp -o build/two_threads -lpthread
//   build/two_threads 15
#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
volatile double sink;

__attribute__((noinline)) double latency_loop(long n) {
  double a = 1.0, b = 1.0000001, c = 0.9999999, d = 1.0;
  for (long i = 0; i < n; ++i) {
    a = a * b + 1e-9;
    d = d * c + 1e-9;
    b = b * c + 1e-12;
    c = c * b - 1e-12;
  }
  return a + b + c + d;
}

__attribute__((noinline, target("avx512f"))) double vector_loop(long n) {
  __m512d x[12];
  for (int k = 0; k < 12; ++k) x[k] = _mm512_set1_pd(1.0 + k * 1e-3);
  const __m512d m = _mm512_set1_pd(0.9999999), a = _mm512_set1_pd(1e-9);
  for (long i = 0; i < n / 3; ++i)
    for (int k = 0; k < 12; ++k) x[k] = _mm512_fmadd_pd(x[k], m, a);
  alignas(64) double lanes[8];
  __m512d s = x[0];
  for (int k = 1; k < 12; ++k) s = _mm512_add_pd(s, x[k]);
  _mm512_store_pd(lanes, s);
  return lanes[0] + lanes[7];
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// 2 x the 1-thread time of loop(n) over the time of two at once, medians of `reps` of each.
template <class Loop>
double scaling(Loop loop, long n, int reps) {
  std::atomic<int> go{0}, done{0};
  std::thread worker([&] {
    for (int seen = 0;;) {
      int g;
      while ((g = go.load()) == seen) {
      }
      if (g < 0) return;
      seen = g;
      sink = loop(n);
      done.fetch_add(1);
    }
  });
  std::vector<double> one, two;
  for (int k = 1; k <= reps; ++k) {
    const auto t0 = Clock::now();
    sink = loop(n);
    const auto t1 = Clock::now();
    go.store(k);
    sink = loop(n);
    while (done.load() < k) {
    }
    const auto t2 = Clock::now();
    one.push_back(std::chrono::duration<double>(t1 - t0).count());
    two.push_back(std::chrono::duration<double>(t2 - t1).count());
  }
  go.store(-1);
  worker.join();
  return 2 * median(one) / median(two);
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 15;
  if (!__builtin_cpu_supports("avx512f")) {
    std::fprintf(stderr, "two_threads: this CPU has no AVX-512F\n");
    return 2;
  }
  std::vector<double> lat, vec;
  for (int r = 0; r < rounds; ++r) {
    lat.push_back(scaling(latency_loop, 400000, 200));
    vec.push_back(scaling(vector_loop, 400000, 200));
    std::printf("round %2d: latency-bound %.3f  vector-bound %.3f\n", r + 1, lat.back(), vec.back());
  }
  std::printf("medians: latency-bound %.3f  vector-bound %.3f\n", median(lat), median(vec));
}
