// The body of collide_in<T>; included by the per-precision instantiation files.
#pragma once

#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/app/collide.hpp"
#include "veridem/app/decimal_option.hpp"
#include "veridem/protocol/collision.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <optional>
#include <stdexcept>

namespace veridem {

template <class T> CollideResult collide_in(const CollideInput& in) {
  using std::sqrt;
  CollisionSetup<T> c;
  c.r1 = decimal_option<T>(in.r1, "--r1", OptionRange::positive);
  c.r2 = decimal_option<T>(in.r2, "--r2", OptionRange::positive);
  const T k = decimal_option<T>(in.k, "--k", OptionRange::positive);
  const T gamma = decimal_option<T>(in.gamma, "--gamma", OptionRange::non_negative);
  const T gamma_b = decimal_option<T>(in.gamma_b, "--gamma-b", OptionRange::non_negative);
  const T rho = decimal_option<T>(in.rho, "--rho", OptionRange::positive);
  const T v0 = decimal_option<T>(in.v0, "--v0", OptionRange::positive);
  const T divisor = decimal_option<T>(in.dt_divisor, "--dt-frac", OptionRange::positive);
  if (in.end != "overlap" && in.end != "force") throw std::invalid_argument("--end must be 'overlap' or 'force', not '" + in.end + "'");
  const std::optional<Scheme> scheme = scheme_named(in.scheme);
  if (!scheme) throw std::invalid_argument("--scheme must be 'velocity_verlet' or 'rk4_events', not '" + in.scheme + "'");
  c.scheme = *scheme;
  c.m1 = sphere_volume(c.r1) * rho;
  c.m2 = sphere_volume(c.r2) * rho;
  const T m_red = reduced_mass(c.m1, c.m2);
  // dt from this pair's contact time; an over-damped pair has none, so its
  // undamped half period pi/omega0 stands in.
  T t_c = contact_duration(m_red, k, gamma);
  const T half_period = pi<T>() / sqrt(k / m_red);
  if (boost::math::isnan(t_c)) t_c = half_period;
  c.dt = t_c / divisor;
  if (!(c.dt < verlet_stability_limit(m_red, k)))
    throw std::invalid_argument("--dt-frac " + in.dt_divisor + " gives a time step above the stability limit 2/omega0; use a larger divisor");
  // A step must move a sphere by more than the position resolution, or the
  // spheres never move (float at fine dt: v dt below half an ulp of x).
  using std::abs;
  const T resolution = eps<T>() * 4 * (c.r1 + c.r2);  // ulp of a coordinate below the box edge
  if (!(abs(v0) * c.dt / 2 > resolution))
    throw std::invalid_argument("in " + std::string(precision_name<T>()) + " a step moves a sphere by " +
                                to_decimal(T(v0 * c.dt / 2)) + " m, below the position resolution " +
                                to_decimal(resolution) + " m: the spheres would not move; use a smaller --dt-frac, a larger --v0 or a wider --precision");
  // Contact begins 3/10 of a half period in: mid-step for any divisor, so
  // the onset is never aligned with the step grid.
  c.gap = v0 * half_period * 3 / 10;
  c.v1 = v0 * c.m2 / (c.m1 + c.m2);
  c.v2 = -v0 * c.m1 / (c.m1 + c.m2);

  std::vector<std::string> effects{std::string(LinearSpring::name)};
  if (gamma > 0) effects.emplace_back(NormalDashpot::name);
  if (gamma_b > 0) effects.emplace_back(BackgroundDissipation::name);
  const bool force_end = in.end == "force" && gamma > 0;  // without a dashpot the two ends coincide
  const ModelChoice choice = select_model(effects, force_end ? "force" : "overlap");
  // The contact lasts less than 200 undamped half periods (a generous bound).
  // The effects above select one of six linear models: only those are
  // compiled (docs/building.md, point 3).
  const CollisionMeasurement<T> m =
      with_model_among<SpringModel, SpringBackgroundModel, SpringDashpotModel, SpringDashpotForceEndModel, PaperModel,
                       PaperForceEndModel>(choice.index, [&]<class M>() {
        return measure_collision<M>(c, make_params<M>(k, gamma, gamma_b), T(200 * half_period));
      });

  const System<T> start = collision_system(c);
  const T centre_distance = start.particles.position[1].x() - start.particles.position[0].x();  // exact (Sterbenz)
  auto wide = [](const T& x) { return bin50(x); };
  return {double(m.e), double(m.t_c), double(m.t_start), double(m.max_overlap), double(c.dt), double(m.e_separation), m.steps,
          wide(c.r1), wide(c.r2), wide(c.m1), wide(c.m2), wide(k), wide(gamma), wide(gamma_b),
          wide(centre_distance) - wide(c.r1) - wide(c.r2), wide(c.v1), wide(c.v2), wide(c.dt)};
}

}  // namespace veridem
