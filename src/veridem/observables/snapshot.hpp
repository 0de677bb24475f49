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
  T fabric_v;              // F_v = tr F
  T fabric_dev;            // F_dev, eq. (1)
  T strain_v;              // eps_v = tr E / 3 (paper)
  T strain_dev;            // eps_dev, eq. (1) on E = diag(strain)
  T coordination;          // C = 2 N_c / N
  T coordination_nonrattler;  // C* over particles with >= 4 contacts (after rattler removal)
  T rattler_fraction;      // (N - N*) / N
  T kinetic_energy;        // sum_p m |v|^2 / 2, peculiar velocities [J]
  T elastic_energy;        // [J]
  T dissipation_rate;      // contact + background [W]
  std::size_t contacts;
};

template <class Model, class T> Snapshot<T> snapshot(const Simulation<Model, T>& sim) {
  const System<T>& s = sim.system();
  const ContactSums<T> sums = contact_sums<Model>(s, sim.cells(), sim.params());
  const NonRattlers<T> stable = remove_rattlers<Model>(s, sim.cells(), sim.params());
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
  out.fabric_v = sums.fabric.trace();
  out.fabric_dev = deviatoric_magnitude(sums.fabric);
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
  return out;
}

}  // namespace veridem
