// Limits honoured and outputs never lost: the vertex cover polls the deadline, messages are printable,
// the cgroup memory limit is read, locked appends repair torn lines, bad files are refused.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "check.hpp"
#include "core/constraint_set.hpp"
#include "core/error.hpp"
#include "core/grid.hpp"
#include "core/memory.hpp"
#include "core/output_file.hpp"
#include "heuristics/vertex_cover.hpp"
#include "low_level/mdd.hpp"
#include "options/solver_options.hpp"
#include "search/search.hpp"

using namespace mlcbs;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mlcbs-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace

TEST(the_vertex_cover_stops_at_the_deadline) {
  // A dense random graph of 120 vertices: far more than the budget of search nodes, seconds of work.
  std::vector<WeightedEdge> edges;
  unsigned state = 7;
  for (int a = 0; a < 120; ++a)
    for (int b = a + 1; b < 120; ++b)
      if ((state = state * 1103515245u + 12345u) % 4 == 0) edges.push_back({a, b, 1 + static_cast<int>(state >> 28) % 3});
  const Deadline deadline(0.05);
  const auto start = std::chrono::steady_clock::now();
  bool stopped = false;
  try {
    min_weighted_vertex_cover(edges, 1 << 20, &deadline);
  } catch (const TimeLimitReached&) {
    stopped = true;
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(stopped);
  CHECK(took < 0.5);
}

TEST(messages_escape_control_bytes_and_invalid_utf8_but_keep_utf8) {
  CHECK_EQ(printable("caf\xc3\xa9 ok"), std::string("caf\xc3\xa9 ok"));
  CHECK_EQ(printable("a\x1b[31mred"), std::string("a\\x1b[31mred"));
  CHECK_EQ(printable("bad\xff\xfe"), std::string("bad\\xff\\xfe"));
  CHECK_EQ(printable("csi\xc2\x9b"), std::string("csi\\xc2\\x9b"));  // C1 control, a terminal escape too
  CHECK_EQ(printable(std::string("nul\0x", 5)), std::string("nul\\x00x"));
  const InputError e("m\x07.map", 3, "char '\x01'");
  CHECK_EQ(std::string(e.what()), std::string("m\\x07.map:3: char '\\x01'"));
}

TEST(the_cgroup_memory_limit_is_read_from_v1_and_v2_and_the_smaller_wins) {
  const fs::path root = scratch("cgroup");
  write(root / "proc/self/cgroup", "12:pids:/\n4:memory:/jobs/one\n0::/svc/two\n");
  write(root / "proc/self/mountinfo",
        "30 25 0:26 / /sys/fs/cgroup/memory rw,relatime - cgroup cgroup rw,memory\n"
        "31 25 0:27 / /sys/fs/cgroup/unified rw,relatime - cgroup2 cgroup2 rw\n");
  CHECK(!cgroup_memory_limit_mb(root.string()).has_value());  // no limit files: no limit
  write(root / "sys/fs/cgroup/memory/jobs/one/memory.limit_in_bytes", "9223372036854771712\n");  // v1 "unlimited"
  write(root / "sys/fs/cgroup/memory/jobs/memory.limit_in_bytes", std::to_string(512ll << 20) + "\n");  // a parent's
  CHECK_EQ(cgroup_memory_limit_mb(root.string()).value_or(-1), 512.0);
  write(root / "sys/fs/cgroup/unified/svc/two/memory.max", std::to_string(300ll << 20) + "\n");
  write(root / "sys/fs/cgroup/unified/svc/memory.max", "max\n");
  CHECK_EQ(cgroup_memory_limit_mb(root.string()).value_or(-1), 300.0);
  // Inside a cgroup namespace the mount's root is the process's own cgroup.
  write(root / "proc/self/mountinfo", "31 25 0:27 /svc/two /sys/fs/cgroup rw - cgroup2 cgroup2 rw\n");
  write(root / "sys/fs/cgroup/memory.max", std::to_string(200ll << 20) + "\n");
  CHECK_EQ(cgroup_memory_limit_mb(root.string()).value_or(-1), 200.0);
  CHECK(default_memory_limit_mb() > 0);
  fs::remove_all(root);
}

TEST(locked_appends_write_one_header_and_cut_off_a_torn_last_line) {
  const fs::path dir = scratch("append");
  const std::string csv = (dir / "s.csv").string();
  CHECK_EQ(append_locked(csv, "a,b", "1,2\n"), std::size_t(0));
  CHECK_EQ(append_locked(csv, "a,b", "3,4\n"), std::size_t(0));
  CHECK_EQ(read(csv), std::string("a,b\n1,2\n3,4\n"));
  { std::ofstream(csv, std::ios::app) << "5,"; }  // a write cut short
  CHECK_EQ(append_locked(csv, "a,b", "6,7\n"), std::size_t(2));
  CHECK_EQ(read(csv), std::string("a,b\n1,2\n3,4\n6,7\n"));
  write(csv, "a,");  // even the header was torn
  CHECK_EQ(append_locked(csv, "a,b", "8,9\n"), std::size_t(2));
  CHECK_EQ(read(csv), std::string("a,b\n8,9\n"));
  write(csv, "something else");  // not ours: never cut
  CHECK_THROWS_WITH(append_locked(csv, "a,b", "1,2\n"), InputError, "different header");
  CHECK_EQ(read(csv), std::string("something else"));
  CHECK_THROWS_WITH(append_locked("/dev/full", "a,b", "1,2\n"), OutputError, "/dev/full: write error");
  CHECK_THROWS_WITH(write_file_atomically("/dev/full", "x"), OutputError, "write error");
  fs::remove_all(dir);
}

TEST(outputs_are_checked_before_a_run_and_written_whole) {
  const fs::path dir = scratch("outputs");
  CHECK_THROWS_WITH(check_writable((dir / "missing/x.csv").string()), OutputError, "does not exist");
  CHECK_THROWS_WITH(check_writable(dir.string()), OutputError, "is a directory");
  check_writable((dir / "new.txt").string());
  CHECK(!fs::exists(dir / "new.txt"));  // checking creates nothing
  write_file_atomically((dir / "p.txt").string(), "new content\n");
  CHECK_EQ(read(dir / "p.txt"), std::string("new content\n"));
  CHECK(same_file((dir / "p.txt").string(), (dir / "sub/../p.txt").string()));
  CHECK(same_file((dir / "absent").string(), (dir / "./absent").string()));
  CHECK(!same_file((dir / "p.txt").string(), (dir / "q.txt").string()));
  CHECK_THROWS_WITH(write_new_file((dir / "p.txt").string(), "x"), InputError, "refusing to overwrite");
  CHECK_EQ(read(dir / "p.txt"), std::string("new content\n"));
  std::size_t entries = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++entries;
  CHECK_EQ(entries, std::size_t(1));  // no temporary file left behind
  fs::remove_all(dir);
}

TEST(special_files_and_runaway_lines_are_refused) {
  const fs::path dir = scratch("special");
  const std::string fifo = (dir / "map.fifo").string();
  CHECK(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(Grid::load(fifo), InputError, "is a FIFO, not a regular file");  // at once, not hanging
  CHECK_THROWS_WITH(Grid::load("/dev/zero"), InputError, "is a character device, not a regular file");
  CHECK_THROWS_WITH(Grid::load(std::string("a.map\0b", 7)), InputError, "contains a NUL byte");
  write(dir / "long.map", "type octile\nheight 1\nwidth 1\nmap\n" + std::string(70000, '.') + "\n");
  CHECK_THROWS_WITH(Grid::load((dir / "long.map").string()), InputError, "long.map:5: line is longer than 65536 bytes");
  // The largest map the header allows is refused up front when it cannot fit in memory.
  write(dir / "huge.map", "type octile\nheight 16384\nwidth 16384\nmap\n....\n");
  if (default_memory_limit_mb() < 16384.0 * 16384 * 22 / (1 << 20))
    CHECK_THROWS_WITH(Grid::load((dir / "huge.map").string()), InputError, "MB, more than the memory this process may use");
  else
    CHECK_THROWS_WITH(Grid::load((dir / "huge.map").string()), InputError, "map has 1 rows");
  fs::remove_all(dir);
}

TEST(a_search_that_drops_its_root_leaves_a_borrowed_avoidance_table_empty) {
  // Agent 2 may never rest at its goal, so the root is dropped after agents 0 and 1 are planned into the table lent
  // to the search. A search that kept those pointers cleared the table through them when it ended (a timeout
  // during the root of a WDG pair search did the same): freed memory, which the sanitizer job reports.
  const Grid g = Grid::from_rows({"......", "......"});
  const std::vector<int> h0 = g.distances_from(3), h1 = g.distances_from(9), h2 = g.distances_from(5);
  const ConstraintSetPtr none = ConstraintSet::empty();
  const ConstraintSetPtr goal_closed = none->with({2, ConstraintKind::VertexFrom, 5, -1, 0});
  const SearchProblem problem{&g, {0, 1, 2}, {0, 6, 2}, {3, 9, 5}, {&h0, &h1, &h2}, {none, none, goal_closed}, {}, {}};
  SearchScratch scratch(g, 3);
  MddCache mdds(g, 1 << 16);
  const Deadline deadline(10);
  {
    Search search(problem, SolverOptions{}, deadline, &mdds, nullptr, nullptr, &scratch);
    CHECK(search.run(false).status == Status::NoSolution);
  }
  CHECK_EQ(scratch.avoid.horizon(), 0);
}
