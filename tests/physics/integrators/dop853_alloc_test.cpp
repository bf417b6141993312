// DOP853 allocates its work vectors only when the dimension changes: a continued integration
// (the bodies engine's advance_to(t, t + dt) loop) does no heap allocation at all. This file
// replaces the global operator new of its own test executable to count allocations (in the
// manner of Drake's simulator_limit_malloc_test).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "physics/integrators/dop853.hpp"
#include "physics/integrators/ode_test_problems.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load()) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace ves {
namespace {

TEST(Dop853Allocation, NoHeapAllocationWhileContinuing) {
  test::Arenstorf problem;
  Dop853Options options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  Dop853 integrator(options);
  double sum = 0.0;
  // An observer using dense output on every step: the extra stages allocate nothing either.
  integrator.set_step_observer(
      [&](double t_old, double t, const double*) {
        sum += integrator.dense_output(0, 0.5 * (t_old + t));
        return true;
      },
      true);
  std::vector<double> y = test::arenstorf_y0();
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(problem, t, y.data(), 1.0), Dop853::kSuccess);  // warm-up

  g_allocations = 0;
  g_counting = true;
  int status = Dop853::kSuccess;
  for (int k = 2; k <= 170 && status == Dop853::kSuccess; ++k) {
    status = integrator.advance_to(problem, t, y.data(), 0.1 * k);
    if (k % 10 == 0) integrator.invalidate_rhs();  // recomputing k1 allocates nothing
  }
  g_counting = false;
  ASSERT_EQ(status, Dop853::kSuccess);
  EXPECT_GT(integrator.counters().n_accepted, 150);
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(Dop853Allocation, CounterSeesAllocations) {
  // The test above could not fail if the counter were broken.
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100, 1.0);
  g_counting = false;
  EXPECT_GE(g_allocations.load(), 1);
  delete v;
}

}  // namespace
}  // namespace ves
