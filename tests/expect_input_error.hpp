#pragma once
// A check shared by the tests: `f` throws mlei::InputError and its message contains `fragment`.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei::test {

inline void expect_input_error(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one naming " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace mlei::test
