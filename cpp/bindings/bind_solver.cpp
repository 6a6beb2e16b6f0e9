#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arguments.hpp"
#include "bindings.hpp"
#include "mlcbs/cbs.hpp"
#include "mlcbs/configurations.hpp"
#include "mlcbs/dataset.hpp"
#include "mlcbs/error.hpp"
#include "mlcbs/features.hpp"
#include "mlcbs/memory.hpp"
#include "mlcbs/solution.hpp"

namespace py = pybind11;

namespace mlcbs::python {

namespace {

py::list paths_as_lists(const Grid& grid, const std::vector<Path>& paths) {
  py::list out;
  for (const Path& p : paths) {
    py::list steps;
    for (int v : p) steps.append(py::make_tuple(grid.x(v), grid.y(v)));
    out.append(steps);
  }
  return out;
}

// Paths given as sequences of (x, y); a coordinate outside the map becomes cell -1, which the checker reports.
std::vector<Path> paths_from_xy(const Grid& grid, const std::vector<std::vector<std::pair<int, int>>>& xy) {
  std::vector<Path> paths;
  for (const auto& steps : xy) {
    Path p;
    for (auto [x, y] : steps) p.push_back(grid.in_bounds(x, y) ? grid.id(x, y) : -1);
    paths.push_back(std::move(p));
  }
  return paths;
}

// A solve result with the instance's grid kept alive for coordinate conversion.
struct PyResult {
  SolveResult result;
  std::shared_ptr<const Grid> grid;
  std::string solver;  // solver_name() of the options
};

}  // namespace

void bind_solver(py::module_& m) {
  py::class_<PyResult>(m, "SolveResult")
      .def_property_readonly("status", [](const PyResult& r) { return status_name(r.result.status); })
      .def_property_readonly("solved", [](const PyResult& r) { return r.result.status == Status::Optimal; })
      .def_property_readonly("cost", [](const PyResult& r) {
        return r.result.status == Status::Optimal ? py::object(py::int_(r.result.cost)) : py::object(py::none());
      })
      .def_property_readonly("solver", [](const PyResult& r) { return r.solver; })
      .def_property_readonly("lower_bound", [](const PyResult& r) { return r.result.lower_bound; })
      .def_property_readonly("paths", [](const PyResult& r) { return paths_as_lists(*r.grid, r.result.paths); },
                             "One list of (x, y) per agent, from t = 0 to its arrival (empty when unsolved).")
      .def("path_array", [](const PyResult& r, int agent) {
             if (agent < 0 || agent >= static_cast<int>(r.result.paths.size()))
               throw py::index_error("no path for agent " + std::to_string(agent));
             const Path& p = r.result.paths[agent];
             py::array_t<int> out({static_cast<py::ssize_t>(p.size()), static_cast<py::ssize_t>(2)});
             auto a = out.mutable_unchecked<2>();
             for (std::size_t t = 0; t < p.size(); ++t) a(t, 0) = r.grid->x(p[t]), a(t, 1) = r.grid->y(p[t]);
             return out;
           }, py::arg("agent"), "The path of one agent as an int array of shape (T + 1, 2), columns x, y.")
      .def_property_readonly("stats", [](const PyResult& r) {
        py::dict d;
        for (const auto& [name, value] : r.result.stats.named()) {
          if (value == static_cast<double>(static_cast<long long>(value)) && name.find("_s") == std::string::npos &&
              name != "peak_rss_mb")
            d[py::str(name)] = static_cast<long long>(value);
          else
            d[py::str(name)] = value;
        }
        return d;
      }, "Statistics by name, as in the stats CSV.")
      .def("__repr__", [](const PyResult& r) {
        return std::string("<SolveResult ") + status_name(r.result.status) + " cost=" +
               (r.result.status == Status::Optimal ? std::to_string(r.result.cost) : "None") +
               " lower_bound=" + std::to_string(r.result.lower_bound) + ">";
      });

  m.def("solve",
        [](const Instance* instance, const py::object& time_limit, const py::object& node_limit, const py::object& seed,
           const py::object& selector, const py::object& heuristic, const py::object& bypass,
           const py::object& pair_node_budget, const py::object& memory_limit_mb, const py::object& linear_weights,
           const py::object& o0_when_cardinals, DatasetWriter* recorder, const py::object& reuse_lookahead, const py::object& threads,
           const py::object& target, const py::object& clock, const py::object& corridor,
           const py::object& rectangle, const py::object& shortlist) {
          if (instance == nullptr) throw InputError("", 0, "argument instance must be an Instance, got None");
          SolverOptions options;
          options.time_limit_s = number_arg(time_limit, "time_limit");
          options.node_limit = static_cast<std::uint64_t>(int_arg(node_limit, "node_limit", 0, INT64_MAX));
          options.seed = seed_arg(seed, "seed");
          const std::string selector_name = str_arg(selector, "selector");
          const std::string heuristic_name = str_arg(heuristic, "heuristic");
          options.bypass = bool_arg(bypass, "bypass");
          options.pair_node_budget = static_cast<int>(int_arg(pair_node_budget, "pair_node_budget", 1, INT32_MAX));
          options.memory_limit_mb = number_arg(memory_limit_mb, "memory_limit_mb");
          options.linear_weights = numbers_arg(linear_weights, "linear_weights");
          options.o0_when_cardinals = bool_arg(o0_when_cardinals, "o0_when_cardinals");
          options.reuse_lookahead = bool_arg(reuse_lookahead, "reuse_lookahead");
          options.threads = static_cast<int>(int_arg(threads, "threads", 0, 1024));
          options.target = bool_arg(target, "target");
          if (!parse_budget_clock(str_arg(clock, "clock"), options.clock))
            throw InputError("", 0, "argument clock must be 'wall' or 'cpu', got '" + str_arg(clock, "clock") + "'");
          options.corridor = bool_arg(corridor, "corridor");
          options.rectangle = bool_arg(rectangle, "rectangle");
          options.shortlist = static_cast<std::size_t>(int_arg(shortlist, "shortlist", 0, INT32_MAX));
          set_named_options(options, heuristic_name, selector_name);
          PyResult r{SolveResult{}, instance->grid_ptr(), solver_name(options)};
          {
            py::gil_scoped_release release;  // the long call runs without the GIL
            r.result = solve(*instance, options, recorder);
          }
          // A full recorder (max_nodes) stops the search as its deadline would (RecordingFull); a run that
          // ended before its time limit was stopped by the recorder: a limit on nodes, not on time.
          if (recorder != nullptr && r.result.status == Status::Timeout && recorder->full() &&
              r.result.stats.runtime_s < options.time_limit_s)
            r.result.status = Status::NodeLimit;
          return r;
        },
        py::arg("instance"), py::kw_only(), py::arg("time_limit") = 60.0, py::arg("node_limit") = 0,
        py::arg("seed") = 0, py::arg("selector") = "o0", py::arg("heuristic") = "wdg", py::arg("bypass") = true,
        py::arg("pair_node_budget") = 16, py::arg("memory_limit_mb") = 0.0,
        py::arg("linear_weights") = py::tuple(), py::arg("o0_when_cardinals") = false,
        py::arg("recorder") = nullptr, py::arg("reuse_lookahead") = true, py::arg("threads") = 0,
        py::arg("target") = false, py::arg("clock") = "wall", py::arg("corridor") = false,
        py::arg("rectangle") = false, py::arg("shortlist") = 0,
        "Solve optimally (sum of costs) within the limits; node_limit 0 means none, memory_limit_mb 0 means\n"
        "80% of the smaller of physical memory and the cgroup limit. Defaults are CBSH2-WDG with O0 selection\n"
        "and bypass; plain CBS is heuristic='none', selector='earliest', bypass=False. selector='linear' ranks\n"
        "conflicts by features . linear_weights (one finite weight per name in feature_names(), features\n"
        "normalised per node); o0_when_cardinals=True decides nodes with two or more cardinal conflicts by O0;\n"
        "shortlist=N > 0 takes the first of the model's top N conflicts (non-cardinal ones skipped) whose two\n"
        "children both raise g + h (O1's lookahead), else the model's top pick.\n"
        "With a recorder (DatasetWriter), every conflict selection is written as training data; a recorder with\n"
        "max_nodes stops the solve once full (status 'node_limit').\n"
        "threads: threads scoring a node's children while recording (0: all cores); the data are the same.\n"
        "target=True turns on target reasoning: a conflict with an agent resting at its goal is split by length\n"
        "constraints (its path ends by t / after t) instead of vertex constraints; the solver is named e.g.\n"
        "'CBSH2-WDG+T'.\n"
        "corridor=True turns on corridor reasoning: a conflict of two agents crossing a corridor (a chain of cells\n"
        "with two neighbours) in opposite directions is split by range constraints (one agent kept off its exit\n"
        "until the other can have passed); the solver is named e.g. 'CBSH2-WDG+C' ('CBSH2-WDG+T+C' with both).\n"
        "clock='cpu' counts time_limit in CPU seconds of the process (the same budget however loaded the machine\n"
        "is; stats['runtime_s'] is then CPU time), clock='wall' (default) in elapsed seconds.\n"
        "rectangle=True turns on rectangle reasoning: a vertex conflict of two agents crossing a rectangle of\n"
        "equally short paths is split by barrier constraints found with their MDDs; the solver is named e.g.\n"
        "'CBSH2-WDG+R' ('CBSH2-WDG+T+R' with target=True).\n"
        "reuse_lookahead=False turns off the exact reuse of low-level searches across nodes in lookaheads\n"
        "(the same results, slower: for measuring what it saves). Arguments are\n"
        "checked strictly: a wrong type or value (bypass=2, seed=-1, NaN limits or weights) raises InputError.");

  py::class_<DatasetWriter>(m, "DatasetWriter",
                            "Writes SVMrank training data (labels from the O1 ranking) and a CSV sidecar of the\n"
                            "nodes a solve(..., recorder=...) observes. Never overwrites a file. The files appear\n"
                            "under their names only at close() (or the end of a with-block), complete.\n"
                            "label_rule='paper' (default): label 1 for the top label_fraction, ties together, the best\n"
                            "group always in; 'authors': the top 10% with ties, capped at label_fraction (labels.hpp).\n"
                            "max_nodes > 0: write at most that many nodes, then stop the solve (status 'node_limit').")
      .def(py::init([](const py::object& svmrank, const py::object& sidecar, const py::object& name,
                       const py::object& first_qid, const py::object& label_fraction, const py::object& label_rule,
                       const py::object& max_nodes) {
             return std::make_unique<DatasetWriter>(path_arg(svmrank, "svmrank_path"), path_arg(sidecar, "sidecar_path"),
                                                    str_arg(name, "instance_name"),
                                                    static_cast<int>(int_arg(first_qid, "first_qid", 1, INT32_MAX)),
                                                    number_arg(label_fraction, "label_fraction"),
                                                    parse_label_rule(str_arg(label_rule, "label_rule")),
                                                    static_cast<int>(int_arg(max_nodes, "max_nodes", 0, INT32_MAX)));
           }),
           py::arg("svmrank_path"),
           py::arg("sidecar_path"), py::arg("instance_name"), py::arg("first_qid") = 1,
           py::arg("label_fraction") = 0.2, py::kw_only(), py::arg("label_rule") = "paper", py::arg("max_nodes") = 0)
      .def_property_readonly("next_qid", &DatasetWriter::next_qid)
      .def_property_readonly("nodes_written", &DatasetWriter::nodes_written)
      .def_property_readonly("nodes_skipped", &DatasetWriter::nodes_skipped)
      .def_property_readonly("full", &DatasetWriter::full, "Whether max_nodes nodes have been written.")
      .def_property_readonly("label_rule", [](const DatasetWriter& w) { return std::string(label_rule_name(w.label_rule())); })
      .def_property_readonly("max_nodes", &DatasetWriter::max_nodes)
      .def("close", &DatasetWriter::close, "Publish both files under their final names (OutputError if a write failed).")
      .def("discard", &DatasetWriter::discard, "Remove both files unpublished.")
      .def("__enter__", [](DatasetWriter& w) -> DatasetWriter& { return w; }, py::return_value_policy::reference)
      // A with-block publishes the files when it ends normally and discards them when it ends by an exception.
      .def("__exit__", [](DatasetWriter& w, const py::object& type, const py::object&, const py::object&) {
        if (type.is_none()) w.close();
        else w.discard();
      });

  m.def("o1_labels",
        [](const std::vector<double>& scores, const py::object& fraction, const py::object& rule) {
          const LabelRule r = parse_label_rule(str_arg(rule, "label_rule"));
          const double f = number_arg(fraction, "label_fraction");
          check_label_fraction(f, r);
          return o1_labels(scores, f, r);
        },
        py::arg("scores"), py::arg("label_fraction") = 0.2, py::kw_only(), py::arg("label_rule") = "paper",
        "The labels a DatasetWriter gives a node's O1 scores (higher is better, inf for an infeasible child):\n"
        "the same C++ function, for relabelling a collected data set with another fraction or rule.");
  m.def("default_memory_limit_mb", &default_memory_limit_mb,
        "The memory limit of a solve with memory_limit_mb=0: 80% of the smaller of physical memory and the\n"
        "process's cgroup limit (v1 or v2).");
  m.def("cgroup_memory_limit_mb", [](const py::object& root) { return cgroup_memory_limit_mb(path_arg(root, "root")); },
        py::arg("root") = "", "The tightest cgroup memory limit on this process in MB, None if there is none.");

  m.def("configurations",
        [] {
          py::dict out;
          for (const Configuration& c : configurations())
            out[py::str(c.name)] = py::dict(py::arg("heuristic") = c.heuristic, py::arg("selector") = c.selector,
                                            py::arg("bypass") = c.bypass, py::arg("target") = c.target,
                                            py::arg("corridor") = c.corridor, py::arg("rectangle") = c.rectangle);
          return out;
        },
        "The named solver configurations (mlcbs.solve keyword arguments by name, the paper's first); each name is "
        "the solver name solve() gives those options.");
  m.attr("DEFAULT_CONFIGURATION") = kDefaultConfiguration;
  m.attr("PAPER_BASELINE") = kPaperBaseline;
  m.def("feature_names", [] { return std::vector<std::string>(feature_names().begin(), feature_names().end()); },
        "The conflict features' names; index i is feature i + 1 of the paper.");
  m.attr("FEATURE_SCHEMA_VERSION") = kFeatureSchemaVersion;

  m.def("check_solution",
        [](const Instance& instance, const std::vector<std::vector<std::pair<int, int>>>& paths) {
          return check_solution(instance, paths_from_xy(instance.grid(), paths));
        },
        py::arg("instance"), py::arg("paths"),
        "Independent check of paths given as (x, y) sequences: '' when valid, else the first problem.");
  m.def("sum_of_costs",
        [](const Instance& instance, const std::vector<std::vector<std::pair<int, int>>>& paths) {
          return sum_of_costs(paths_from_xy(instance.grid(), paths));
        },
        py::arg("instance"), py::arg("paths"));
}

}  // namespace mlcbs::python
