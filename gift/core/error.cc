#include "gift/core/error.h"

#include <utility>

namespace gift {
namespace {

std::string compose(const std::string& input, const std::string& problem,
                    const std::string& hint) {
  std::string message = input + ": " + problem;
  if (!hint.empty()) message += "; hint: " + hint;
  return message;
}

}  // namespace

InputError::InputError(std::string input, std::string problem, std::string hint)
    : std::runtime_error(compose(input, problem, hint)),
      input_(std::move(input)),
      problem_(std::move(problem)),
      hint_(std::move(hint)) {}

}  // namespace gift
