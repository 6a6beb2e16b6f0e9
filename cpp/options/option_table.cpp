#include "options/option_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "options/configurations.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

namespace {

constexpr double kNoUpperBound = std::numeric_limits<double>::infinity();
constexpr double kMaxCount = 9007199254740992.0;  // 2^53: every integer up to it is exact as a double

template <class Entry>
std::vector<std::string> names(const std::vector<Entry>& entries) {
  std::vector<std::string> out;
  for (const Entry& e : entries) out.emplace_back(e.name);
  return out;
}

// The table's entries are built from these, each a field of SolverOptions.
OptionSpec flag_option(std::string name, std::string flag, bool SolverOptions::*field, std::string help) {
  return {std::move(name), std::move(flag), 0, OptionType::Flag, 0, 1, false, nullptr, std::move(help),
          [field](SolverOptions& o, const OptionValue& v) { o.*field = std::get<bool>(v); },
          [field](const SolverOptions& o) { return OptionValue(o.*field); }};
}

template <class Int>
OptionSpec count_option(std::string name, std::string flag, Int SolverOptions::*field, double lo, double hi,
                        std::string help) {
  return {std::move(name), std::move(flag), 0, OptionType::Count, lo, hi, false, nullptr, std::move(help),
          [field](SolverOptions& o, const OptionValue& v) { o.*field = static_cast<Int>(std::get<std::uint64_t>(v)); },
          [field](const SolverOptions& o) { return OptionValue(static_cast<std::uint64_t>(o.*field)); }};
}

std::vector<OptionSpec> make_table() {
  std::vector<OptionSpec> t;
  t.push_back({"time_limit", "cutoffTime", 't', OptionType::Real, 0, kNoUpperBound, true, nullptr,
               "time limit in seconds, on the clock",
               [](SolverOptions& o, const OptionValue& v) { o.time_limit_s = std::get<double>(v); },
               [](const SolverOptions& o) { return OptionValue(o.time_limit_s); }});
  t.push_back({"clock", "clock", 0, OptionType::Choice, 0, 0, false,
               [] { return std::vector<std::string>{"wall", "cpu"}; },
               "what the limit counts: wall = elapsed seconds, cpu = the process's CPU seconds (the same budget "
               "however loaded the machine is; runtime_s is then CPU time)",
               [](SolverOptions& o, const OptionValue& v) { parse_budget_clock(std::get<std::string>(v), o.clock); },
               [](const SolverOptions& o) { return OptionValue(std::string(budget_clock_name(o.clock))); }});
  t.push_back(count_option("node_limit", "nodeLimit", &SolverOptions::node_limit, 0, kMaxCount,
                           "stop after expanding this many CT nodes (0: no limit)"));
  t.push_back({"seed", "seed", 0, OptionType::Seed, 0, 0, false, nullptr, "seed of all tie-breaking",
               [](SolverOptions& o, const OptionValue& v) { o.seed = std::get<std::uint64_t>(v); },
               [](const SolverOptions& o) { return OptionValue(o.seed); }});
  t.push_back({"heuristic", "heuristic", 0, OptionType::Choice, 0, 0, false, [] { return names(heuristic_types()); },
               "CT-node heuristic: none, cg, dg or wdg (CBSH2's)",
               [](SolverOptions& o, const OptionValue& v) { o.heuristic = &heuristic_type(std::get<std::string>(v)); },
               [](const SolverOptions& o) { return OptionValue(std::string(o.heuristic->name)); }});
  t.push_back({"selector", "selector", 0, OptionType::Choice, 0, 0, false, [] { return names(selector_types()); },
               "conflict selection: o0 = cardinal first, o0-latest = o0 with ties to the latest conflict, earliest, "
               "random, or a lookahead oracle: o1 = tightest child bound, o2 = fewest child conflicts, o1o2 = o1, "
               "ties by o2; linear = a learned ranker (a model)",
               [](SolverOptions& o, const OptionValue& v) { o.selector = &selector_type(std::get<std::string>(v)); },
               [](const SolverOptions& o) { return OptionValue(std::string(o.selector->name)); }});
  t.push_back(flag_option("clusters", "clusterHeuristic", &SolverOptions::clusters,
                          "the cluster heuristic: groups of pairwise independent agents that cannot all keep their "
                          "costs add their extra cost to the heuristic's bound"));
  t.push_back(flag_option("bypass", "bypass", &SolverOptions::bypass,
                          "adopt equally cheap child paths with fewer conflicts"));
  t.push_back(flag_option("safe_intervals", "safeIntervals", &SolverOptions::safe_intervals,
                          "plan single agents by safe intervals (SIPP): waits cost no search, paths cost the same"));
  t.push_back(flag_option("portfolio", "portfolio", &SolverOptions::portfolio,
                          "two searches in turns on one thread, O0 with ties to the earliest and to the latest "
                          "conflict: the first to finish answers (both are optimal)"));
  for (const ReasoningType& r : reasoning_types())
    t.push_back({r.name, r.cli_name, 0, OptionType::Flag, 0, 1, false, nullptr, r.help,
                 [mark = r.mark](SolverOptions& o, const OptionValue& v) { o.reasoning.set(mark, std::get<bool>(v)); },
                 [mark = r.mark](const SolverOptions& o) { return OptionValue(o.reasoning.has(mark)); }});
  t.push_back({"linear_weights", "", 0, OptionType::Weights, 0, 0, false, nullptr,
               "the linear selector's weights, one per feature (the executable takes them from --model)",
               [](SolverOptions& o, const OptionValue& v) { o.linear_weights = std::get<std::vector<double>>(v); },
               [](const SolverOptions& o) { return OptionValue(o.linear_weights); }});
  t.push_back(flag_option("o0_when_cardinals", "o0WhenCardinals", &SolverOptions::o0_when_cardinals,
                          "with a model: O0's pick at nodes with two or more cardinal conflicts, the model's elsewhere"));
  t.push_back(count_option("shortlist", "shortlist", &SolverOptions::shortlist, 0, 2147483647.0,
                           "O0's or the model's first of its top N conflicts (non-cardinal ones skipped) whose two "
                           "children both raise the bound g + h (O1's lookahead), else its top pick (0: its top pick)"));
  t.push_back(count_option("pair_node_budget", "pairBudget", &SolverOptions::pair_node_budget, 1, 2147483647.0,
                           "CT expansions per 2-agent WDG sub-search"));
  t.push_back(count_option("threads", "threads", &SolverOptions::threads, 0, 1024,
                           "threads scoring a node's children while recording (0: all cores; the data are the same)"));
  t.push_back(flag_option("reuse_lookahead", "reuseLookahead", &SolverOptions::reuse_lookahead,
                          "lookaheads reuse low-level searches across nodes (the same results, faster)"));
  t.push_back({"memory_limit_mb", "memoryLimit", 0, OptionType::Real, 0, kNoUpperBound, false, nullptr,
               "stop at this resident memory in MB (0: 80% of the smaller of physical memory and the cgroup limit)",
               [](SolverOptions& o, const OptionValue& v) { o.memory_limit_mb = std::get<double>(v); },
               [](const SolverOptions& o) { return OptionValue(o.memory_limit_mb); }});
  return t;
}

std::string number_text(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));  // 2147483647
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void bad_value(const std::string& shown, const std::string& text, const std::string& expected) {
  throw InputError("", 0, shown + ": '" + text + "' is not " + expected);
}

std::string range_text(const OptionSpec& spec) {
  if (spec.type == OptionType::Seed) return "an integer in 0..2^64-1";
  if (spec.type == OptionType::Count)
    return "an integer in " + number_text(spec.lo) + ".." + (spec.hi >= kMaxCount ? "2^53" : number_text(spec.hi));
  return std::string("a finite number ") + (spec.lo_open ? "> " : ">= ") + number_text(spec.lo);
}

}  // namespace

const char* python_type(OptionType type) {
  switch (type) {
    case OptionType::Flag: return "bool";
    case OptionType::Count:
    case OptionType::Seed: return "int";
    case OptionType::Real: return "float";
    case OptionType::Choice: return "str";
    case OptionType::Weights: return "list[float]";
  }
  return "object";
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = make_table();
  return table;
}

const OptionSpec* find_option(const std::string& name) {
  for (const OptionSpec& s : option_table())
    if (s.name == name) return &s;
  return nullptr;
}

const OptionSpec* find_flag(const std::string& flag) {
  for (const OptionSpec& s : option_table())
    if (!s.flag.empty() && (s.flag == flag || (s.short_flag != 0 && flag == std::string(1, s.short_flag)))) return &s;
  return nullptr;
}

SolverOptions default_options() {
  SolverOptions o;
  apply(configuration(kDefaultConfiguration), o);
  return o;
}

void check_option(const OptionSpec& spec, const OptionValue& value, const std::string& shown) {
  switch (spec.type) {
    case OptionType::Count: {
      const double v = static_cast<double>(std::get<std::uint64_t>(value));
      if (v < spec.lo || v > spec.hi) bad_value(shown, option_text(spec, value), range_text(spec));
      break;
    }
    case OptionType::Real: {
      const double v = std::get<double>(value);
      if (!std::isfinite(v) || (spec.lo_open ? !(v > spec.lo) : !(v >= spec.lo)) || v > spec.hi)
        bad_value(shown, option_text(spec, value), range_text(spec));
      break;
    }
    case OptionType::Choice: {
      const std::string& v = std::get<std::string>(value);
      std::string known;
      for (const std::string& c : spec.choices()) {
        if (c == v) return;
        known += (known.empty() ? "" : ", ") + c;
      }
      throw InputError("", 0, shown + ": '" + v + "' is not one of " + known);
    }
    case OptionType::Weights:
      for (std::size_t i = 0; i < std::get<std::vector<double>>(value).size(); ++i)
        if (!std::isfinite(std::get<std::vector<double>>(value)[i]))
          throw InputError("", 0, shown + ": weight " + std::to_string(i + 1) + " is not a finite number");
      break;
    case OptionType::Flag:
    case OptionType::Seed: break;
  }
}

OptionValue parse_option(const OptionSpec& spec, const std::string& text, const std::string& shown) {
  OptionValue value;
  switch (spec.type) {
    case OptionType::Flag:
      if (text != "0" && text != "1" && text != "true" && text != "false") bad_value(shown, text, "0 or 1");
      value = text == "1" || text == "true";
      break;
    case OptionType::Count:
    case OptionType::Seed: {
      // The whole text must be a plain decimal number: strtoull would accept "-1" (as 2^64 - 1) and " 4".
      if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
        bad_value(shown, text, range_text(spec));
      errno = 0;
      const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
      if (errno == ERANGE) bad_value(shown, text, range_text(spec));
      value = static_cast<std::uint64_t>(v);
      break;
    }
    case OptionType::Real: {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(text, &used);
      } catch (const std::exception&) {
        bad_value(shown, text, range_text(spec));
      }
      if (used != text.size() || text.empty() || text[0] == ' ') bad_value(shown, text, range_text(spec));
      value = v;
      break;
    }
    case OptionType::Choice: value = text; break;
    case OptionType::Weights: throw InputError("", 0, shown + " is not given as text (use a model)");
  }
  check_option(spec, value, shown);
  return value;
}

std::string option_text(const OptionSpec& spec, const OptionValue& value) {
  switch (spec.type) {
    case OptionType::Flag: return std::get<bool>(value) ? "true" : "false";
    case OptionType::Count:
    case OptionType::Seed: return std::to_string(std::get<std::uint64_t>(value));
    case OptionType::Real: return number_text(std::get<double>(value));
    case OptionType::Choice: return std::get<std::string>(value);
    case OptionType::Weights: {
      const auto& w = std::get<std::vector<double>>(value);
      return w.empty() ? "[]" : "[" + std::to_string(w.size()) + " weights]";
    }
  }
  return "";
}

SolverOptions make_options(const std::string& name, const std::vector<std::pair<const OptionSpec*, OptionValue>>& given) {
  SolverOptions o = default_options();
  if (!name.empty()) apply(configuration(name), o);
  for (const auto& [spec, value] : given) spec->set(o, value);
  validate_options(o);
  return o;
}

}  // namespace mlcbs
