#pragma once
// Which conflict of a CT node to split on. One interface for every strategy; later strategies (MDD-based
// O0, lookahead oracles, a learned ranker) get their inputs through SelectionContext.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mlcbs/conflict.hpp"
#include "mlcbs/rng.hpp"

namespace mlcbs {

struct SelectionContext {
  Rng& rng;  // the search's seeded generator: the only source of randomness in tie-breaking
};

class ConflictSelector {
 public:
  virtual ~ConflictSelector() = default;
  // Index into `conflicts` (never empty) of the conflict to resolve.
  virtual std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) = 0;
  // Whether the conflicts must be classified (cardinal / semi / non) before select() is called.
  virtual bool needs_cardinality() const { return false; }
};

// "o0": cardinal, then semi-cardinal, then non-cardinal; ties to the smallest time step, then uniformly at
// random (oracle O0 of the paper). "earliest": smallest time step, ties at random. "random": uniformly at random.
// Throws InputError for an unknown name, listing the known ones.
std::unique_ptr<ConflictSelector> make_selector(const std::string& name);
const std::vector<std::string>& selector_names();

}  // namespace mlcbs
