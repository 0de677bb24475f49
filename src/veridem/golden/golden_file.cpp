#include "veridem/golden/golden_file.hpp"

#include "veridem/golden/vocabulary.hpp"
#include "veridem/io/exact_values.hpp"
#include "veridem/io/read_exact.hpp"
#include "veridem/version.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace veridem::golden {
namespace {

std::size_t elements(const std::vector<std::size_t>& shape) {
  std::size_t n = 1;
  for (std::size_t d : shape) n *= d;
  return n;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

template <class T> std::vector<double> doubles(const std::vector<T>& v) { return {v.begin(), v.end()}; }

std::vector<double> flat(const std::vector<Vec3<double>>& v) {
  std::vector<double> f;
  for (const auto& x : v) f.insert(f.end(), {x.x(), x.y(), x.z()});
  return f;
}

// input/particles/all, H5MD-like (docs/golden-format.md).
void write_state(const h5::Node& all, const System<double>& s) {
  const std::size_t n = s.particles.size();
  const h5::Node box = all.group("box");
  box.attribute("dimension", std::vector<long long>{3});
  box.attribute("boundary", "periodic periodic periodic");
  const Vec3<double> L = s.box.edges();
  box.dataset("edges", {L.x(), L.y(), L.z()}, {3}).attribute("units", "m");
  std::vector<long long> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<long long>(i);
  all.integers("id", ids, {n});
  all.dataset("position", flat(s.particles.position), {n, 3}).attribute("units", "m");
  all.dataset("velocity", flat(s.particles.velocity), {n, 3}).attribute("units", "m/s");
  all.dataset("radius", s.particles.radius, {n}).attribute("units", "m");
  all.dataset("mass", s.particles.mass, {n}).attribute("units", "kg");
}

void write_expected(const h5::Node& expected, const Expected& q) {
  const h5::Node g = expected.group(q.name);
  if (q.precision == "bin50") write_exact(g, "value", q.value, q.shape);
  else g.dataset("value", doubles(q.value), q.shape);
  g.attribute("units", q.units);
  g.attribute("convention", q.convention);
  g.attribute("oracle", q.oracle);
  g.attribute("scheme", q.scheme);
  g.attribute("comparison", q.comparison);
  g.attribute("horizon", q.horizon);
  g.attribute("tolerance_abs", q.tolerance_abs);
  g.attribute("tolerance_rel", q.tolerance_rel);
  g.attribute("tolerance_reason", q.tolerance_reason);
  g.attribute("precision", q.precision);
}

void write_case(const h5::Node& cases, const Case& c) {
  const h5::Node g = cases.group(c.id);
  g.attribute("comment", c.comment);
  g.attribute("flags", joined(c.flags));
  g.attribute("kind", c.kind);
  const h5::Node input = g.group("input");
  input.string("scene", c.scene);
  const h5::Node parameters = input.group("parameters");
  for (const Parameter& p : c.parameters) {
    const h5::Node d = parameters.dataset(p.name, {p.value}, {});
    d.attribute("units", p.units);
    d.attribute("decimal", p.decimal);
  }
  for (const auto& [name, value] : c.text_parameters) parameters.string(name, value);
  write_state(input.group("particles").group("all"), c.state);
  const h5::Node expected = g.group("expected");
  for (const Expected& q : c.expected) write_expected(expected, q);
}

void write_glossary(const h5::Node& g, const Glossary& words) {
  for (const auto& [name, meaning] : words) g.attribute(name, meaning);
}

}  // namespace

void validate(const Case& c) {
  std::set<std::string> known;
  for (const auto& [name, meaning] : flag_meanings()) known.insert(name);
  for (const std::string& f : c.flags)
    if (!known.count(f)) throw std::invalid_argument("golden case " + c.id + ": flag '" + f + "' is not in the flag dictionary");
  if (c.id.empty() || c.id.find('/') != std::string::npos) throw std::invalid_argument("golden case id '" + c.id + "' is empty or has a '/'");
  for (const Expected& q : c.expected) {
    if (q.value.size() != elements(q.shape))
      throw std::invalid_argument("golden case " + c.id + ": " + q.name + " has " + std::to_string(q.value.size()) +
                                  " values for its shape");
    for (const bin50& v : q.value)
      if (!boost::math::isfinite(v)) throw std::invalid_argument("golden case " + c.id + ": " + q.name + " is not finite");
    if (!(q.tolerance_abs >= 0) || !(q.tolerance_rel >= 0) || q.tolerance_reason.empty())
      throw std::invalid_argument("golden case " + c.id + ": " + q.name + " needs a tolerance >= 0 and its reason");
  }
}

void write_family_file(const std::string& path, const Family& family, const std::vector<Case>& fresh,
                       const h5::InputFile* previous, const std::vector<std::string>& kept) {
  for (const Case& c : fresh) validate(c);
  h5::OutputFile file(path);
  const h5::Node root = file.root();
  root.attribute("schema", "veridem-golden");
  root.attribute("schema_version", std::vector<long long>{1, 0});
  root.attribute("family", family.name);
  root.attribute("header", family.header);
  root.attribute("generator", version_string());
  write_glossary(root.group("conventions"), conventions());
  write_glossary(root.group("flags"), flag_meanings());
  const h5::Node cases = root.group("cases");
  std::vector<std::pair<std::string, const Case*>> order;
  for (const Case& c : fresh) order.emplace_back(c.id, &c);
  for (const std::string& id : kept) order.emplace_back(id, nullptr);
  std::sort(order.begin(), order.end());
  for (std::size_t i = 1; i < order.size(); ++i)
    if (order[i].first == order[i - 1].first) throw std::logic_error("golden: case id " + order[i].first + " twice");
  for (const auto& [id, c] : order) {
    if (c) write_case(cases, *c);
    else previous->copy("/cases/" + id, cases, id);
  }
  file.commit();
}

std::vector<std::string> case_ids(const h5::InputFile& file) { return file.exists("/cases") ? file.children("/cases") : std::vector<std::string>{}; }

std::vector<std::string> differences(const h5::InputFile& file, const Case& c) {
  std::vector<std::string> found;
  const std::string at = "/cases/" + c.id;
  auto compare = [&](const std::string& what, const std::vector<bin50>& fresh, const std::string& dataset, bool exact) {
    if (!file.exists(dataset)) {
      found.push_back(what + ": not in the file");
      return;
    }
    const std::vector<bin50> old = exact ? read_exact<bin50>(file, dataset).values : exact_values(file.read_float64(dataset).values);
    if (old.size() != fresh.size()) {
      found.push_back(what + ": " + std::to_string(fresh.size()) + " values, the file has " + std::to_string(old.size()));
      return;
    }
    std::size_t changed = 0, first = 0;
    for (std::size_t i = 0; i < old.size(); ++i)
      if (old[i] != fresh[i] && !changed++) first = i;
    if (changed)
      found.push_back(what + ": " + std::to_string(changed) + " of " + std::to_string(old.size()) + " values changed, first [" +
                      std::to_string(first) + "] " + to_decimal(fresh[first]) + ", the file has " + to_decimal(old[first]));
  };
  for (const Expected& q : c.expected) {
    const std::string g = at + "/expected/" + q.name;
    std::vector<bin50> nearest;  // what `value` holds: the nearest doubles
    for (const bin50& v : q.value) nearest.push_back(bin50(double(v)));
    compare(q.name, nearest, g + "/value", false);
    if (q.precision == "bin50") compare(q.name + " (exact)", q.value, g + "/value", true);
    if (file.exists(g))
      for (const auto& [t, fresh] : {std::pair{"tolerance_abs", q.tolerance_abs}, std::pair{"tolerance_rel", q.tolerance_rel}}) {
        const std::optional<double> stored =
            file.has_attribute(g, t) ? std::optional<double>(file.read_float64_attribute(g, t)) : std::nullopt;
        if (stored != fresh)
          found.push_back(q.name + ": " + t + " " + to_decimal(fresh) + ", the file has " +
                          (stored ? to_decimal(*stored) : std::string("none")));
      }
  }
  const std::string state = at + "/input/particles/all/";
  compare("input position", exact_values(flat(c.state.particles.position)), state + "position", false);
  compare("input velocity", exact_values(flat(c.state.particles.velocity)), state + "velocity", false);
  compare("input radius", exact_values(c.state.particles.radius), state + "radius", false);
  compare("input mass", exact_values(c.state.particles.mass), state + "mass", false);
  if (file.exists(at + "/input/scene") && file.read_string(at + "/input/scene") != c.scene) found.push_back("input scene text differs");
  return found;
}

}  // namespace veridem::golden
