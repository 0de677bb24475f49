// No heap allocation in the step loop, in any precision, except when the
// neighbour list outgrows its room: a time step of the dynamics
// (integrate/velocity_verlet.hpp) and a FIRE step (relax/fire.hpp) reuse
// their buffers, and a list rebuild allocates only when its list is longer
// than the room made at the last rebuild that allocated, a quarter more than
// that list (partition/cell_list.hpp, reserve_ahead).
//
// This file replaces the global operator new of its own test program
// (allocation_tests) with one that counts calls while a test has armed it.
// Every heap allocation of the C++ library goes through these operators, so
// the counts per step are the claim itself: a step that allocates must have
// a list longer than the room, and makes at most the three allocations of
// the list's growth (the scratch pairs while they are collected, then room
// in both buffers).  The tests also assert that rebuilds happened, so they
// cannot pass by never exercising them.
//
// The run: the pair-search tests' gas (support/fast_gas.hpp), 150 spheres
// of the paper's radii (w = 3) at volume fraction 0.3, velocity components
// up to 100 m/s, the paper's law at dt = t_c,min / 50, the box shearing at a
// true strain rate of 5e3 / s at constant volume (affine scaling every step).
// At these speeds the list is rebuilt every few hundred steps (the skin is
// r_min / 5 = 1e-4 m, a particle moves up to 1.7e-7 m per step), and so few
// pairs fluctuate widely (40 to 76 candidates) that the list does outgrow
// its room.  FIRE relaxes the same spheres squeezed to volume fraction 0.66
// from rest.  The strain of these runs is too small to change the cell
// counts; NoneWhenPureShearAddsCells changes them.  The same time steps
// with a spatial sort every 10 steps allocate no more.
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/relax/fire.hpp"
#include "support/fast_gas.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <vector>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void* counted_allocation(std::size_t size) {
  if (counting.load()) allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_allocation(std::size_t size, std::align_val_t align) {
  if (counting.load()) allocations.fetch_add(1);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_allocation(size); }
void* operator new[](std::size_t size) { return counted_allocation(size); }
void* operator new(std::size_t size, std::align_val_t a) { return counted_aligned_allocation(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted_aligned_allocation(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
// The nothrow forms as well (std::stable_sort's buffer uses one).  libstdc++'s
// call the forms above, but AddressSanitizer replaces every form on its own,
// and then reports a nothrow allocation freed here as a mismatch
// (scripts/run-sanitized-tests).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocation(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return counted_aligned_allocation(size, a);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t& tag) noexcept { return operator new(size, a, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace veridem {
namespace {

using Paper = PaperModel;

// Heap allocations made by f().
template <class F> long allocations_during(F&& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations.load();
}

// The gas squeezed affinely to volume fraction 0.66: overlaps of up to a few
// per cent of a radius, which FIRE pushes apart over many skins.
template <class T> System<T> squeezed_gas() {
  System<T> s = testing::fast_gas<T>(150, 11);
  using std::cbrt;
  const T factor = cbrt(T(3) / 10 / (T(66) / 100));
  s.box.reference_edges *= factor;
  for (auto& x : s.particles.position) x *= factor;
  for (auto& v : s.particles.velocity) v.setZero();
  return s;
}

// The counter is in effect: without it, a count of zero would prove nothing.
TEST(StepAllocations, TheCounterSeesAnAllocation) {
  std::vector<int>* made = nullptr;
  EXPECT_EQ(allocations_during([&] { made = new std::vector<int>(10); }), 2);  // the vector and its elements
  delete made;
}

template <class T> class StepAllocations : public ::testing::Test {};
TYPED_TEST_SUITE(StepAllocations, testing::AllPrecisions, testing::PrecisionName);

// Boost.Multiprecision's exp for cpp_bin_float (bin50) builds a constant
// from its decimal text on its first call in a process, with 4 allocations
// (this test found them, at the first step of a deforming box, whose edges
// are L0 exp(strain)): a one-time set-up of the library, not a cost of the
// step loop, so it is made before counting.
template <class T> void first_exp_of_the_process() {
  using std::exp;
  EXPECT_GT(exp(T(1) / 3), T(1));
}

// Steps `step` 1800 times from the first step on, and checks every step's
// allocations against the list's growth.
template <class Stepper, class Step> void expect_allocations_only_when_the_list_outgrows_its_room(Stepper& stepper, Step&& step) {
  const std::size_t builds = stepper.cells().builds();
  std::size_t grown_at = stepper.cells().candidates(), growths = 0, longest = grown_at;
  for (int n = 0; n < 1800; ++n) {
    const long made = allocations_during(step);
    const std::size_t now = stepper.cells().candidates();
    longest = std::max(longest, now);
    if (made == 0) continue;
    EXPECT_GT(now, grown_at + grown_at / 4) << "step " << n << " allocated " << made << " times with a list of " << now
                                            << " pairs, within the room made for " << grown_at;
    EXPECT_LE(made, 3) << "step " << n << ": more allocations than the list's growth";
    grown_at = now;
    ++growths;
  }
  EXPECT_GE(stepper.cells().builds() - builds, 2u) << "the run must contain list rebuilds";
  std::printf("candidate pairs: longest %zu; the list grew %zu times\n", longest, growths);
}

TYPED_TEST(StepAllocations, OnlyWhenTheListOutgrowsItsRoomInTimeSteps) {
  using T = TypeParam;
  Simulation<Paper, T> sim(testing::fast_gas<T>(150, 11), make_params<Paper>(T(100000000), T(1), T(1) / 10), testing::fast_gas_dt<T>());
  sim.set_strain_rate(Vec3<T>(-5000, 0, 5000));
  first_exp_of_the_process<T>();
  expect_allocations_only_when_the_list_outgrows_its_room(sim, [&] { sim.step(); });
}

// Sorting in space every 10 steps (partition/spatial_sort.hpp): the first
// sort makes its buffers, before counting; every later sort, with the list's
// rebuild that follows it, reuses them.
TYPED_TEST(StepAllocations, OnlyWhenTheListOutgrowsItsRoomWhileSorting) {
  using T = TypeParam;
  Simulation<Paper, T> sim(testing::fast_gas<T>(150, 11), make_params<Paper>(T(100000000), T(1), T(1) / 10), testing::fast_gas_dt<T>());
  sim.set_strain_rate(Vec3<T>(-5000, 0, 5000));
  sim.sort_spatially();
  sim.sort_spatially_every(10);
  first_exp_of_the_process<T>();
  expect_allocations_only_when_the_list_outgrows_its_room(sim, [&] { sim.step(); });
}

TYPED_TEST(StepAllocations, OnlyWhenTheListOutgrowsItsRoomInFireSteps) {
  using T = TypeParam;
  Fire<Paper, T> fire(squeezed_gas<T>(), make_params<Paper>(T(100000000), T(1), T(1) / 10), testing::fast_gas_dt<T>());
  first_exp_of_the_process<T>();
  expect_allocations_only_when_the_list_outgrows_its_room(fire, [&] { fire.step(); });
}

// The cells' buffers have room for the most cells the box's volume holds
// (partition/cell_grid.hpp): pure shear that raises the cell count from
// 10 x 10 x 10 to 10 x 10 x 11 at constant volume rebuilds without
// allocating.  Eight spheres far apart, so the pair list stays empty.
TYPED_TEST(StepAllocations, NoneWhenPureShearAddsCells) {
  using T = TypeParam;
  using std::log;
  System<T> s;
  const T radius = T(1) / 1000, width = 2 * radius + default_skin(radius);  // the search width of build()
  const T edge = width * 105 / 10;                                          // 10.5 cells
  s.box.reference_edges = Vec3<T>(edge, edge, edge);
  for (int i = 0; i < 8; ++i) {
    s.particles.position.push_back(Vec3<T>(i % 2 + T(1) / 2, i / 2 % 2 + T(1) / 2, i / 4 + T(1) / 2) * (edge / 2));
    s.particles.velocity.push_back(Vec3<T>::Zero());
    s.particles.radius.push_back(radius);
  }
  set_masses(s.particles, T(2000));
  CellList<T> cells;
  cells.build(s, radius);
  const T shrink = log(T(1002) / 1050);  // x: 10.02 cells wide, z: 10.5^2 / 10.02 = 11.003
  s.box.strain = Vec3<T>(shrink, 0, -shrink);
  for (auto& x : s.particles.position) x = x.cwiseProduct(s.box.edges().cwiseQuotient(s.box.reference_edges));
  first_exp_of_the_process<T>();
  EXPECT_EQ(allocations_during([&] { cells.build(s, radius); }), 0);
  EXPECT_EQ(cells.candidates(), 0u);
}

}  // namespace
}  // namespace veridem
