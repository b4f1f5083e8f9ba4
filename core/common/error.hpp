#pragma once
// Errors that name their place (STYLE.md section 3): the JSON pointer of a bad input, or the
// stone/cell of a numerical guard. The CLI maps InputError to exit code 2, everything else to 1.
#include <stdexcept>
#include <string>

namespace riprap {

/// Bad user input: what key, what value, what is allowed.
class InputError : public std::runtime_error {
 public:
  InputError(std::string pointer, std::string value, std::string allowed);
  const std::string& pointer() const { return pointer_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string pointer_, value_, allowed_;
};

/// A guard tripped during a run (NaN, step too small, overlap, CFL): the run stops instead of
/// writing garbage. `where` names the stone or cell.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& guard, const std::string& where, const std::string& detail);
};

}  // namespace riprap
