// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared by the benchmarks: smooth random fields, wall-clock timing, and
// running a case in a child process so that its peak RSS is its own.

#ifndef TOPOSIMP_BENCHMARK_SUPPORT_H
#define TOPOSIMP_BENCHMARK_SUPPORT_H

// Every benchmark is one translation unit: it gets topo_simplify's operator
// new (large arrays on transparent huge pages), peers included.
#include <CGAL/Topological_simplification/huge_page_allocation.h>
#include <CGAL/Topological_simplification/internal/resident_memory.h>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace toposimp_bench {

// Value noise: random values on a lattice of spacing `scale` voxels,
// trilinearly interpolated, so features are about `scale` voxels wide.
inline std::vector<float> smooth_random_field(std::uint64_t n, double scale, std::uint64_t seed)
{
  const std::uint64_t m = std::uint64_t(std::ceil(double(n - 1) / scale)) + 2;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> lattice(m * m * m);
  for(float& x : lattice)
    x = u(rng);
  auto at = [&](std::uint64_t i, std::uint64_t j, std::uint64_t k) { return lattice[i + m * (j + m * k)]; };
  std::vector<float> field(n * n * n);
  for(std::uint64_t z = 0; z < n; ++z)
    for(std::uint64_t y = 0; y < n; ++y)
      for(std::uint64_t x = 0; x < n; ++x) {
        const double fx = x / scale, fy = y / scale, fz = z / scale;
        const std::uint64_t i = std::uint64_t(fx), j = std::uint64_t(fy), k = std::uint64_t(fz);
        const double a = fx - i, b = fy - j, c = fz - k;
        double v = 0;
        for(int d = 0; d < 8; ++d) {
          const int dx = d & 1, dy = (d >> 1) & 1, dz = d >> 2;
          v += (dx ? a : 1 - a) * (dy ? b : 1 - b) * (dz ? c : 1 - c) * at(i + dx, j + dy, k + dz);
        }
        field[x + n * (y + n * z)] = float(v);
      }
  return field;
}

// A number on the command line: the whole argument, within [low, high].
// Anything else (a word, an option this benchmark does not know, a value
// out of range) ends the program with a one-line message and the usage,
// exit code 2, rather than a run on a garbage size.
inline double number_argument(const char* program, const char* arg, double low, double high, const char* usage)
{
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(arg, &end);
  if(end == arg || *end != '\0' || errno != 0 || !(v >= low && v <= high)) {
    std::fprintf(stderr, "%s: '%s' is not a number in [%g, %g]; usage: %s\n", program, arg, low, high, usage);
    std::exit(2);
  }
  return v;
}

// A grid size N (N^3 vertices): an integer in [2, 2048].
inline std::uint64_t size_argument(const char* program, const char* arg, const char* usage)
{
  const double v = number_argument(program, arg, 2, 2048, usage);
  if(v != std::floor(v)) {
    std::fprintf(stderr, "%s: '%s' is not an integer grid size; usage: %s\n", program, arg, usage);
    std::exit(2);
  }
  return std::uint64_t(v);
}

inline double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Peak resident set of this process so far, in bytes (the package's own
// reading, which the phase reports use too).
inline double peak_rss_bytes() { return double(CGAL::Topological_simplification::internal::peak_resident_bytes()); }

// User plus system CPU time of this process so far, in seconds: on a shared
// machine steadier than wall-clock time.
inline double cpu_seconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Runs `body` in a child process; `body` returns its result text, sent
// into the pipe, returned here. The child's peak RSS is then its own.
inline std::string run_isolated(const std::function<std::string()>& body)
{
  int fd[2];
  if(pipe(fd) != 0)
    return "pipe failed";
  std::fflush(stdout);
  const pid_t pid = fork();
  if(pid == 0) {
    close(fd[0]);
    std::string out;
    try {
      out = body();
    } catch(const std::exception& e) {
      out = std::string("error: ") + e.what();
    }
    ssize_t w = write(fd[1], out.data(), out.size());
    (void)w;
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string out;
  char buf[4096];
  ssize_t r;
  while((r = read(fd[0], buf, sizeof buf)) > 0)
    out.append(buf, std::size_t(r));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if(!WIFEXITED(status))
    return "child crashed";
  return out;
}

} // namespace toposimp_bench

#endif // TOPOSIMP_BENCHMARK_SUPPORT_H
