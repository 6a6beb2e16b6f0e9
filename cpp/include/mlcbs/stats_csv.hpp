#pragma once
// The stats CSV: one row per run, appended, with a header when the file is new.
#include <cstdint>
#include <string>
#include <vector>

#include "mlcbs/cbs.hpp"

namespace mlcbs {

struct RunLabel {
  std::string map, scen;
  int k = 0;
  std::string solver;
  std::uint64_t seed = 0;
};

std::vector<std::string> csv_header();
std::vector<std::string> csv_row(const RunLabel& label, const SolveResult& result);
// Appends one row; writes the header first when the file is new or empty. Throws InputError when an existing
// file has a different header (appending would corrupt it) or cannot be written.
void append_csv(const std::string& path, const RunLabel& label, const SolveResult& result);

}  // namespace mlcbs
