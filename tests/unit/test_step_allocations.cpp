// No heap allocation in the step loop, in any precision: a time step of the
// dynamics (integrate/velocity_verlet.hpp) and a FIRE step (relax/fire.hpp),
// neighbour-list rebuilds included, reuse their buffers.
//
// This file replaces the global operator new of its own test program
// (allocation_tests) with one that counts calls while a test has armed it.
// Every heap allocation of the C++ library goes through these operators, so
// a count of zero over hundreds of steps with several list rebuilds is the
// claim itself; the test also asserts that rebuilds happened, so it cannot
// pass by never exercising them.
//
// The run: 150 spheres of the paper's radii (w = 3) at volume fraction 0.3,
// velocity components up to 100 m/s, the paper's law at dt = t_c,min / 50,
// the box shearing at a true strain rate of 5e3 / s (affine scaling every
// step).  At these speeds the list is rebuilt every few hundred steps (the
// skin is r_min / 5 = 1e-4 m, a particle moves up to 1.7e-7 m per step).
// FIRE relaxes the same spheres squeezed to volume fraction 0.66 from rest.
// 300 warm-up steps let the list reach its working length first: a vector
// grows geometrically, so after the first rebuilds it has room.
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/relax/fire.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>

#include <atomic>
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

template <class T> System<T> fast_gas() {
  RandomStream random(11);
  System<T> s;
  const T r_min = T(5) / 10000, r_max = 3 * r_min;
  T solid = 0;
  for (int i = 0; i < 150; ++i) {
    s.particles.radius.push_back(r_min + T(random.uniform()) * (r_max - r_min));
    solid += sphere_volume(s.particles.radius.back());
  }
  using std::cbrt;
  const T edge = cbrt(solid * 10 / 3);
  s.box.reference_edges = Vec3<T>(edge, edge, edge);
  s.particles.position.assign(150, Vec3<T>::Zero());
  s.particles.velocity.assign(150, Vec3<T>::Zero());
  set_masses(s.particles, T(2000));
  randomise_positions(s, random);
  randomise_velocities(s, random, T(100));
  return s;
}

// The gas squeezed affinely to volume fraction 0.66: overlaps of up to a few
// per cent of a radius, which FIRE pushes apart over many skins.
template <class T> System<T> squeezed_gas() {
  System<T> s = fast_gas<T>();
  using std::cbrt;
  const T factor = cbrt(T(3) / 10 / (T(66) / 100));
  s.box.reference_edges *= factor;
  for (auto& x : s.particles.position) x *= factor;
  for (auto& v : s.particles.velocity) v.setZero();
  return s;
}

template <class T> T paper_dt() {
  const T m_min = sphere_volume(T(5) / 10000) * 2000;
  return contact_duration(reduced_mass(m_min, m_min), T(100000000), T(1)) / 50;
}

// The counter is in effect: without it, a count of zero would prove nothing.
TEST(StepAllocations, TheCounterSeesAnAllocation) {
  std::vector<int>* made = nullptr;
  EXPECT_EQ(allocations_during([&] { made = new std::vector<int>(10); }), 2);  // the vector and its elements
  delete made;
}

template <class T> class StepAllocations : public ::testing::Test {};
TYPED_TEST_SUITE(StepAllocations, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(StepAllocations, NoneInTimeStepsWithListRebuilds) {
  using T = TypeParam;
  Simulation<Paper, T> sim(fast_gas<T>(), make_params<Paper>(T(100000000), T(1), T(1) / 10), paper_dt<T>());
  sim.set_strain_rate(Vec3<T>(-5000, 0, 5000));
  for (int n = 0; n < 300; ++n) sim.step();
  const std::size_t builds = sim.cells().builds();
  const long made = allocations_during([&] {
    for (int n = 0; n < 1500; ++n) sim.step();
  });
  EXPECT_GE(sim.cells().builds() - builds, 2u) << "the window must contain list rebuilds";
  EXPECT_EQ(made, 0) << "heap allocations in 1500 steps";
}

TYPED_TEST(StepAllocations, NoneInFireSteps) {
  using T = TypeParam;
  Fire<Paper, T> fire(squeezed_gas<T>(), make_params<Paper>(T(100000000), T(1), T(1) / 10), paper_dt<T>());
  for (int n = 0; n < 300; ++n) fire.step();
  const std::size_t builds = fire.cells().builds();
  const long made = allocations_during([&] {
    for (int n = 0; n < 1500; ++n) fire.step();
  });
  EXPECT_GE(fire.cells().builds() - builds, 2u) << "the window must contain list rebuilds";
  EXPECT_EQ(made, 0) << "heap allocations in 1500 FIRE steps";
}

}  // namespace
}  // namespace veridem
