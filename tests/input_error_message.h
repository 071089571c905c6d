// The message of the InputError a call throws, for the tests of what bad input says. Not a
// test file itself (the glob picks up *_test.cpp only).
#pragma once

#include "core/error.h"

#include <functional>
#include <string>

namespace plenoscene::test {

// "" when `run` throws no InputError.
inline std::string inputErrorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace plenoscene::test
