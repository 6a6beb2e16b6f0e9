#pragma once
// A learned model runs under the configuration it was trained for: it ranks conflicts as it learned to in that
// search (its features, reasoning and heuristic). Every front door binds a model to a run through these.
#include <string>
#include <vector>

#include "learning/model_file.hpp"
#include "options/solver_options.hpp"

namespace mlcbs {

// The protocol's suffixes of the shipped models of one map and kind, one per configuration trained under
// (mlcbs.protocol.CONFIGURATIONS): `<map>-ml-s`, `<map>-ml-s-tcr` and `<map>-ml-s-tcrch` are siblings.
inline constexpr const char* kModelSuffixes[] = {"-tcrch", "-tcr", ""};  // "" last: every name ends in it

struct BoundModel {
  ModelFile model;
  std::string configuration;  // the named configuration the run uses
  std::string note;           // for the user: the sibling model taken, or a forced mix (a warning); "" if none
};

// The model `ref` for a run that asks for configuration `asked` ("": none). None asked: the model's own
// configuration. Another asked: the shipped model of the same map and kind trained for it, when there is one
// (`<map>-ml-s` for CBSH2-WDG, `<map>-ml-s-tcr` for CBSH2-WDG+T+C+R); else the model under the asked
// configuration, with a warning.
// `dirs`: the folders of shipped models (read_model_file).
BoundModel bind_model(const std::string& ref, const std::string& asked, const std::vector<std::string>* dirs = nullptr);

// "" when the options' search (heuristic, cluster bound, bypass, reasoning) is the one the model was trained in; else a warning
// naming the options that differ.
std::string configuration_mismatch(const ModelFile& model, const SolverOptions& options);

}  // namespace mlcbs
