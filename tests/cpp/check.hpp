#pragma once
// A minimal test harness: TEST(name) registers a case, CHECK/CHECK_EQ record failures and go on.
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace check {

struct Case {
  const char* name;
  const char* file;  // the test file, as __FILE__ gives it
  std::function<void()> body;
};
std::vector<Case>& registry();
void fail(const char* file, int line, const std::string& what);

struct Register {
  Register(const char* name, const char* file, std::function<void()> body) {
    registry().push_back({name, file, std::move(body)});
  }
};

}  // namespace check

#define CHECK_CONCAT2(a, b) a##b
#define CHECK_CONCAT(a, b) CHECK_CONCAT2(a, b)
#define TEST(name)                                                               \
  static void name();                                                            \
  static check::Register CHECK_CONCAT(register_, name)(#name, __FILE__, name);   \
  static void name()
#define CHECK(cond) \
  do { if (!(cond)) check::fail(__FILE__, __LINE__, "CHECK(" #cond ")"); } while (0)
#define CHECK_EQ(a, b)                                                                        \
  do {                                                                                        \
    const auto& va_ = (a); const auto& vb_ = (b);                                             \
    if (!(va_ == vb_)) {                                                                      \
      std::ostringstream os_; os_ << "CHECK_EQ(" #a ", " #b "): " << va_ << " != " << vb_;    \
      check::fail(__FILE__, __LINE__, os_.str());                                             \
    }                                                                                         \
  } while (0)
// Runs `stmt`, expecting an exception of `type` whose what() contains `text`.
#define CHECK_THROWS_WITH(stmt, type, text)                                                          \
  do {                                                                                               \
    bool thrown_ = false;                                                                            \
    try { stmt; } catch (const type& e_) {                                                           \
      thrown_ = true;                                                                                \
      if (std::string(e_.what()).find(text) == std::string::npos)                                    \
        check::fail(__FILE__, __LINE__, std::string("message '") + e_.what() + "' lacks '" + text + "'"); \
    }                                                                                                \
    if (!thrown_) check::fail(__FILE__, __LINE__, "expected " #type " from " #stmt);                 \
  } while (0)
