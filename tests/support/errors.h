// Test helper: the message of the gift::InputError a call throws.
#pragma once

#include <functional>
#include <string>

#include "gift/core/error.h"

namespace gift::testing {

// what() of the InputError f throws, or "" when it throws none.
inline std::string input_error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace gift::testing
