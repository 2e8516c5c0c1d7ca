// io::Output (io/output.hpp): atomic replacement through an O_EXCL temporary, device nodes in
// place, refused targets, write errors, and temporaries removed by SIGTERM (io/cleanup.hpp).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/sweep.hpp"
#include "io/cleanup.hpp"
#include "io/error.hpp"
#include "io/output.hpp"

using namespace luding;
namespace fs = std::filesystem;

namespace {
struct ScratchDir {  // a fresh directory per test, removed afterwards
  fs::path path;
  ScratchDir() {
    std::string p = (fs::temp_directory_path() / "ludingcal-test-output-XXXXXX").string();
    REQUIRE(::mkdtemp(p.data()));
    path = p;
  }
  ~ScratchDir() { fs::remove_all(path); }
  std::size_t entries() const { return std::size_t(std::distance(fs::directory_iterator(path), {})); }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}
void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
}  // namespace

TEST_CASE("commit replaces the target; without commit the target and the directory are untouched", "[output]") {
  ScratchDir d;
  const fs::path target = d.path / "out.json";
  write(target, "old");
  {
    io::Output out(target.string());
    out.write("new");
    CHECK(d.entries() <= 2);  // the target, and a hidden temporary unless it is anonymous (O_TMPFILE)
  }
  CHECK(read(target) == "old");
  CHECK(d.entries() == 1);
  io::Output out(target.string());
  out.write(std::string(3u << 20, 'x'));  // beyond the buffer: written straight through
  out.commit();
  CHECK(fs::file_size(target) == (3u << 20));
  CHECK(d.entries() == 1);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  CHECK((fs::status(target).permissions() & fs::perms::all) == fs::perms(0666 & ~mask));
}

TEST_CASE("a symbolic link as target is replaced, never written through", "[output]") {
  ScratchDir d;
  write(d.path / "victim", "precious");
  fs::create_symlink(d.path / "victim", d.path / "out.json");
  io::write_atomic((d.path / "out.json").string(), "result");
  CHECK(read(d.path / "victim") == "precious");
  CHECK(fs::is_regular_file(fs::symlink_status(d.path / "out.json")));
  CHECK(read(d.path / "out.json") == "result");
}

TEST_CASE("non-regular targets are refused with the option named; an empty name too", "[output]") {
  ScratchDir d;
  fs::create_directory(d.path / "dir");
  REQUIRE(::mkfifo((d.path / "fifo").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(io::Output((d.path / "dir").string()), Catch::Contains("-o: ") && Catch::Contains("a directory"));
  CHECK_THROWS_WITH(io::Output((d.path / "fifo").string(), "--plot"),
                    Catch::Contains("--plot: ") && Catch::Contains("a FIFO"));
  CHECK_THROWS_AS(io::Output(""), io::InputError);
  CHECK(d.entries() == 2);
}

TEST_CASE("a character device is written in place and stays a device", "[output]") {
  io::write_atomic("/dev/null", "discarded");
  CHECK(fs::is_character_file("/dev/null"));
  if (fs::exists("/dev/full")) {
    io::Output full("/dev/full");
    full.write("lost");
    CHECK_THROWS_WITH(full.commit(), Catch::Contains("cannot write /dev/full"));
  }
}

TEST_CASE("SIGTERM while a result is being written removes the temporary", "[output][signal]") {
  ScratchDir d;
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    io::install_output_guards();
    io::Output out((d.path / "out.csv").string());
    out.write("partial");
    out.flush();
    ::raise(SIGTERM);
    ::_exit(0);  // not reached: the handler re-raises with the default action
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK(d.entries() == 0);
}

TEST_CASE("threads above the cap are refused; a thread that cannot start is an error, not terminate",
          "[output][threads]") {
  CHECK_THROWS_WITH(engine::worker_count(engine::kMaxThreads + 1, 1000), Catch::Contains("limit of 256"));
  CHECK(engine::worker_count(0, 1000) >= 1);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // 64 MB of address space beyond what is mapped now: far fewer than 64 thread stacks of 8 MB.
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    statm >> pages;
    const rlim_t limit = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGESIZE)) + (64u << 20);
    const rlimit r{limit, limit};
    ::setrlimit(RLIMIT_AS, &r);
    try {
      engine::parallel_for(1000, 64, [](std::size_t) {});
      ::_exit(3);  // all 64 started: the limit did not bite (not a failure of the code under test)
    } catch (const std::runtime_error& e) {
      ::_exit(std::string(e.what()).find("use fewer --threads") != std::string::npos ? 0 : 1);
    }
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));  // std::terminate would be SIGABRT
  CHECK((WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3));
  if (WEXITSTATUS(status) == 3) WARN("RLIMIT_AS did not stop a thread here: the failure path was not exercised");
}

// Issue 21: the temporary is anonymous where the filesystem has O_TMPFILE, so a SIGKILL leaves
// nothing; a name of 248-255 bytes still has a temporary; a name for a descriptor is written
// through; -o and --plot are compared after links are resolved.
TEST_CASE("the temporary is anonymous (O_TMPFILE) where the filesystem has it", "[output]") {
  ScratchDir d;
  const int probe = ::open(d.path.c_str(), O_TMPFILE | O_WRONLY, 0600);
  if (probe < 0) return;  // a filesystem without O_TMPFILE: the named temporary above is the path
  ::close(probe);
  io::Output out((d.path / "r.json").string());
  out.write(std::string(3u << 20, 'x'));
  CHECK(d.entries() == 0);  // nothing visible until complete
  out.commit();
  CHECK(d.entries() == 1);
  CHECK(fs::file_size(d.path / "r.json") == (3u << 20));
}

TEST_CASE("output names of 248 to 255 bytes have a temporary name within 255 bytes", "[output]") {
  ScratchDir d;
  for (std::size_t n : {1u, 200u, 247u, 248u, 251u, 255u}) {
    const std::string name(n, 'n');
    const std::string pattern = fs::path(io::temp_pattern((d.path / name).string())).filename().string();
    CHECK(pattern.size() <= 255);
    CHECK(pattern.substr(pattern.size() - 6) == "XXXXXX");
    io::write_atomic((d.path / name).string(), "text");
    CHECK(read(d.path / name) == "text");
  }
  CHECK(d.entries() == 6);
}

TEST_CASE("a name that stands for a descriptor is written through to it", "[output]") {
  ScratchDir d;
  CHECK(io::named_descriptor("/dev/fd/7") == 7);
  CHECK(io::named_descriptor("/proc/self/fd/2") == 2);
  CHECK(io::named_descriptor("/proc/" + std::to_string(::getpid()) + "/fd/12") == 12);
  CHECK(io::named_descriptor((d.path / "x.json").string()) == -1);
  CHECK(io::named_descriptor("/proc/self/fd/") == -1);
  fs::create_symlink("/proc/self/fd/1", d.path / "out");
  fs::create_symlink("out", d.path / "out2");  // a chain of links, the last relative
  CHECK(io::named_descriptor((d.path / "out2").string()) == 1);
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  io::Output out("/dev/fd/" + std::to_string(fds[1]));
  out.write("through the pipe");
  out.commit();
  ::close(fds[1]);
  char buf[64] = {};
  CHECK(std::string(buf, std::size_t(::read(fds[0], buf, sizeof buf))) == "through the pipe");
  ::close(fds[0]);
  CHECK(fs::is_symlink(d.path / "out"));  // never replaced
}

TEST_CASE("same_file compares output names after resolving links", "[output]") {
  ScratchDir d;
  const std::string a = (d.path / "x.svg").string();
  CHECK(io::same_file(a, (d.path / "." / "x.svg").string()));  // neither exists yet
  fs::create_symlink("x.svg", d.path / "l.svg");               // a dangling link to it
  CHECK(io::same_file((d.path / "l.svg").string(), a));
  write(a, "x");
  CHECK(io::same_file((d.path / "l.svg").string(), a));
  CHECK_FALSE(io::same_file(a, (d.path / "y.svg").string()));
}
