#include "mlcbs/svmrank_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string_view>

#include "mlcbs/error.hpp"

namespace mlcbs {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view next_token(std::string_view& rest) {
  size_t b = 0;
  while (b < rest.size() && is_space(rest[b])) ++b;
  size_t e = b;
  while (e < rest.size() && !is_space(rest[e])) ++e;
  const std::string_view token = rest.substr(b, e - b);
  rest.remove_prefix(e);
  return token;
}

template <typename T>
bool parse_whole(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

class LineParser {
 public:
  LineParser(const std::string& path, SvmRankData& data) : path_(path), data_(data) {}

  void parse(std::string_view line, int number) {
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::string_view rest = line;
    const std::string_view label = next_token(rest);
    if (label.empty()) return;
    double y = 0;
    if (!parse_whole(label, y) || !std::isfinite(y)) fail(number, "the label '" + std::string(label) + "' is not a number");
    const std::string_view q = next_token(rest);
    long long qid = 0;
    if (q.substr(0, 4) != "qid:" || !parse_whole(q.substr(4), qid))
      fail(number, "expected qid:<integer> after the label, found '" + std::string(q) + "'");
    const size_t row = data_.label.size();
    data_.label.push_back(y);
    data_.qid.push_back(qid);
    data_.x.resize(data_.x.size() + static_cast<size_t>(data_.n_features), 0.0);
    int last = 0;
    for (std::string_view pair = next_token(rest); !pair.empty(); pair = next_token(rest)) {
      const size_t colon = pair.find(':');
      int index = 0;
      double value = 0;
      if (colon == std::string_view::npos || !parse_whole(pair.substr(0, colon), index) ||
          !parse_whole(pair.substr(colon + 1), value))
        fail(number, "expected <index>:<value>, found '" + std::string(pair) + "'");
      if (index <= last || index > data_.n_features)
        fail(number, "feature index " + std::to_string(index) + (index > data_.n_features
                         ? " is above the " + std::to_string(data_.n_features) + " features"
                         : " is not above the previous one (" + std::to_string(last) + ")"));
      if (!std::isfinite(value)) fail(number, "feature " + std::to_string(index) + " is not finite");
      data_.x[row * static_cast<size_t>(data_.n_features) + static_cast<size_t>(index - 1)] = value;
      last = index;
    }
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const { throw InputError(path_, line, problem); }

  const std::string& path_;
  SvmRankData& data_;
};

}  // namespace

SvmRankData read_svmrank(const std::string& path, int n_features) {
  if (n_features <= 0) throw InputError(path, 0, "the feature count must be positive");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw InputError(path, 0, "cannot open the file");
  SvmRankData data;
  data.n_features = n_features;
  LineParser parser(path, data);
  // Read in blocks; a line is parsed once its newline (or the end of the file) is in the buffer.
  std::string buffer;
  std::vector<char> block(1 << 22);
  int line = 0;
  size_t start = 0;
  for (;;) {
    const size_t n = std::fread(block.data(), 1, block.size(), file.get());
    if (n == 0) {
      if (std::ferror(file.get())) throw InputError(path, 0, "a read failed");
      break;
    }
    buffer.erase(0, start);
    start = 0;
    buffer.append(block.data(), n);
    for (size_t nl = buffer.find('\n', start); nl != std::string::npos; nl = buffer.find('\n', start)) {
      parser.parse(std::string_view(buffer).substr(start, nl - start), ++line);
      start = nl + 1;
    }
  }
  if (start < buffer.size()) parser.parse(std::string_view(buffer).substr(start), ++line);
  return data;
}

}  // namespace mlcbs
