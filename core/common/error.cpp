#include "common/error.hpp"

#include <cmath>

#include "common/vec3.hpp"

namespace riprap {

double sphere_diameter(double volume) {
  return std::cbrt(6.0 * volume / kPi);
}

namespace {
std::string input_message(const std::string& pointer, const std::string& value,
                          const std::string& allowed) {
  // "missing" and "unknown key ..." describe themselves; other values are judged.
  const bool self = value == "missing" || value.rfind("unknown key", 0) == 0;
  return pointer + ": " + value + (self ? "; " : " is not allowed; ") + allowed;
}
}  // namespace

InputError::InputError(std::string pointer, std::string value, std::string allowed)
    : std::runtime_error(input_message(pointer, value, allowed)),
      pointer_(std::move(pointer)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

NumericalError::NumericalError(const std::string& guard, const std::string& where,
                               const std::string& detail)
    : std::runtime_error("numerical guard '" + guard + "' stopped the run at " + where + ": " +
                         detail) {}

}  // namespace riprap
