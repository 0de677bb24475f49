// "Did you mean ...?" for unknown keys and names.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace veridem {

// The candidate closest to `word` by edit distance, or "" when none is
// close enough to be a plausible typo (distance > max(2, |word|/3)).
std::string nearest_name(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace veridem
