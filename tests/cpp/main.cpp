#include <cstring>

#include "check.hpp"

namespace check {

std::vector<Case>& registry() {
  static std::vector<Case> cases;
  return cases;
}

static int failures = 0;
void fail(const char* file, int line, const std::string& what) {
  ++failures;
  std::cerr << file << ":" << line << ": " << what << '\n';
}

}  // namespace check

// The file's name without its folders: the test file a case is in.
static const char* base_name(const char* path) {
  const char* slash = std::strrchr(path, '/');
  return slash != nullptr ? slash + 1 : path;
}

// Runs every case, or those whose name contains argv[1]; `--exact NAME` runs that case alone; `--list` prints
// every case as `file::name` (tests/test_cpp_suite.py makes each a pytest item).
int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    for (const auto& c : check::registry()) std::cout << base_name(c.file) << "::" << c.name << '\n';
    return 0;
  }
  const bool exact = argc == 3 && std::strcmp(argv[1], "--exact") == 0;
  const char* wanted = exact ? argv[2] : argc > 1 ? argv[1] : nullptr;
  int run = 0;
  for (const auto& c : check::registry()) {
    if (wanted != nullptr && (exact ? std::strcmp(c.name, wanted) != 0 : std::strstr(c.name, wanted) == nullptr)) continue;
    const int before = check::failures;
    try {
      c.body();
    } catch (const std::exception& e) {
      check::fail(c.name, 0, std::string("unexpected exception: ") + e.what());
    }
    ++run;
    std::cout << (check::failures == before ? "ok   " : "FAIL ") << c.name << '\n';
  }
  std::cout << run << " cases, " << check::failures << " failures\n";
  return check::failures == 0 && run > 0 ? 0 : 1;
}
