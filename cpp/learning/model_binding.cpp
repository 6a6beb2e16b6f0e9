#include "learning/model_binding.hpp"

#include <optional>

#include "core/error.hpp"
#include "options/configurations.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

namespace {

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// The shipped model of the same map and kind as `name` trained for `config`, or none.
std::optional<ModelFile> sibling_for(const std::string& name, const std::string& config,
                                     const std::vector<std::string>* dirs) {
  std::string family = name;
  for (const std::string suffix : kModelSuffixes)
    if (ends_with(name, suffix)) {
      family = name.substr(0, name.size() - suffix.size());
      break;
    }
  for (const std::string suffix : kModelSuffixes) {
    const std::string candidate = family + suffix;
    if (candidate == name) continue;
    try {
      ModelFile found = read_model_file(candidate, dirs);
      if (found.configuration == config) return found;
    } catch (const InputError&) {  // not shipped: no sibling
    }
  }
  return std::nullopt;
}

}  // namespace

BoundModel bind_model(const std::string& ref, const std::string& asked, const std::vector<std::string>* dirs) {
  BoundModel bound{read_model_file(ref, dirs), "", ""};
  if (asked.empty() || asked == bound.model.configuration) {
    bound.configuration = bound.model.configuration;
    return bound;
  }
  configuration(asked);  // an unknown name is an InputError listing the known ones
  bound.configuration = asked;
  if (is_model_name(ref))
    if (std::optional<ModelFile> sibling = sibling_for(ref, asked, dirs)) {
      bound.note = "note: " + ref + " was trained for " + bound.model.configuration + "; using " + sibling->name +
                   ", trained for " + asked;
      bound.model = std::move(*sibling);
      return bound;
    }
  bound.note = "warning: model " + bound.model.name + " was trained for " + bound.model.configuration +
               " and runs under " + asked + " (asked for): it ranks conflicts of a search it has not seen";
  return bound;
}

std::string configuration_mismatch(const ModelFile& model, const SolverOptions& options) {
  SolverOptions trained;
  apply(configuration(model.configuration), trained);
  std::string differ;
  auto compare = [&](const std::string& name, const std::string& then, const std::string& now) {
    if (then != now) differ += (differ.empty() ? "" : ", ") + name + " " + then + " in training, " + now + " here";
  };
  auto on_off = [](bool on) { return std::string(on ? "on" : "off"); };
  compare("heuristic", trained.heuristic->name, options.heuristic->name);
  compare("bypass", on_off(trained.bypass), on_off(options.bypass));
  compare("clusters", on_off(trained.clusters), on_off(options.clusters));
  for (const ReasoningType& type : reasoning_types())
    compare(type.name, on_off(trained.reasoning.has(type.mark)), on_off(options.reasoning.has(type.mark)));
  if (differ.empty()) return "";
  return "warning: model " + model.name + " was trained for " + model.configuration + " (" + differ +
         "): it ranks conflicts of a search it has not seen";
}

}  // namespace mlcbs
