// Writes a family's golden file (layout: docs/golden-format.md) and
// compares cases with a file already written.
#pragma once

#include "veridem/golden/families.hpp"
#include "veridem/io/h5_file.hpp"

#include <string>
#include <vector>

namespace veridem::golden {

// Refuses (std::invalid_argument) a case whose flags are not all in the
// flag dictionary, or whose expected values are not finite or mis-shaped.
void validate(const Case& c);

// Writes `path` atomically: the fresh cases, and the cases named in `kept`
// copied unchanged from `previous`; all in id order.
void write_family_file(const std::string& path, const Family& family, const std::vector<Case>& fresh,
                       const h5::InputFile* previous, const std::vector<std::string>& kept);

// The differences between a fresh case and the same case in a file, one
// line each ("e: value 0.80444... was 0.80443..."); empty when every input
// and expected value and tolerance is bit-identical.
std::vector<std::string> differences(const h5::InputFile& file, const Case& c);

// Case ids in a golden file.
std::vector<std::string> case_ids(const h5::InputFile& file);

}  // namespace veridem::golden
