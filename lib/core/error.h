// Errors the library throws. Only apps/ decide to exit.
#pragma once

#include <stdexcept>
#include <string>

namespace plenoscene {

// Bad user input: the message names the file, the key or line, and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A numerical fault the library detected in its own results (e.g. a non-finite value);
// the message names the facet, direction and wavelength so the case can be re-run alone.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plenoscene
