#include "mlcbs/dataset.hpp"

#include <cmath>
#include <filesystem>

#include "mlcbs/error.hpp"
#include "mlcbs/labels.hpp"

namespace mlcbs {

namespace {

std::FILE* create_new(const std::string& path) {
  if (std::filesystem::exists(path)) throw InputError(path, 0, "already exists; refusing to overwrite it");
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw InputError(path, 0, "cannot be created");
  return f;
}

const char* kind_name(ConflictKind k) {
  return k == ConflictKind::Vertex ? "vertex" : k == ConflictKind::Edge ? "edge" : "target";
}

const char* cardinality_name(Cardinality c) {
  switch (c) {
    case Cardinality::Cardinal: return "cardinal";
    case Cardinality::SemiCardinal: return "semi";
    case Cardinality::NonCardinal: return "non";
    case Cardinality::Unknown: break;
  }
  return "unknown";
}

}  // namespace

DatasetWriter::DatasetWriter(const std::string& svmrank_path, const std::string& sidecar_path, std::string instance_name,
                             int first_qid, double label_fraction)
    : instance_(std::move(instance_name)), next_qid_(first_qid), label_fraction_(label_fraction) {
  if (!(label_fraction > 0 && label_fraction <= 1)) throw InputError("", 0, "label fraction must be in (0, 1]");
  if (first_qid < 1) throw InputError("", 0, "the first qid must be at least 1");
  if (instance_.find_first_of(",\"\n") != std::string::npos)
    throw InputError("", 0, "instance name '" + instance_ + "' must not contain commas, quotes or newlines");
  svmrank_ = create_new(svmrank_path);
  try {
    sidecar_ = create_new(sidecar_path);
  } catch (...) {
    std::fclose(svmrank_);
    throw;
  }
  std::fprintf(sidecar_, "qid,instance,node_id,depth,conflict,a1,a2,kind,loc1,loc2,t,cardinality,o1_score,label,chosen\n");
}

DatasetWriter::~DatasetWriter() { close(); }

void DatasetWriter::close() {
  if (svmrank_ != nullptr) std::fclose(svmrank_);
  if (sidecar_ != nullptr) std::fclose(sidecar_);
  svmrank_ = sidecar_ = nullptr;
}

void DatasetWriter::observe(const NodeObservation& o) {
  if (svmrank_ == nullptr) throw InputError("", 0, "the dataset writer of '" + instance_ + "' is closed");
  const std::vector<double>& scores = *o.o1_scores;
  if (!informative(scores)) {
    ++skipped_;
    return;
  }
  const std::vector<int> labels = top_fraction_labels(scores, label_fraction_, /*higher_is_better=*/true);
  const int qid = next_qid_++;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    std::fprintf(svmrank_, "%d qid:%d", labels[i], qid);
    for (Eigen::Index j = 0; j < o.features->cols(); ++j)
      std::fprintf(svmrank_, " %d:%.6g", static_cast<int>(j) + 1, (*o.features)(static_cast<Eigen::Index>(i), j));
    std::fputc('\n', svmrank_);
    const Conflict& c = (*o.conflicts)[i];
    std::fprintf(sidecar_, "%d,%s,%llu,%d,%zu,%d,%d,%s,%d,%d,%d,%s,%s,%d,%d\n", qid, instance_.c_str(),
                 static_cast<unsigned long long>(o.node_id), o.depth, i, c.a1, c.a2, kind_name(c.kind), c.loc1, c.loc2,
                 c.t, cardinality_name(c.cardinality),
                 std::isinf(scores[i]) ? "inf" : std::to_string(static_cast<long long>(scores[i])).c_str(), labels[i],
                 i == o.chosen ? 1 : 0);
  }
  ++written_;
}

}  // namespace mlcbs
