// How the OpenMP threads wait at a barrier. GCC's libgomp lets a thread that reaches a barrier spin for a
// while (GOMP_SPINCOUNT, 300 000 polls by default) before it sleeps: on an idle machine that saves a
// wake-up, but beside another multithreaded job on the same cores each job's threads spin through the
// time slices the other's need, and two 2-thread runs on 2 cores ran 4–6 times slower than alone instead
// of twice (notes/performance.md). With 1 000 polls a run alone lost 1–2 % (within the machine's scatter)
// and two side by side took 1.6–2.3 times as long as one alone.
//
// libgomp reads its environment once, when it is loaded, before main: so a program that wants another
// default sets it and starts itself again. The user's own OMP_WAIT_POLICY or GOMP_SPINCOUNT is left alone.
#pragma once

#include <cstdlib>

#include <unistd.h>

namespace wavesph {

inline constexpr const char* kDefaultSpinCount = "1000";

// Call first thing in main: unless the user set the wait policy or the spin count, sets GOMP_SPINCOUNT to
// kDefaultSpinCount and runs the program again with the same arguments (if that fails, it carries on with
// libgomp's defaults).
inline void set_openmp_wait_default(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1) != 0) return;
  execv("/proc/self/exe", argv);
}

}  // namespace wavesph
