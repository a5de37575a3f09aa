// The one error type for bad input anywhere in gift and sim.
//
// Public entry points check what they are given and throw InputError with a
// message that names the input (a file, an option, a mesh) and gives a hint.
// The command line prints "error: <what()>" and exits 2. Anything else that
// escapes (std::runtime_error, ...) is a failure of ours and exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace gift {

class InputError : public std::runtime_error {
 public:
  // input: what was wrong, as the user knows it ("pose '--from'",
  //        "file 'demo.txt' line 12", "mesh 'bottle.obj'").
  // problem: what is wrong with it.
  // hint: what to do about it (may be empty).
  InputError(std::string input, std::string problem, std::string hint = "");

  const std::string& input() const { return input_; }
  const std::string& problem() const { return problem_; }
  const std::string& hint() const { return hint_; }

 private:
  std::string input_;
  std::string problem_;
  std::string hint_;
};

}  // namespace gift
