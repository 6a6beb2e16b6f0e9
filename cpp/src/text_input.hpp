#pragma once
// Line-oriented reading shared by the .map and .scen parsers: numbered lines, strict integers.
#include <fstream>
#include <string>
#include <vector>

#include "mlcbs/error.hpp"

namespace mlcbs::detail {

// Reads all lines of a text file (a trailing '\r' is dropped); throws InputError if it cannot be read.
std::vector<std::string> read_lines(const std::string& path);
// Splits on runs of spaces and tabs.
std::vector<std::string> split_fields(const std::string& line);
// Parses a whole field as a decimal int; throws InputError(file, line, "<what> '<text>' is not an integer").
int parse_int(const std::string& text, const std::string& what, const std::string& file, int line);

}  // namespace mlcbs::detail
