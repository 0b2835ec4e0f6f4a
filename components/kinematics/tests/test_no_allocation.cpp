// The per-cycle functions never touch the heap: an interposed malloc counts every allocation.
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// Interpose malloc itself: catches operator new and Eigen's aligned_malloc alike.
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_realloc(p, n);
}

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;

class AllocationCounter {
 public:
  AllocationCounter() { g_allocations = 0; g_counting = true; }
  ~AllocationCounter() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

void runCycle(const char* robot) {
  const ChainModel model = loadRobot(robot);
  ChainData data(model);
  PinvWorkspace ws(model.nq());
  std::mt19937 rng(1);
  JointVector q = randomQ(model, rng), grad;
  TaskJacobian J;
  PseudoInverse P;
  JointMatrix N;
  JointVector q_ik;
  double psi = 0;
  const auto cycle = [&] {
    q = randomQ(model, rng);
    forwardKinematics(model, data, q);
    computeJacobian(model, data);
    computeKeyPointJacobians(model, data);
    selectRows(data.J, kLinear | kWz, J);
    pseudoInverse(J, kLinear | kWz, model.pinv(), ws, P, N);
    selectRows(data.J, kAll6, J);
    pseudoInverse(J, kAll6, model.pinv(), ws, P, N);
    manipulabilityGradient(model, data, kAll6, grad);
    manipulability(data, kLinear);
    if (model.srs() && armAngle(model, data, psi) == IkStatus::Ok)
      inverseKinematics(model, hand(model, data), handRotation(model, data), psi, branchOf(q), q_ik);
  };
  cycle();  // warm up once, uncounted: first-use sizing of the outputs may allocate
  AllocationCounter counter;
  for (int t = 0; t < 100; ++t) cycle();
  EXPECT_EQ(counter.count(), 0) << robot;
}

TEST(NoAllocation, ControlCycle7) { runCycle("aros"); }
TEST(NoAllocation, ControlCycle11) { runCycle("aros11"); }

TEST(NoAllocation, CounterSeesAllocations) {
  AllocationCounter counter;
  Eigen::MatrixXd m(20, 20);  // a dynamic Eigen matrix does allocate
  m.setZero();
  EXPECT_GT(counter.count(), 0);
}
}  // namespace
