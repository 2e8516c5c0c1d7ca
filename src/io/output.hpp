#pragma once
// Where a result goes (docs/cli.md "Outputs, limits and failures"). A regular file is replaced atomically: the text
// is streamed into an anonymous file (O_TMPFILE) in the target's directory, so nothing is visible
// until it is complete (a SIGKILL leaves nothing); commit() fsyncs it, links it under an
// unpredictable name and renames that onto the target, then fsyncs the directory. Where the
// filesystem has no O_TMPFILE the temporary is a named one (mkstemp, O_EXCL), removed on every
// failure and on SIGINT / SIGTERM / SIGHUP (io/cleanup.hpp). A name that stands for a descriptor
// (/dev/stdout → /proc/self/fd/1, /dev/fd/N) is written through to that descriptor, and a
// character device (/dev/null, a terminal) in place, never replaced; any other existing
// non-regular target (directory, FIFO, socket, block device) is refused. Every write, fsync and
// close error throws, so lost output is never reported as success.
#include <string>
#include <string_view>

#include "cleanup.hpp"

namespace luding::io {

class Output {
 public:
  // stdout; write errors (a full device, a closed or broken stdout) throw.
  static Output standard_output();
  // Into a string (the reference check reads its results back this way); commit() appends.
  static Output in_memory(std::string& into);
  // -o FILE: an empty name or a refused target throws InputError naming `option` (exit 2);
  // failing to create the temporary throws std::runtime_error (exit 1).
  explicit Output(const std::string& file, const std::string& option = "-o");
  Output(Output&& o) noexcept;
  Output& operator=(Output&&) = delete;
  Output(const Output&) = delete;
  ~Output();  // without commit(): the temporary is removed, the target untouched

  void write(std::string_view text) {
    if (text.size() >= kDirectAt) {  // a large piece (a sweep's slice): handed over without a copy
      if (!buffer_.empty()) flush();
      return write_all(text);
    }
    if (buffer_.size() + text.size() > kFlushAt) flush();
    buffer_.append(text);
  }
  void flush();   // hands the buffer to the kernel; throws on error
  void commit();  // flush, fsync, close (errors checked), link / rename onto the target, fsync the directory

  const std::string& name() const { return name_; }

 private:
  Output() = default;
  void write_all(std::string_view text);
  static constexpr std::size_t kFlushAt = 1 << 20;   // small pieces are gathered up to this size
  static constexpr std::size_t kDirectAt = 1 << 13;  // pieces this large are written as they are
  int fd_ = -1;
  std::string* memory_ = nullptr;
  bool owns_fd_ = false;
  bool in_place_ = false;   // a device or a descriptor: written through, never fsynced or renamed
  bool anonymous_ = false;  // O_TMPFILE: linked under temp_pattern_ at commit
  std::string name_;    // for messages: the target or "stdout"
  std::string target_;  // renamed onto at commit (temporary files only)
  std::string temp_;    // the named temporary (mkstemp, or the anonymous file once linked)
  std::string temp_pattern_;
  CleanupEntry entry_;
  std::string buffer_;
};

// A whole text through Output (files that are not streamed: fit results, regenerated references).
void write_atomic(const std::string& file, const std::string& text);

// Refuses (InputError naming `option`) an empty name and existing targets that are neither
// regular files, symbolic links (replaced, never followed) nor character devices (written in
// place). Returns true for a target written in place: a character device or a descriptor.
bool check_target(const std::string& file, const std::string& option);

// The descriptor a name stands for, following its symbolic links: 1 for /dev/stdout (→
// /proc/self/fd/1), N for /dev/fd/N or /proc/self/fd/N; -1 for any other name.
int named_descriptor(const std::string& file);

// Whether two output names are one file once links are resolved (`-o x.svg --plot ./x.svg`).
bool same_file(const std::string& a, const std::string& b);

// The pattern of a temporary next to `target`: ".NAME.XXXXXX", or ".ludingcal.XXXXXX" when that
// would pass the 255-byte limit of a file name (names of 248-255 bytes).
std::string temp_pattern(const std::string& target);

}  // namespace luding::io
