// The one reader of numeric command-line options: the text is read in the
// run's precision T (from its decimal digits, not through double), and a bad
// value gives a message that names the option.
#pragma once

#include "veridem/precision.hpp"

#include <boost/math/special_functions/fpclassify.hpp>

#include <exception>
#include <stdexcept>
#include <string>

namespace veridem {

enum class OptionRange { any, non_negative, positive };

template <class T> T decimal_option(const std::string& text, const char* option, OptionRange range = OptionRange::any) {
  T value;
  try {
    value = from_decimal<T>(text);
  } catch (const std::exception&) {
    throw std::invalid_argument(std::string(option) + ": '" + text + "' is not a number");
  }
  if (range == OptionRange::any) return value;
  const bool positive = range == OptionRange::positive;
  if (!(positive ? value > 0 : value >= 0) || !boost::math::isfinite(value))
    throw std::invalid_argument(std::string(option) + " = " + text + (positive ? " must be > 0" : " must be >= 0"));
  return value;
}

}  // namespace veridem
