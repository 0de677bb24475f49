// Everything veridem reports about one instant of a run (the time series of
// each stage; docs/output-format.md lists units and definitions).
#pragma once

#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/observables/contact_sums.hpp"
#include "veridem/observables/tensor_invariants.hpp"

namespace veridem {

template <class T> struct Snapshot {
  T time;
  Vec3<T> strain;          // true strain of the box edges
  Vec3<T> edges;           // [m]
  T volume_fraction;       // sum_p V_p / V (overlaps not subtracted)
  Mat3<T> stress;          // [Pa], compression positive
  Mat3<T> fabric;
  T pressure;              // P = tr(sigma)/3
  T stress_dev;            // sigma_dev, eq. (1)
  T stress_dev_signed;     // (sqrt3/2)(sigma_xx - sigma_zz), moduli/moduli.hpp
  T fabric_v;              // F_v = tr F
  T fabric_dev;            // F_dev, eq. (1)
  T fabric_dev_signed;     // (sqrt3/2)(F_xx - F_zz)
  T strain_v;              // eps_v = tr E / 3 (paper)
  T strain_dev;            // eps_dev, eq. (1) on E = diag(strain)
  T coordination;          // C = 2 N_c / N
  T coordination_nonrattler;  // C* over particles with >= 4 contacts (after rattler removal)
  T rattler_fraction;      // (N - N*) / N
  T kinetic_energy;        // sum_p m |v|^2 / 2, peculiar velocities [J]
  T elastic_energy;        // [J]
  T dissipation_rate;      // contact + background [W]
  T inertial_number;       // I = rate_max <d> sqrt(rho / P); infinite when P <= 0
  std::size_t contacts;
};

// The inertial number I = rate <d> sqrt(rho / P) (GDR MiDi 2004): the ratio
// of the time a particle needs to rearrange under pressure P to the time of
// the imposed deformation; quasi-static when I << 1 (docs/model.md).  rate
// is the largest |d eps_d / dt| of the box, <d> the mean diameter.
template <class T> T inertial_number(const System<T>& s, const T& pressure) {
  using std::sqrt;
  if (!(pressure > 0)) return std::numeric_limits<T>::infinity();
  T diameter = 0, density = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    diameter += 2 * s.particles.radius[i];
    density += s.particles.mass[i] / sphere_volume(s.particles.radius[i]);
  }
  const T n = T(s.particles.size());
  return s.box.strain_rate.cwiseAbs().maxCoeff() * (diameter / n) * sqrt((density / n) / pressure);
}

template <class Model, class T> Snapshot<T> snapshot(const Simulation<Model, T>& sim) {
  const System<T>& s = sim.system();
  const ContactSums<T> sums = contact_sums<Model>(s, sim.cells(), sim.params());
  const NonRattlers stable = remove_rattlers<Model>(s, sim.cells(), sim.params());
  Snapshot<T> out;
  out.time = s.time;
  out.strain = s.box.strain;
  out.edges = s.box.edges();
  T solid = 0, kinetic = 0, background = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    solid += sphere_volume(s.particles.radius[i]);
    kinetic += s.particles.mass[i] * s.particles.velocity[i].squaredNorm() / 2;
    Vec3<T> body = Vec3<T>::Zero();
    Model::add_body_forces(body, s.particles.velocity[i], sim.params());
    background -= body.dot(s.particles.velocity[i]);
  }
  const T n = T(s.particles.size());
  out.volume_fraction = solid / s.box.volume();
  out.stress = sums.stress;
  out.fabric = sums.fabric;
  out.pressure = sums.stress.trace() / 3;
  out.stress_dev = deviatoric_magnitude(sums.stress);
  out.stress_dev_signed = signed_deviatoric(sums.stress);
  out.fabric_v = sums.fabric.trace();
  out.fabric_dev = deviatoric_magnitude(sums.fabric);
  out.fabric_dev_signed = signed_deviatoric(sums.fabric);
  const Mat3<T> strain_tensor = s.box.strain.asDiagonal();
  out.strain_v = strain_tensor.trace() / 3;
  out.strain_dev = deviatoric_magnitude(strain_tensor);
  out.contacts = sums.contacts;
  out.coordination = 2 * T(sums.contacts) / n;
  out.coordination_nonrattler = stable.particles ? 2 * T(stable.contacts) / T(stable.particles) : T(0);
  out.rattler_fraction = (n - T(stable.particles)) / n;
  out.kinetic_energy = kinetic;
  out.elastic_energy = sums.elastic_energy;
  out.dissipation_rate = sums.contact_dissipation_rate + background;
  out.inertial_number = inertial_number(s, out.pressure);
  return out;
}

}  // namespace veridem
