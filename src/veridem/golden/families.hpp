// The families of golden cases, one file each in golden/v1/
// (docs/golden-format.md, "Families, cases and quantities").
#pragma once

#include "veridem/golden/golden_case.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace veridem::golden {

// Which cases to build: all (empty), or those named.
struct Selection {
  std::vector<std::string> ids;
  bool wants(const std::string& id) const { return ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end(); }
};

struct Family {
  std::string name;    // file golden/v1/<name>.h5
  std::string header;  // what the file holds, for its human reader
  bool slow;           // takes minutes to build: verified under the ctest label slow
  std::vector<std::string> (*ids)();  // every case id, cheaply
  std::vector<Case> (*make)(const Selection&);
};

const std::vector<Family>& families();

// The time step of the families that run packings of the paper's spheres
// (energy, moduli, protocol): 2^-28 s, about t_c/61 of the smallest pair,
// a binary fraction, so that every precision steps by exactly this dt.
inline const std::string packing_dt_text = "3.7252902984619140625e-9";

std::vector<std::string> collision_ids();
std::vector<Case> collision_cases(const Selection& selection);
// The collisions family's cases for event-accurate schemes (event_collisions.cpp).
std::vector<std::string> event_collision_ids();
std::vector<Case> event_collision_cases(const Selection& selection);
std::vector<std::string> packing_ids();
std::vector<Case> packing_cases(const Selection& selection);
std::vector<std::string> lattice_ids();
std::vector<Case> lattice_cases(const Selection& selection);
std::vector<std::string> energy_ids();
std::vector<Case> energy_cases(const Selection& selection);
std::vector<std::string> moduli_ids();
std::vector<Case> moduli_cases(const Selection& selection);
std::vector<std::string> protocol_ids();
std::vector<Case> protocol_cases(const Selection& selection);

}  // namespace veridem::golden
