// mlcbs: the standalone solver. Exit status: 0 solved or stopped at a limit, 2 bad input, 3 internal error.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "mlcbs/cbs.hpp"
#include "mlcbs/conflict_selector.hpp"
#include "mlcbs/error.hpp"
#include "mlcbs/heuristic.hpp"
#include "mlcbs/instance.hpp"
#include "mlcbs/solution.hpp"
#include "mlcbs/stats_csv.hpp"

namespace {

const char* kUsage =
    "usage: mlcbs -m MAP -a SCEN -k N [-t SECONDS] [-o stats.csv] [--outputPaths paths.txt] [--seed S]\n"
    "             [--heuristic none|cg|dg|wdg] [--selector o0|earliest|random|o1|o2|o1o2] [--bypass 0|1] [--nodeLimit N]\n"
    "  -m, --map          MovingAI .map file\n"
    "  -a, --agents       MovingAI .scen file; the first N rows are the agents\n"
    "  -k, --agentNum     number of agents N (>= 1)\n"
    "  -t, --cutoffTime   wall-clock time limit in seconds (default 60)\n"
    "  -o, --output       append one row of statistics to this CSV (header written when new)\n"
    "  --outputPaths      write the paths, one line per time step: t:(x,y),(x,y),...,\n"
    "  --seed             seed of all tie-breaking (default 0)\n"
    "  --nodeLimit        stop after expanding this many CT nodes (default: no limit)\n"
    "  --heuristic        CT-node heuristic (default wdg)\n"
    "  --selector         conflict selection: o0 = cardinal first (default), earliest, random, or a lookahead\n"
    "                     oracle: o1 = tightest child bound, o2 = fewest child conflicts, o1o2 = o1, ties by o2\n"
    "  --bypass           adopt equally cheap child paths with fewer conflicts (default 1)\n"
    "  --pairBudget       CT expansions per 2-agent WDG sub-search (default 16)\n"
    "  --memoryLimit      stop at this resident memory in MB (default: 80% of physical memory)\n"
    "plain CBS: --heuristic none --selector earliest --bypass 0; ICBS: --heuristic none\n";

struct Arguments {
  std::string map, scen, stats_csv, paths_out;
  int k = 0;
  mlcbs::SolverOptions options;
};

// Parses a whole argument as a number; anything else is an InputError naming the flag.
template <class T>
T parse_number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  try {
    T value;
    if constexpr (std::is_same_v<T, double>) value = std::stod(text, &used);
    else if constexpr (std::is_same_v<T, int>) value = std::stoi(text, &used);
    else value = std::stoull(text, &used);
    if (used == text.size() && !(text[0] == '-' && !std::is_signed_v<T>)) return value;
  } catch (const std::exception&) {
  }
  throw mlcbs::InputError("", 0, "option " + flag + ": '" + text + "' is not a valid number");
}

bool parse_flag(const std::string& flag, const std::string& text) {
  if (text == "0" || text == "1") return text == "1";
  throw mlcbs::InputError("", 0, "option " + flag + ": '" + text + "' must be 0 or 1");
}

Arguments parse(int argc, char** argv) {
  Arguments args;
  bool have_k = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "-h" || flag == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    // Fetched only for a known flag, so an unknown last argument is reported as unknown.
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw mlcbs::InputError("", 0, "option " + flag + " needs a value");
      return argv[++i];
    };
    if (flag == "-m" || flag == "--map") args.map = value();
    else if (flag == "-a" || flag == "--agents") args.scen = value();
    else if (flag == "-k" || flag == "--agentNum") args.k = parse_number<int>(flag, value()), have_k = true;
    else if (flag == "-t" || flag == "--cutoffTime") args.options.time_limit_s = parse_number<double>(flag, value());
    else if (flag == "-o" || flag == "--output") args.stats_csv = value();
    else if (flag == "--outputPaths") args.paths_out = value();
    else if (flag == "--seed") args.options.seed = parse_number<std::uint64_t>(flag, value());
    else if (flag == "--nodeLimit") args.options.node_limit = parse_number<std::uint64_t>(flag, value());
    else if (flag == "--selector") args.options.selector = value();
    else if (flag == "--heuristic") args.options.heuristic = value();
    else if (flag == "--bypass") args.options.bypass = parse_flag(flag, value());
    else if (flag == "--pairBudget") args.options.pair_node_budget = parse_number<int>(flag, value());
    else if (flag == "--memoryLimit") args.options.memory_limit_mb = parse_number<double>(flag, value());
    else throw mlcbs::InputError("", 0, "unknown option " + flag);
  }
  if (args.map.empty()) throw mlcbs::InputError("", 0, "missing -m MAP");
  if (args.scen.empty()) throw mlcbs::InputError("", 0, "missing -a SCEN");
  if (!have_k) throw mlcbs::InputError("", 0, "missing -k N");
  if (!(args.options.time_limit_s > 0)) throw mlcbs::InputError("", 0, "option -t: the time limit must be positive");
  mlcbs::make_selector(args.options.selector);  // rejects unknown names before any work
  mlcbs::parse_heuristic(args.options.heuristic);
  if (args.options.pair_node_budget < 1) throw mlcbs::InputError("", 0, "option --pairBudget must be at least 1");
  for (const std::string* out : {&args.stats_csv, &args.paths_out}) {
    std::error_code ec;
    for (const std::string* in : {&args.map, &args.scen})
      if (!out->empty() && std::filesystem::equivalent(*out, *in, ec))
        throw mlcbs::InputError(*out, 0, "output file is an input file; refusing to overwrite it");
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments args = parse(argc, argv);
    const mlcbs::Instance instance = mlcbs::Instance::load(args.map, args.scen, args.k);
    const mlcbs::SolveResult result = mlcbs::solve(instance, args.options);
    if (result.status == mlcbs::Status::Optimal) {
      const std::string problem = mlcbs::check_solution(instance, result.paths);
      if (!problem.empty() || mlcbs::sum_of_costs(result.paths) != result.cost) {
        std::cerr << "mlcbs: internal error: the solution failed validation: " << problem << '\n';
        return 3;
      }
    }
    const auto& s = result.stats;
    std::cout << mlcbs::status_name(result.status) << " cost="
              << (result.status == mlcbs::Status::Optimal ? std::to_string(result.cost) : "-")
              << " lower_bound=" << result.lower_bound << " root_cost=" << s.root_cost
              << " hl_expanded=" << s.hl_expanded << " hl_generated=" << s.hl_generated
              << " ll_expanded=" << s.ll_expanded << " root_h=" << s.root_h << " runtime_s=" << s.runtime_s
              << " solver=" << mlcbs::solver_name(args.options) << '\n';
    if (!args.stats_csv.empty()) {
      const mlcbs::RunLabel label{args.map, args.scen, args.k, mlcbs::solver_name(args.options), args.options.seed};
      mlcbs::append_csv(args.stats_csv, label, result);
    }
    if (!args.paths_out.empty() && result.status == mlcbs::Status::Optimal) {
      std::ofstream out(args.paths_out);
      if (!out) throw mlcbs::InputError(args.paths_out, 0, "cannot open paths file for writing");
      mlcbs::write_paths(out, instance.grid(), result.paths);
    }
    return 0;
  } catch (const mlcbs::InputError& e) {
    std::cerr << "mlcbs: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mlcbs: internal error: " << e.what() << '\n';
    return 3;
  }
}
