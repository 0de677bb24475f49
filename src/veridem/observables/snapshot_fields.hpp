// THE TABLE OF SNAPSHOT FIELDS: name, units and meaning of every field of
// Snapshot (snapshot.hpp), in output order.  The HDF5 writer
// (io/run_writer.hpp) writes the series from it, the run summary converts a
// snapshot to double through it (protocol/run_scene_impl.hpp), and a test
// checks that docs/output-format.md lists exactly these names and units.
// A field added to Snapshot is added here, once.
#pragma once

#include "veridem/observables/snapshot.hpp"

#include <string_view>

namespace veridem {

struct SnapshotField {
  std::string_view name, units, meaning;
};

// Calls visit(field, get) for each field, with get(snapshot) -> reference to
// the field of any Snapshot<T> (a generic lambda, so one table serves every
// precision).
template <class Visit> void for_each_snapshot_field(Visit&& visit) {
  visit(SnapshotField{"time", "s", "simulated time"}, [](auto& s) -> auto& { return s.time; });
  visit(SnapshotField{"strain", "1", "true strain of the box edges (3)"}, [](auto& s) -> auto& { return s.strain; });
  visit(SnapshotField{"edges", "m", "box edges (3)"}, [](auto& s) -> auto& { return s.edges; });
  visit(SnapshotField{"volume_fraction", "1", "sum of sphere volumes / box volume (overlaps not subtracted)"},
        [](auto& s) -> auto& { return s.volume_fraction; });
  visit(SnapshotField{"stress", "Pa", "sigma = (1/V) sum_c f_c |l_c| n_c n_c (3, 3), compression positive"},
        [](auto& s) -> auto& { return s.stress; });
  visit(SnapshotField{"fabric", "1", "F = (1/V) sum_c (V_i + V_j) n_c n_c (3, 3)"},
        [](auto& s) -> auto& { return s.fabric; });
  visit(SnapshotField{"pressure", "Pa", "P = tr(sigma) / 3"}, [](auto& s) -> auto& { return s.pressure; });
  visit(SnapshotField{"stress_dev", "Pa", "sigma_dev by eq. (1)"}, [](auto& s) -> auto& { return s.stress_dev; });
  visit(SnapshotField{"stress_dev_signed", "Pa", "(sqrt3/2)(sigma_xx - sigma_zz)"},
        [](auto& s) -> auto& { return s.stress_dev_signed; });
  visit(SnapshotField{"fabric_v", "1", "F_v = tr F"}, [](auto& s) -> auto& { return s.fabric_v; });
  visit(SnapshotField{"fabric_dev", "1", "F_dev by eq. (1)"}, [](auto& s) -> auto& { return s.fabric_dev; });
  visit(SnapshotField{"fabric_dev_signed", "1", "(sqrt3/2)(F_xx - F_zz)"},
        [](auto& s) -> auto& { return s.fabric_dev_signed; });
  visit(SnapshotField{"strain_v", "1", "eps_v = tr E / 3, E = diag(strain)"}, [](auto& s) -> auto& { return s.strain_v; });
  visit(SnapshotField{"strain_dev", "1", "eps_dev by eq. (1) on E"}, [](auto& s) -> auto& { return s.strain_dev; });
  visit(SnapshotField{"coordination", "1", "C = 2 N_c / N"}, [](auto& s) -> auto& { return s.coordination; });
  visit(SnapshotField{"coordination_nonrattler", "1", "C* over the particles left after rattler removal"},
        [](auto& s) -> auto& { return s.coordination_nonrattler; });
  visit(SnapshotField{"rattler_fraction", "1", "(N - N*) / N"}, [](auto& s) -> auto& { return s.rattler_fraction; });
  visit(SnapshotField{"kinetic_energy", "J", "sum_p m_p |v_p|^2 / 2, peculiar velocities"},
        [](auto& s) -> auto& { return s.kinetic_energy; });
  visit(SnapshotField{"elastic_energy", "J", "sum_c of the springs' potential energy"},
        [](auto& s) -> auto& { return s.elastic_energy; });
  visit(SnapshotField{"dissipation_rate", "W", "power dissipated by the dampers and the body effects"},
        [](auto& s) -> auto& { return s.dissipation_rate; });
  visit(SnapshotField{"inertial_number", "1", "I = rate_max <d> sqrt(rho / P); inf when P <= 0"},
        [](auto& s) -> auto& { return s.inertial_number; });
  visit(SnapshotField{"contacts", "1", "N_c, the number of contacts"}, [](auto& s) -> auto& { return s.contacts; });
}

}  // namespace veridem
