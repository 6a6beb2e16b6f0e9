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

// Runs every case, or those whose name contains argv[1].
int main(int argc, char** argv) {
  int run = 0;
  for (const auto& c : check::registry()) {
    if (argc > 1 && std::strstr(c.name, argv[1]) == nullptr) continue;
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
  return check::failures == 0 ? 0 : 1;
}
