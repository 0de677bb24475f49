#include "veridem/golden/scene_text.hpp"

namespace veridem::golden {

std::string toml_vector(const Vec3<double>& v) {
  return "[" + to_decimal(v.x()) + ", " + to_decimal(v.y()) + ", " + to_decimal(v.z()) + "]";
}

std::string toml_model(const std::string& k, const std::string& gamma, const std::string& gamma_b,
                       const std::string& contact_end, double dt) {
  std::string t = "[effects]\nlinear_spring = { k = " + k + " }\n";
  if (gamma != "0") t += "normal_dashpot = { gamma = " + gamma + " }\n";
  if (gamma_b != "0") t += "background_dissipation = { gamma_b = " + gamma_b + " }\n";
  t += "contact_end = \"" + contact_end + "\"\n\n[time_step]\nseconds = " + to_decimal(dt) + "\n";
  return t;
}

std::string toml_hertz_model(const std::string& effective_modulus, const std::string& contact_end, double dt) {
  return "[effects]\nhertz_spring = { effective_modulus = " + effective_modulus + " }\ncontact_end = \"" + contact_end +
         "\"\n\n[time_step]\nseconds = " + to_decimal(dt) + "\n";
}

std::string toml_particles(const System<double>& s, const std::string& density) {
  std::string t = "[particles]\ndensity = " + density + "\n";
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    t += "\n[[particles.list]]\nposition = " + toml_vector(s.particles.position[i]) +
         "\nvelocity = " + toml_vector(s.particles.velocity[i]) + "\nradius = " + to_decimal(s.particles.radius[i]) + "\n";
  return t + "\n[box]\nedges = " + toml_vector(s.box.edges()) + "\n";
}

std::string toml_start(const std::string& family, const std::string& id) {
  return "[start]\ngolden = \"golden/v1/" + family + ".h5\"\ncase = \"" + id + "\"\n";
}

}  // namespace veridem::golden
