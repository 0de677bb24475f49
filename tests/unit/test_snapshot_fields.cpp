// The table of snapshot fields (observables/snapshot_fields.hpp) is the one
// list of what a run's time series holds: the docs list exactly its names
// and units, in its order.
#include "veridem/observables/snapshot_fields.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace veridem {
namespace test_snapshot_fields {

struct Row {
  std::string name, units;
  bool operator==(const Row&) const = default;
};

std::vector<Row> rows_of_the_docs_table() {
  std::ifstream in(VERIDEM_SOURCE_DIR "/docs/output-format.md");
  EXPECT_TRUE(in) << "docs/output-format.md";
  const std::regex row(R"(^\| `([a-z_]+)` \| ([^|]+?) \|)");
  std::vector<Row> rows;
  bool in_section = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Time-series fields";
    std::smatch m;
    if (in_section && std::regex_search(line, m, row)) rows.push_back({m[1], m[2]});
  }
  return rows;
}

TEST(SnapshotFields, DocsListExactlyTheFieldsOfTheTable) {
  std::vector<Row> table;
  for_each_snapshot_field([&](const SnapshotField& f, auto) { table.push_back({std::string(f.name), std::string(f.units)}); });
  EXPECT_EQ(rows_of_the_docs_table(), table);
}

TEST(SnapshotFields, EveryFieldHasAUniqueName) {
  std::vector<std::string> names;
  for_each_snapshot_field([&](const SnapshotField& f, auto) { names.emplace_back(f.name); });
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

}  // namespace test_snapshot_fields
}  // namespace veridem
