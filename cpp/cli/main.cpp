// mlcbs: the standalone solver. Exit status: 0 solved or stopped at a limit, 2 bad input, 3 internal error,
// 4 a result could not be written (full disk, ...).
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mlcbs/cbs.hpp"
#include "mlcbs/configurations.hpp"
#include "mlcbs/conflict_selector.hpp"
#include "mlcbs/dataset.hpp"
#include "mlcbs/error.hpp"
#include "mlcbs/heuristic.hpp"
#include "mlcbs/deadline.hpp"
#include "mlcbs/instance.hpp"
#include "mlcbs/model_file.hpp"
#include "mlcbs/output_file.hpp"
#include "mlcbs/solution.hpp"
#include "mlcbs/stats_csv.hpp"

namespace {

const char* kUsage =
    "usage: mlcbs -m MAP -a SCEN -k N [-t SECONDS] [-o stats.csv] [--outputPaths paths.txt] [--seed S]\n"
    "             [--config NAME] [--clock wall|cpu] [--heuristic none|cg|dg|wdg]\n"
    "             [--selector o0|earliest|random|o1|o2|o1o2]\n"
    "             [--bypass 0|1] [--target 0|1] [--corridor 0|1] [--rectangle 0|1] [--nodeLimit N]\n"
    "             [--model NAME|FILE.json [--o0WhenCardinals 0|1] [--shortlist N]]\n"
    "             [--collect PREFIX [--labelFraction F]]\n"
    "  -m, --map          MovingAI .map file\n"
    "  -a, --agents       MovingAI .scen file; the first N rows are the agents\n"
    "  -k, --agentNum     number of agents N (>= 1)\n"
    "  -t, --cutoffTime   time limit in seconds (default 60), on --clock\n"
    "  --config           a named configuration, applied first; the options below override it. Default\n"
    "                     CBSH2-WDG+T+C+R (target, corridor and rectangle reasoning: the strongest); the\n"
    "                     paper's baseline is CBSH2-WDG (none of them). Also CBS, ICBS, CBSH-CG, CBSH-DG and\n"
    "                     CBSH2-WDG with any of +T, +C, +R (in that order)\n"
    "  --clock            what the limit counts: wall = elapsed seconds (default), cpu = the process's CPU\n"
    "                     seconds, the same budget however loaded the machine is (runtime_s is then CPU time)\n"
    "  -o, --output       append one row of statistics to this CSV (header written when new)\n"
    "  --outputPaths      write the paths, one line per time step: t:(x,y),(x,y),...,\n"
    "  --seed             seed of all tie-breaking (default 0)\n"
    "  --nodeLimit        stop after expanding this many CT nodes (default: no limit)\n"
    "  --heuristic        CT-node heuristic (default wdg)\n"
    "  --selector         conflict selection: o0 = cardinal first (default), earliest, random, or a lookahead\n"
    "                     oracle: o1 = tightest child bound, o2 = fewest child conflicts, o1o2 = o1, ties by o2\n"
    "  --model            select conflicts by a learned linear ranker: a shipped model's NAME (<map>-ml-s,\n"
    "                     <map>-ml-o) or a model FILE (a path with a '/' or ending in .json); replaces\n"
    "                     --selector. Shipped models are looked up in $MLCBS_MODELS_DIR if set, else in\n"
    "                     <executable's folder>/../share/mlcbs/models (where pip install puts them)\n"
    "  --o0WhenCardinals  with --model: O0's pick at nodes with two or more cardinal conflicts, the model's\n"
    "                     elsewhere (default 0; +o0cardinals in the solver name)\n"
    "  --shortlist        with --model: the first of the model's top N conflicts (non-cardinal ones skipped)\n"
    "                     whose two children both raise the bound g + h (O1's lookahead), else its top pick\n"
    "                     (default 0: the model's top pick; +shortlistN in the solver name)\n"
    "  --collect          record every CT node of the run as training data: PREFIX.svmrank (SVMrank, the\n"
    "                     O1 labels) and PREFIX.csv (sidecar); the search follows --selector or --model.\n"
    "                     Existing files are refused\n"
    "  --threads          threads scoring a node's children with --collect (default 0: all cores; the\n"
    "                     recorded data are the same for every number)\n"
    "  --labelFraction    with --collect: conflicts in this top fraction of the O1 ranking get label 1\n"
    "                     (default 0.2)\n"
    "  --bypass           adopt equally cheap child paths with fewer conflicts (default 1)\n"
    "  --target           target reasoning: split a conflict with an agent resting at its goal by length\n"
    "                     constraints (default 1; off, the solver is named without +T)\n"
    "  --corridor         corridor reasoning: split a conflict of two agents crossing a corridor (a chain of\n"
    "                     cells with two neighbours) in opposite directions by range constraints, one agent\n"
    "                     kept off its exit until the other can have passed (default 1; +C in the name)\n"
    "  --rectangle        rectangle reasoning: split a vertex conflict of two agents crossing a rectangle of\n"
    "                     equally short paths by barrier constraints, found with the agents' MDDs (default 1;\n"
    "                     +R in the name)\n"
    "  --pairBudget       CT expansions per 2-agent WDG sub-search (default 16)\n"
    "  --memoryLimit      stop at this resident memory in MB (default: 80% of the smaller of physical memory\n"
    "                     and the container's cgroup limit)\n"
    "the paper's baseline: --config CBSH2-WDG; plain CBS: --config CBS; ICBS: --config ICBS\n";

struct Arguments {
  std::string map, scen, stats_csv, paths_out;
  int k = 0;
  mlcbs::SolverOptions options;
  std::string model_name;      // with --model: the shipped name or the file's stem
  std::string collect_prefix;  // with --collect
  double label_fraction = 0.2;
  std::string svmrank_out() const { return collect_prefix + ".svmrank"; }
  std::string sidecar_out() const { return collect_prefix + ".csv"; }
  // solver_name() of the options, with the model named last: CBSH2-WDG+ML:<model> instead of CBSH2-WDG+linear
  // (CBSH2-WDG+ML+o0cardinals:<model> with --o0WhenCardinals 1).
  std::string solver() const {
    std::string name = mlcbs::solver_name(options);
    if (model_name.empty()) return name;
    const std::size_t at = name.find("+linear");
    if (at != std::string::npos) name.replace(at, 7, "+ML");
    return name + ":" + model_name;
  }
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

// Outputs are checked before the solve, so that a long run is never thrown away for an unwritable file.
void check_outputs(const Arguments& args) {
  const std::string svmrank = args.collect_prefix.empty() ? "" : args.svmrank_out();
  const std::string sidecar = args.collect_prefix.empty() ? "" : args.sidecar_out();
  const std::vector<const std::string*> outputs{&args.stats_csv, &args.paths_out, &svmrank, &sidecar};
  for (const std::string* out : outputs) {
    if (out->empty()) continue;
    for (const std::string* in : {&args.map, &args.scen})
      if (mlcbs::same_file(*out, *in)) throw mlcbs::InputError(*out, 0, "output file is an input file; refusing to overwrite it");
  }
  if (!args.stats_csv.empty() && !args.paths_out.empty() && mlcbs::same_file(args.stats_csv, args.paths_out))
    throw mlcbs::InputError(args.paths_out, 0, "-o and --outputPaths name the same file");
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (!outputs[i]->empty() && !outputs[j]->empty() && mlcbs::same_file(*outputs[i], *outputs[j]))
        throw mlcbs::InputError(*outputs[j], 0, "two outputs (-o, --outputPaths, --collect) name the same file");
  for (const std::string* out : {&svmrank, &sidecar}) {  // the dataset writer refuses them too, but only after loading
    if (out->empty()) continue;
    struct stat info {};
    if (::lstat(out->c_str(), &info) == 0) throw mlcbs::InputError(*out, 0, "already exists; refusing to overwrite it");
    mlcbs::check_writable(*out);
  }
  if (!args.stats_csv.empty()) mlcbs::check_csv_appendable(args.stats_csv);
  if (!args.paths_out.empty()) mlcbs::check_writable(args.paths_out);
}

Arguments parse(int argc, char** argv) {
  Arguments args;
  bool have_k = false, have_selector = false, have_label_fraction = false;
  std::string model_ref;
  // --config applies first wherever it stands, so that the single options given beside it override it.
  std::string config = mlcbs::kDefaultConfiguration;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--config") config = argv[i + 1];
  const mlcbs::Configuration& named = mlcbs::configuration(config);
  mlcbs::apply(named, args.options);
  std::string heuristic = named.heuristic, selector = named.selector;  // by name until the options are validated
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
    else if (flag == "--clock") {
      if (!mlcbs::parse_budget_clock(value(), args.options.clock))
        throw mlcbs::InputError("", 0, "option --clock: must be wall or cpu, got '" + std::string(argv[i]) + "'");
    } else if (flag == "-o" || flag == "--output") args.stats_csv = value();
    else if (flag == "--outputPaths") args.paths_out = value();
    else if (flag == "--seed") args.options.seed = parse_number<std::uint64_t>(flag, value());
    else if (flag == "--nodeLimit") args.options.node_limit = parse_number<std::uint64_t>(flag, value());
    else if (flag == "--selector") selector = value(), have_selector = true;
    else if (flag == "--model") model_ref = value();
    else if (flag == "--o0WhenCardinals") args.options.o0_when_cardinals = parse_flag(flag, value());
    else if (flag == "--shortlist") args.options.shortlist = parse_number<std::size_t>(flag, value());
    else if (flag == "--config") value();  // applied above
    else if (flag == "--collect") args.collect_prefix = value();
    else if (flag == "--labelFraction")
      args.label_fraction = parse_number<double>(flag, value()), have_label_fraction = true;
    else if (flag == "--heuristic") heuristic = value();
    else if (flag == "--bypass") args.options.bypass = parse_flag(flag, value());
    else if (flag == "--target") args.options.target = parse_flag(flag, value());
    else if (flag == "--corridor") args.options.corridor = parse_flag(flag, value());
    else if (flag == "--rectangle") args.options.rectangle = parse_flag(flag, value());
    else if (flag == "--pairBudget") args.options.pair_node_budget = parse_number<int>(flag, value());
    else if (flag == "--memoryLimit") args.options.memory_limit_mb = parse_number<double>(flag, value());
    else if (flag == "--threads") args.options.threads = parse_number<int>(flag, value());
    else throw mlcbs::InputError("", 0, "unknown option " + flag);
  }
  if (args.map.empty()) throw mlcbs::InputError("", 0, "missing -m MAP");
  if (args.scen.empty()) throw mlcbs::InputError("", 0, "missing -a SCEN");
  if (!have_k) throw mlcbs::InputError("", 0, "missing -k N");
  if (!(args.options.time_limit_s > 0)) throw mlcbs::InputError("", 0, "option -t: the time limit must be positive");
  const double memory = args.options.memory_limit_mb;
  if (!(memory >= 0) || std::isinf(memory))
    throw mlcbs::InputError("", 0, "option --memoryLimit: must be a finite number of MB >= 0 (0: the default)");
  if (!model_ref.empty()) {
    if (have_selector && selector != "linear")
      throw mlcbs::InputError("", 0, "--model selects by the model: it cannot be combined with --selector " + selector);
    mlcbs::ModelFile model = mlcbs::read_model_file(model_ref);
    selector = "linear";
    args.options.linear_weights = std::move(model.weights);
    args.model_name = model.name;
  }
  if (have_label_fraction && args.collect_prefix.empty())
    throw mlcbs::InputError("", 0, "option --labelFraction needs --collect PREFIX");
  if (!(args.label_fraction > 0 && args.label_fraction <= 1))
    throw mlcbs::InputError("", 0, "option --labelFraction: must be in (0, 1]");
  if (args.collect_prefix.find('\0') != std::string::npos || (!args.collect_prefix.empty() && args.collect_prefix.back() == '/'))
    throw mlcbs::InputError(args.collect_prefix, 0, "--collect needs a file prefix, not a folder");
  mlcbs::set_named_options(args.options, heuristic, selector);  // before any work: bad names or weights
  check_outputs(args);
  return args;
}

std::string paths_text(const mlcbs::Grid& grid, const std::vector<mlcbs::Path>& paths) {
  std::ostringstream out;
  mlcbs::write_paths(out, grid, paths);
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  const auto started = mlcbs::Deadline::Clock::now();
  try {
    const Arguments args = parse(argc, argv);
    // The limit covers the whole process: parsing, reading, solving, writing and the exit (no CT is freed).
    const mlcbs::Deadline deadline = mlcbs::Deadline::for_process(args.options.time_limit_s, args.options.clock, started);
    mlcbs::SolveResult result;
    std::optional<mlcbs::Instance> instance;
    try {
      instance.emplace(mlcbs::Instance::load(args.map, args.scen, args.k, &deadline));
    } catch (const mlcbs::TimeLimitReached&) {
      result.status = mlcbs::Status::Timeout;
      result.stats.runtime_s = deadline.elapsed();
    }
    if (instance) {
      std::optional<mlcbs::DatasetWriter> recorder;
      if (!args.collect_prefix.empty()) {  // created only now: a bad input leaves no empty dataset behind
        std::string scen_stem = args.scen.substr(args.scen.rfind('/') + 1);
        if (const std::size_t dot = scen_stem.rfind('.'); dot != std::string::npos && dot > 0) scen_stem.resize(dot);
        std::string name = scen_stem + "-k" + std::to_string(args.k);
        for (char& c : name)
          if (c == ',' || c == '"' || c == '\n' || c == '\r') c = '_';
        recorder.emplace(args.svmrank_out(), args.sidecar_out(), name, 1, args.label_fraction);
      }
      result = mlcbs::solve(*instance, args.options, recorder ? &*recorder : nullptr, deadline,
                            mlcbs::Teardown::LeaveToExit);
      if (recorder) recorder->close();  // OutputError (exit 4) if anything written was lost
    }
    if (result.status == mlcbs::Status::Optimal) {
      const std::string problem = mlcbs::check_solution(*instance, result.paths);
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
              << " solver=" << args.solver() << std::endl;
    if (!args.paths_out.empty()) {
      if (result.status == mlcbs::Status::Optimal) {
        mlcbs::write_file_atomically(args.paths_out, paths_text(instance->grid(), result.paths));
      } else {  // an older file there describes another run: it must not pass for this one's paths
        mlcbs::remove_output(args.paths_out);
      }
    }
    if (!args.stats_csv.empty()) {
      const mlcbs::RunLabel label{args.map, args.scen, args.k, args.solver(), args.options.seed};
      if (const std::size_t torn = mlcbs::append_csv(args.stats_csv, label, result))
        std::cerr << "mlcbs: warning: " << mlcbs::printable(args.stats_csv) << ": cut off a torn last line (" << torn
                  << " bytes, from an interrupted write)\n";
    }
    if (!std::cout.flush()) throw mlcbs::OutputError("<stdout>", "write error");
    return 0;
  } catch (const mlcbs::OutputError& e) {
    std::cerr << "mlcbs: error: " << e.what() << '\n';
    return 4;
  } catch (const mlcbs::InputError& e) {
    std::cerr << "mlcbs: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mlcbs: internal error: " << mlcbs::printable(e.what()) << '\n';
    return 3;
  }
}
