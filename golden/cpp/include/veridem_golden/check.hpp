// The checker's rule (docs/golden-format.md): a candidate value c passes
// against a golden value g when the shapes are equal and every element has
//     |c − g| ≤ tolerance_abs + tolerance_rel · |g|;
// NaN never passes; rows-unordered values are compared after sorting both
// arrays' rows.  check() applies it to every quantity a candidate shares
// with the golden files and lists what it skipped and what it did not know:
// a quantity that cases of its kind judge but its own case leaves out (a
// collision's e where its tolerance bound exceeds 0.5) is skipped, a name no
// case of the kind judges is unknown (a typo must not pass silently).
#pragma once

#include "veridem_golden/candidate.hpp"
#include "veridem_golden/golden.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace veridem_golden {

// One compared quantity, reported at its worst element.
struct Row {
  std::string case_id, quantity;
  bool passed = false;
  // The worst element's (after sorting, for rows-unordered); null for a shape
  // mismatch or an array with no elements.
  std::optional<std::vector<std::size_t>> index;
  std::optional<double> candidate, golden, error, allowed;  // null for a shape mismatch or a non-finite candidate
  std::string message;                                       // why it failed ("" when it passed)
};

// A skipped or unknown entry; `quantity` is null when it is about a whole case.
struct Listed {
  std::string case_id;
  std::optional<std::string> quantity;
  std::string reason;
};

struct Report {
  std::string golden, candidate, code, scheme;  // the golden directory and candidate file as named
  std::vector<Row> rows;
  std::vector<Listed> skipped, unknown;

  std::size_t passed() const { return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.passed; })); }
  // Failed rows plus unknown entries (a typo must not pass silently).
  std::size_t failed() const { return rows.size() - passed() + unknown.size(); }
  // 0: everything compared passed and something was compared; 1 otherwise.
  // (2, a malformed file, is an exception before any report exists.)
  int exit_status() const { return failed() == 0 && !rows.empty() ? 0 : 1; }
};

namespace detail {

// Both arrays' rows sorted lexicographically (values are finite here).
inline void sort_rows(Array& a) {
  if (a.shape.empty() || a.shape.front() == 0) return;
  const std::size_t width = a.size() / a.shape.front();
  std::vector<std::vector<double>> rows(a.shape.front());
  for (std::size_t r = 0; r < rows.size(); ++r)
    rows[r].assign(a.values.begin() + r * width, a.values.begin() + (r + 1) * width);
  std::sort(rows.begin(), rows.end());
  for (std::size_t r = 0; r < rows.size(); ++r) std::copy(rows[r].begin(), rows[r].end(), a.values.begin() + r * width);
}

inline std::string index_text(const std::vector<std::size_t>& index) {
  std::string text = "[";
  for (std::size_t k = 0; k < index.size(); ++k) text += (k ? ", " : "") + std::to_string(index[k]);
  return text + "]";
}

}  // namespace detail

// Judges one candidate value against one golden quantity.
inline Row compare(const std::string& case_id, const Expected& golden, Array candidate) {
  Row row;
  row.case_id = case_id;
  row.quantity = golden.quantity;
  if (golden.value.rank() == 0 && candidate.shape == std::vector<std::size_t>{1}) candidate.shape.clear();
  if (candidate.shape != golden.value.shape) {
    row.message = "shape " + shape_text(candidate.shape) + " differs from the golden shape " + shape_text(golden.value.shape);
    return row;
  }
  for (std::size_t i = 0; i < candidate.size(); ++i)
    if (!std::isfinite(candidate.values[i])) {
      row.index = unravel(i, candidate.shape);
      row.message = "candidate is " + number_text(candidate.values[i]) + " at index " + detail::index_text(*row.index);
      return row;
    }
  Array g = golden.value;
  if (golden.comparison == "rows-unordered") {
    detail::sort_rows(candidate);
    detail::sort_rows(g);
  }
  // The worst element: failing before passing, then by error / allowed
  // (0 when the error is 0, ∞ when only the allowance is 0); ties keep the first.
  std::size_t worst = 0, failing = 0;
  bool worst_fails = false;
  double worst_ratio = -1;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double error = std::fabs(candidate.values[i] - g.values[i]);
    // volatile: the product is rounded before the sum (no fused multiply-add),
    // so the rule is evaluated in plain double arithmetic on every compiler.
    const volatile double scaled = golden.tolerance_rel * std::fabs(g.values[i]);
    const double allowed = golden.tolerance_abs + scaled;
    const bool fails = !(error <= allowed);
    const double ratio = error == 0 ? 0 : allowed == 0 ? std::numeric_limits<double>::infinity() : error / allowed;
    failing += fails;
    if ((fails && !worst_fails) || (fails == worst_fails && ratio > worst_ratio)) {
      worst = i, worst_fails = fails, worst_ratio = ratio;
      row.error = error, row.allowed = allowed;
    }
  }
  row.passed = failing == 0;
  if (g.size() == 0) {
    row.message = "no elements";
    return row;
  }
  row.index = unravel(worst, g.shape);
  row.candidate = candidate.values[worst];
  row.golden = g.values[worst];
  if (failing)
    row.message = std::to_string(failing) + " of " + std::to_string(g.size()) + " elements outside the tolerance";
  // Its rounding alone may exceed a double-precision tolerance: say so.
  if (failing && !candidate.narrow_type.empty())
    row.message += " (the candidate stores it as " + candidate.narrow_type + "; the format asks for float64)";
  return row;
}

// Every quantity the candidate shares with the golden files, in file,
// case and quantity order.  Throws when two golden files hold the same case.
inline Report check(const std::vector<GoldenFile>& golden, const Candidate& candidate, const std::string& golden_name) {
  Report report{golden_name, candidate.path, candidate.code, candidate.scheme, {}, {}, {}};
  std::map<std::string, std::pair<const Case*, const std::string*>> known;  // id → case, file
  std::map<std::string, std::set<std::string>> judged_by_kind;             // kind → quantities some case judges
  for (const auto& file : golden)
    for (const auto& c : file.cases) {
      if (const auto [at, inserted] = known.emplace(c.id, std::pair{&c, &file.path}); !inserted)
        throw std::runtime_error(file.path + ": /cases/" + c.id + ": case id also in " + *at->second.second);
      for (const auto& e : c.expected) judged_by_kind[c.kind].insert(e.quantity);
    }
  for (const auto& file : golden)
    for (const auto& c : file.cases) {
      const auto given = candidate.cases.find(c.id);
      if (given == candidate.cases.end()) {
        report.skipped.push_back({c.id, std::nullopt, "not in the candidate"});
        continue;
      }
      for (const auto& e : c.expected) {
        const auto value = given->second.find(e.quantity);
        if (e.scheme != "any" && e.scheme != candidate.scheme)
          report.skipped.push_back({c.id, e.quantity, "scheme " + e.scheme + "; the candidate's is " + candidate.scheme +
                                                          (value == given->second.end() ? "" : " (its value is not judged)")});
        else if (value == given->second.end())
          report.skipped.push_back({c.id, e.quantity, "not in the candidate"});
        else
          report.rows.push_back(compare(c.id, e, value->second));
      }
    }
  for (const auto& [id, quantities] : candidate.cases) {
    const auto at = known.find(id);
    if (at == known.end() && quantities.empty()) report.unknown.push_back({id, std::nullopt, "no such case in the golden files"});
    for (const auto& [quantity, value] : quantities) {
      const Case* golden_case = at == known.end() ? nullptr : at->second.first;
      if (!golden_case)
        report.unknown.push_back({id, quantity, "no such case in the golden files"});
      else if (golden_case->find(quantity))
        continue;
      else if (judged_by_kind[golden_case->kind].count(quantity))
        report.skipped.push_back({id, quantity, "not judged in this case (other " + golden_case->kind + " cases judge it)"});
      else
        report.unknown.push_back({id, quantity, "no such quantity in the " + golden_case->kind + " cases"});
    }
  }
  return report;
}

// Loads the golden directory and the candidate file, then checks.
inline Report check_files(const std::string& candidate_path, const std::string& golden_directory) {
  return check(load_golden_directory(golden_directory), load_candidate(candidate_path), golden_directory);
}

}  // namespace veridem_golden
