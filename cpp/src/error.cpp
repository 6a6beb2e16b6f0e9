#include "mlcbs/error.hpp"

namespace mlcbs {

static std::string format_message(const std::string& file, int line, const std::string& problem) {
  if (file.empty()) return problem;
  if (line <= 0) return file + ": " + problem;
  return file + ":" + std::to_string(line) + ": " + problem;
}

InputError::InputError(std::string file, int line, std::string problem)
    : std::runtime_error(format_message(file, line, problem)),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(problem)) {}

}  // namespace mlcbs
