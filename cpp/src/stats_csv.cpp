#include "mlcbs/stats_csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "mlcbs/error.hpp"

namespace mlcbs {

namespace {

std::string join(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n") == std::string::npos) {
      line += f;
    } else {  // RFC 4180 quoting
      line += '"';
      for (char c : f) line += c == '"' ? std::string("\"\"") : std::string(1, c);
      line += '"';
    }
  }
  return line;
}

std::string number(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

}  // namespace

std::vector<std::string> csv_header() {
  std::vector<std::string> names{"map", "scen", "k", "solver", "seed", "status", "cost", "lower_bound"};
  for (const auto& [name, value] : SolverStats{}.named()) names.push_back(name);
  return names;
}

std::vector<std::string> csv_row(const RunLabel& label, const SolveResult& result) {
  std::vector<std::string> row{label.map,
                               label.scen,
                               std::to_string(label.k),
                               label.solver,
                               std::to_string(label.seed),
                               status_name(result.status),
                               result.status == Status::Optimal ? std::to_string(result.cost) : "",
                               std::to_string(result.lower_bound)};
  for (const auto& [name, value] : result.stats.named()) row.push_back(number(value));
  return row;
}

void append_csv(const std::string& path, const RunLabel& label, const SolveResult& result) {
  const std::string header = join(csv_header());
  std::string first_line;
  bool has_content = false;
  {
    std::ifstream in(path);
    if (in && std::getline(in, first_line)) has_content = true;
  }
  if (!first_line.empty() && first_line.back() == '\r') first_line.pop_back();
  if (has_content && first_line != header)
    throw InputError(path, 1, "existing stats file has a different header; refusing to append to it");
  std::ofstream out(path, std::ios::app);
  if (!out) throw InputError(path, 0, "cannot open stats file for appending");
  if (!has_content) out << header << '\n';
  out << join(csv_row(label, result)) << '\n';
  if (!out) throw InputError(path, 0, "write error");
}

}  // namespace mlcbs
