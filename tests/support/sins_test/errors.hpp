// For the tests of user-facing errors: the message of the exception of type E that f throws, or
// "(nothing thrown)". An exception of another type is not caught, so it fails the test.
#pragma once

#include <exception>
#include <string>

namespace sins_test {

template <class E = std::exception, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

}  // namespace sins_test
