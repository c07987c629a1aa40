#pragma once
// Test helpers for error messages: the text of the rhap::Error an expression throws.
#include <gtest/gtest.h>

#include <string>

#include "rhap/core/error.h"

namespace rhap::test {

// The message of the rhap::Error that f throws ("" when it does not throw).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace rhap::test

#define EXPECT_ERROR_HAS(expr, text)                                              \
  do {                                                                            \
    const std::string msg_ = ::rhap::test::error_of([&] { (void)(expr); });       \
    EXPECT_NE(msg_.find(text), std::string::npos) << "message: '" << msg_ << "'"; \
  } while (0)
