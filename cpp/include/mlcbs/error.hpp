#pragma once
// Errors raised on bad input. The CLI maps InputError to exit status 2, the Python bindings to ValueError.
#include <stdexcept>
#include <string>

namespace mlcbs {

class InputError : public std::runtime_error {
 public:
  // line = 0 when the problem concerns the file as a whole (or an argument, with file empty).
  InputError(std::string file, int line, std::string problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string problem_;
};

}  // namespace mlcbs
