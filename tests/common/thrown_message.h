// What an invalid-argument check says: the message of the std::invalid_argument that f()
// throws, or "<nothing thrown>", for EXPECT_THAT(..., HasSubstr(...)) on validation errors.
#pragma once

#include <stdexcept>
#include <string>

namespace mm::test {

template <typename F>
std::string ThrownMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

}  // namespace mm::test
