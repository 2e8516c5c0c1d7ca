#pragma once
// Temporary files and directories that a SIGINT, SIGTERM or SIGHUP must not leave behind: the
// handler unlinks every registered path (files first, then directories), restores the default
// action and re-raises the signal, so the exit status still says "killed by SIGINT".
#include <string>

namespace luding::io {

// Once, at program start: installs the handlers, ignores SIGPIPE (a closed pipe becomes a write
// error, reported like any other) and reserves descriptors 0-2 when they are closed (a closed
// stdout must fail to write, not have the result file opened in its place).
void install_output_guards();

// The last resort when memory runs out where an exception cannot go (a destructor that allocates
// during unwinding): removes every registered temporary, writes `message` to stderr and ends
// the process with exit status `status` (async-signal-safe calls only).
[[noreturn]] void emergency_exit(const char* message, int status);

// Registered paths are removed by the handler; unregister once the path is renamed or removed.
// Throws std::runtime_error when the fixed table (64 entries, async-signal-safe) is full.
class CleanupEntry {
 public:
  CleanupEntry() = default;
  CleanupEntry(const std::string& path, bool directory);
  CleanupEntry(CleanupEntry&& o) noexcept : slot_(o.slot_) { o.slot_ = -1; }
  CleanupEntry& operator=(CleanupEntry&& o) noexcept;
  CleanupEntry(const CleanupEntry&) = delete;
  CleanupEntry& operator=(const CleanupEntry&) = delete;
  ~CleanupEntry() { release(); }
  void release();  // the path no longer needs removing

 private:
  int slot_ = -1;
};

// mkstemp / mkdtemp with the signals above blocked until the new path is registered, so no
// signal can arrive between creating it and knowing to remove it. `pattern` ends in XXXXXX.
struct TempFile {
  int fd = -1;
  std::string path;
  CleanupEntry entry;
};
TempFile make_temp_file(const std::string& pattern);
struct TempDir {
  std::string path;
  CleanupEntry entry;
};
TempDir make_temp_dir(const std::string& pattern);

// Gives the anonymous file `fd` (opened with O_TMPFILE) a name from `pattern` (XXXXXX replaced by
// random characters, retried while the name exists), registered for removal before the signals
// are unblocked. Returns the name; throws std::runtime_error when linkat fails.
TempFile link_temp_file(int fd, const std::string& pattern);

}  // namespace luding::io
