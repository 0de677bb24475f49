// A check report as `veridem check` prints it (docs/golden-format.md): a
// table, the skipped and unknown entries and a summary line; or one JSON object.
#pragma once

#include "veridem_golden/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace veridem_golden {

namespace detail {

// "-" for null; the error and allowance to 4 digits, values exactly.
inline std::string optional_number(const std::optional<double>& v, bool exact) {
  if (!v) return "-";
  if (exact) return number_text(*v);
  char text[40];
  std::snprintf(text, sizeof text, "%.3e", *v);
  return text;
}

inline std::string padded(const std::string& text, std::size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
}

inline std::string index_cell(const Row& row) { return row.index ? index_text(*row.index) : "-"; }

inline std::string entry_text(const Listed& l) {
  return "  " + l.case_id + (l.quantity ? " " + *l.quantity : "") + ": " + l.reason + "\n";
}

inline std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

inline std::string json_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? number_text(*v) : "null";
}

inline std::string json_listed(const Listed& l) {
  return "{\"case\": " + json_string(l.case_id) + ", \"quantity\": " + (l.quantity ? json_string(*l.quantity) : "null") +
         ", \"reason\": " + json_string(l.reason) + "}";
}

}  // namespace detail

// The table, one row per compared quantity (a failed row's reason indented
// under it), then the skipped and unknown entries and
// "N passed, N failed, N skipped".
inline std::string format_table(const Report& r) {
  std::size_t case_width = 4, quantity_width = 8, index_width = 5;
  for (const auto& row : r.rows) {
    case_width = std::max(case_width, row.case_id.size());
    quantity_width = std::max(quantity_width, row.quantity.size());
    index_width = std::max(index_width, detail::index_cell(row).size());
  }
  using detail::padded;
  std::string out = "candidate " + r.candidate + " (" + r.code + ", scheme " + r.scheme + ") against " + r.golden + "\n";
  out += padded("case", case_width) + "  " + padded("quantity", quantity_width) + "  " + padded("index", index_width) + "  " +
         padded("candidate", 24) + "  " + padded("golden", 24) + "  " + padded("error", 9) + "  " + padded("allowed", 9) + "  result\n";
  for (const auto& row : r.rows) {
    out += padded(row.case_id, case_width) + "  " + padded(row.quantity, quantity_width) + "  " +
           padded(detail::index_cell(row), index_width) + "  " + padded(detail::optional_number(row.candidate, true), 24) +
           "  " + padded(detail::optional_number(row.golden, true), 24) + "  " +
           padded(detail::optional_number(row.error, false), 9) + "  " + padded(detail::optional_number(row.allowed, false), 9) +
           "  " + (row.passed ? "PASS" : "FAIL") + "\n";
    if (!row.message.empty()) out += "    " + row.message + "\n";
  }
  if (!r.skipped.empty()) out += "skipped:\n";
  for (const auto& s : r.skipped) out += detail::entry_text(s);
  if (!r.unknown.empty()) out += "unknown (each counts as failed):\n";
  for (const auto& u : r.unknown) out += detail::entry_text(u);
  return out + std::to_string(r.passed()) + " passed, " + std::to_string(r.failed()) + " failed, " +
         std::to_string(r.skipped.size()) + " skipped\n";
}

// The JSON object of docs/golden-format.md, on one line.
inline std::string format_json(const Report& r) {
  using detail::json_number;
  using detail::json_string;
  std::string out = "{\"golden\": " + json_string(r.golden) + ", \"candidate\": " + json_string(r.candidate) +
                    ", \"code\": " + json_string(r.code) + ", \"scheme\": " + json_string(r.scheme) + ", \"rows\": [";
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const Row& row = r.rows[k];
    out += std::string(k ? ", " : "") + "{\"case\": " + json_string(row.case_id) + ", \"quantity\": " + json_string(row.quantity) +
           ", \"passed\": " + (row.passed ? "true" : "false") + ", \"index\": " + (row.index ? detail::index_text(*row.index) : "null") + ", \"candidate\": " +
           json_number(row.candidate) + ", \"golden\": " + json_number(row.golden) + ", \"error\": " + json_number(row.error) +
           ", \"allowed\": " + json_number(row.allowed) + ", \"message\": " + json_string(row.message) + "}";
  }
  out += "], \"skipped\": [";
  for (std::size_t k = 0; k < r.skipped.size(); ++k) out += (k ? ", " : "") + detail::json_listed(r.skipped[k]);
  out += "], \"unknown\": [";
  for (std::size_t k = 0; k < r.unknown.size(); ++k) out += (k ? ", " : "") + detail::json_listed(r.unknown[k]);
  return out + "], \"passed\": " + std::to_string(r.passed()) + ", \"failed\": " + std::to_string(r.failed()) +
         ", \"skipped_count\": " + std::to_string(r.skipped.size()) + "}\n";
}

}  // namespace veridem_golden
