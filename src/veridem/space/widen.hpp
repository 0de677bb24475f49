// A double state in a wider precision, exactly (every double is a value of
// every wider type): the same problem, so that two runs differ only by the
// round-off of the narrower one.
#pragma once

#include "veridem/space/particles.hpp"

namespace veridem {

template <class T> System<T> widen(const System<double>& s) {
  System<T> w;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    w.particles.position.push_back(convert<T>(s.particles.position[i]));
    w.particles.velocity.push_back(convert<T>(s.particles.velocity[i]));
    w.particles.radius.push_back(T(s.particles.radius[i]));
    w.particles.mass.push_back(T(s.particles.mass[i]));
  }
  w.box.reference_edges = convert<T>(s.box.reference_edges);
  w.box.strain = convert<T>(s.box.strain);
  w.box.strain_rate = convert<T>(s.box.strain_rate);
  w.time = T(s.time);
  return w;
}

}  // namespace veridem
