#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "arguments.hpp"
#include "bindings.hpp"
#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/solution.hpp"
#include "learning/dataset.hpp"
#include "learning/features.hpp"
#include "learning/model_binding.hpp"
#include "learning/model_file.hpp"
#include "options/configurations.hpp"
#include "options/option_table.hpp"
#include "solver/solve.hpp"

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

// A keyword argument of solve() as its option's value: checked strictly by the option's type (bypass=2, seed=-1,
// a NaN limit are InputErrors naming the argument), then by its range and choices.
OptionValue option_arg(const OptionSpec& spec, const py::handle& value) {
  const char* name = spec.name.c_str();
  OptionValue v;
  switch (spec.type) {
    case OptionType::Flag: v = bool_arg(value, name); break;
    case OptionType::Count:
      v = static_cast<std::uint64_t>(int_arg(value, name, static_cast<long long>(spec.lo), static_cast<long long>(spec.hi)));
      break;
    case OptionType::Seed: v = seed_arg(value, name); break;
    case OptionType::Real: v = number_arg(value, name); break;
    case OptionType::Choice: v = str_arg(value, name); break;
    case OptionType::Weights: v = numbers_arg(value, name); break;
  }
  check_option(spec, v, "argument " + spec.name);
  return v;
}

// solve()'s keyword arguments as options, each checked strictly (option_arg); an unknown keyword lists the options.
std::vector<std::pair<const OptionSpec*, OptionValue>> options_given(const py::kwargs& kwargs) {
  std::vector<std::pair<const OptionSpec*, OptionValue>> given;
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    const OptionSpec* spec = find_option(name);
    if (spec == nullptr) {
      std::string known;
      for (const OptionSpec& o : option_table()) known += (known.empty() ? "" : ", ") + o.name;
      throw InputError("", 0, "unknown argument " + name + " (the options: " + known + ")");
    }
    given.emplace_back(spec, option_arg(*spec, value));
  }
  return given;
}

// A note or warning for the user, as a Python UserWarning.
void warn(const std::string& message) {
  py::module_::import("warnings").attr("warn")(message.substr(message.find(": ") + 2), py::module_::import("builtins").attr("UserWarning"), 2);
}

// solve()'s docstring, from the option table: every keyword with its type, default and help.
std::string solve_docstring() {
  const SolverOptions defaults = default_options();
  std::string doc =
      "Solve optimally (sum of costs) within the limits. The defaults are " + std::string(kDefaultConfiguration) +
      ", the strongest configuration, as for the executable; config names another (configurations(), applied "
      "first, the keywords override it): config='" + kPaperBaseline + "' is the paper's baseline. model (a shipped name or a model file) selects "
      "conflicts by that learned ranker, under the configuration it was trained for unless config asks for another "
      "(then the map's model trained for that one, or a warning). With a recorder "
      "(DatasetWriter), every conflict selection is written as training data; a recorder with max_nodes stops the "
      "solve once full (status 'node_limit'). Arguments are checked strictly: a wrong type or value raises "
      "InputError.\n\nKeyword arguments (the executable's flag in brackets):\n";
  for (const OptionSpec& s : option_table())
    doc += "  " + s.name + ": " + python_type(s.type) + " = " + option_text(s, s.get(defaults)) + "  " + s.help +
           (s.flag.empty() ? "" : " [--" + s.flag + "]") + "\n";
  return doc;
}

}  // namespace

void bind_solver(py::module_& m) {
  py::class_<PyResult>(m, "SolveResult", "What solve() returns: the status, the solution and the statistics.")
      .def_property_readonly("status", [](const PyResult& r) { return status_name(r.result.status); },
                             "optimal, timeout, node_limit, memory_limit or no_solution.")
      .def_property_readonly("solved", [](const PyResult& r) { return r.result.status == Status::Optimal; },
                             "Whether an optimal solution was found.")
      .def_property_readonly("cost", [](const PyResult& r) {
        return r.result.status == Status::Optimal ? std::optional<int>(r.result.cost) : std::nullopt;
      }, "The optimal sum of costs, None when unsolved.")
      .def_property_readonly("solver", [](const PyResult& r) { return r.solver; },
                             "The configuration's name (as the stats CSV's solver column).")
      .def_property_readonly("lower_bound", [](const PyResult& r) { return r.result.lower_bound; },
                             "A proven lower bound on the optimal sum of costs (the cost when solved).")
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

  // Before solve(), whose signature names it.
  py::class_<DatasetWriter>(m, "DatasetWriter",
                            "Writes SVMrank training data (labels from the O1 ranking) and a CSV sidecar of the\n"
                            "nodes a solve(..., recorder=...) observes. Never overwrites a file. The files appear\n"
                            "under their names only at close() (or the end of a with-block), complete.\n"
                            "label_rule='paper' (default): label 1 for the top label_fraction, ties together, the best\n"
                            "group always in; 'authors': the top 10% with ties, capped at label_fraction (labels.hpp).\n"
                            "max_nodes > 0: write at most that many nodes, then stop the solve (status 'node_limit').")
      .def(py::init([](const PathArg& svmrank, const PathArg& sidecar, const StrArg& name, const IntArg& first_qid,
                       const FloatArg& label_fraction, const StrArg& label_rule, const IntArg& max_nodes) {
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
      .def_property_readonly("next_qid", &DatasetWriter::next_qid, "The SVMrank qid the next node gets.")
      .def_property_readonly("nodes_written", &DatasetWriter::nodes_written, "Nodes written so far.")
      .def_property_readonly("nodes_skipped", &DatasetWriter::nodes_skipped,
                             "Nodes observed but not written (one conflict, or no pair to rank).")
      .def_property_readonly("full", &DatasetWriter::full, "Whether max_nodes nodes have been written.")
      .def_property_readonly("label_rule", [](const DatasetWriter& w) { return std::string(label_rule_name(w.label_rule())); },
                             "'paper' or 'authors'.")
      .def_property_readonly("max_nodes", &DatasetWriter::max_nodes, "The cap on nodes written (0: none).")
      .def("close", &DatasetWriter::close, "Publish both files under their final names (OutputError if a write failed).")
      .def("discard", &DatasetWriter::discard, "Remove both files unpublished.")
      .def("__enter__", [](DatasetWriter& w) -> DatasetWriter& { return w; }, py::return_value_policy::reference)
      // A with-block publishes the files when it ends normally and discards them when it ends by an exception.
      .def("__exit__", [](DatasetWriter& w, const py::object& type, const py::object&, const py::object&) {
        if (type.is_none()) w.close();
        else w.discard();
      });

  m.def("solve",
        [](const Instance* instance, const OptStrArg& config, const OptPathArg& model, const OptPathArg& models_dir,
           std::optional<DatasetWriter*> recorder_arg, const py::kwargs& kwargs) {
          DatasetWriter* recorder = recorder_arg.value_or(nullptr);
          if (instance == nullptr) throw InputError("", 0, "argument instance must be an Instance, got None");
          std::string configuration = config.is_none() ? "" : str_arg(config, "config");
          std::vector<std::pair<const OptionSpec*, OptionValue>> given = options_given(kwargs);
          // A model runs under the configuration it was trained for (model_binding.hpp), as at the other doors.
          std::optional<BoundModel> bound;
          if (!model.is_none()) {
            if (kwargs.contains("linear_weights")) throw InputError("", 0, "give a model or linear_weights, not both");
            const std::vector<std::string> dirs{models_dir.is_none() ? "" : path_arg(models_dir, "models_dir")};
            bound = bind_model(path_arg(model, "model"), configuration, models_dir.is_none() ? nullptr : &dirs);
            if (!bound->note.empty()) warn(bound->note);
            configuration = bound->configuration;
            given.emplace_back(find_option("selector"), std::string("linear"));
            given.emplace_back(find_option("linear_weights"), bound->model.weights);
          }
          const SolverOptions options = make_options(configuration, given);
          if (bound && bound->note.rfind("warning", 0) != 0)
            if (const std::string mismatch = configuration_mismatch(bound->model, options); !mismatch.empty()) warn(mismatch);
          PyResult r{SolveResult{}, instance->grid_ptr(), solver_name(options) + (bound ? ":" + bound->model.name : "")};
          {
            py::gil_scoped_release release;  // the long call runs without the GIL
            r.result = solve(*instance, options, recorder);
          }
          return r;
        },
        py::arg("instance"), py::kw_only(), py::arg("config") = py::none(), py::arg("model") = py::none(),
        py::arg("models_dir") = py::none(), py::arg("recorder") = py::none(),
        solve_docstring().c_str());

  m.def("solver_name",
        [](const OptStrArg& config, const py::kwargs& kwargs) {
          return solver_name(make_options(config.is_none() ? "" : str_arg(config, "config"), options_given(kwargs)));
        },
        py::kw_only(), py::arg("config") = py::none(),
        "The name the engine gives a configuration and solve() keywords (as SolveResult.solver, without the model's "
        "name): CBSH2-WDG+T+C+R, CBSH2-WDG+ML+o0cardinals, ...");

  m.def("o1_labels",
        [](const std::vector<double>& scores, const FloatArg& fraction, const StrArg& rule) {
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
  m.def("cgroup_memory_limit_mb", [](const PathArg& root) { return cgroup_memory_limit_mb(path_arg(root, "root")); },
        py::arg("root") = "", "The tightest cgroup memory limit on this process in MB, None if there is none.");

  m.def("configurations",
        [] {
          py::dict out;
          for (const Configuration& c : configurations()) {
            py::dict options(py::arg("heuristic") = c.heuristic, py::arg("selector") = c.selector,
                             py::arg("bypass") = c.bypass);
            for (const ReasoningType& r : reasoning_types()) options[py::str(r.name)] = c.reasoning.has(r.mark);
            options["clusters"] = c.clusters;
            options["safe_intervals"] = c.safe_intervals;
            options["portfolio"] = c.portfolio;
            out[py::str(c.name)] = options;
          }
          return out;
        },
        "The named solver configurations (mlcbs.solve keyword arguments by name, the paper's first); each name is "
        "the solver name solve() gives those options.");
  m.def("bind_model",
        [](const PathArg& model, const OptStrArg& config, const OptPathArg& models_dir) {
          const std::vector<std::string> dirs{models_dir.is_none() ? "" : path_arg(models_dir, "models_dir")};
          const BoundModel bound = bind_model(path_arg(model, "model"), config.is_none() ? "" : str_arg(config, "config"),
                                              models_dir.is_none() ? nullptr : &dirs);
          return py::dict(py::arg("name") = bound.model.name, py::arg("path") = path_str(bound.model.path),
                          py::arg("trained_for") = bound.model.configuration,
                          py::arg("configuration") = bound.configuration, py::arg("note") = bound.note);
        },
        py::arg("model"), py::kw_only(), py::arg("config") = py::none(), py::arg("models_dir") = py::none(),
        "The model a run of configuration `config` (None: none asked) uses and the configuration it runs under "
        "(model_binding.hpp): its own; another asked, the map's model trained for that one, else a note warning of "
        "the mix. A dict: name, path, trained_for, configuration, note.");
  m.def("model_configuration",
        [](const std::string& text, const PathArg& path) { return parse_model(text, path_arg(path, "path")).configuration; },
        py::arg("text"), py::arg("path"),
        "The configuration a model file's text was trained for (ModelFile::configuration); InputError naming `path`.");
  m.def("option_table",
        [] {
          const SolverOptions defaults = default_options();
          py::list out;
          for (const OptionSpec& s : option_table()) {
            py::dict d(py::arg("name") = s.name, py::arg("flag") = s.flag.empty() ? py::object(py::none()) : py::str("--" + s.flag),
                       py::arg("type") = python_type(s.type), py::arg("help") = s.help);
            const OptionValue v = s.get(defaults);
            d["default"] = std::visit([](const auto& x) { return py::cast(x); }, v);
            if (s.type == OptionType::Count || s.type == OptionType::Real) {
              d["min"] = s.lo;
              d["max"] = s.hi;
            }
            if (s.type == OptionType::Choice) d["choices"] = s.choices();
            out.append(d);
          }
          return out;
        },
        "The solver's options, one dict each (name, flag, type, default, help; min and max, or choices): the table "
        "solve()'s keywords, the executable's flags and Hydra's solver schema are made from.");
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
