#pragma once
// Where a result goes (docs/cli.md "Outputs, limits and failures"). A regular file is replaced atomically: the text
// is streamed into a temporary created with O_EXCL under an unpredictable name (mkstemp) in the
// target's directory, renamed onto the target by commit(), removed otherwise (also on SIGINT /
// SIGTERM, io/cleanup.hpp). A character device (/dev/null, a terminal) is written in place, never
// replaced; any other existing non-regular target (directory, FIFO, socket, block device) is
// refused. Every write and close error throws, so lost output is never reported as success.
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
  void commit();  // flush, close (errors checked), rename onto the target

  const std::string& name() const { return name_; }

 private:
  Output() = default;
  void write_all(std::string_view text);
  static constexpr std::size_t kFlushAt = 1 << 20;   // small pieces are gathered up to this size
  static constexpr std::size_t kDirectAt = 1 << 13;  // pieces this large are written as they are
  int fd_ = -1;
  std::string* memory_ = nullptr;
  bool owns_fd_ = false;
  std::string name_;    // for messages: the target or "stdout"
  std::string target_;  // renamed onto at commit (temporary files only)
  std::string temp_;
  CleanupEntry entry_;
  std::string buffer_;
};

// A whole text through Output (files that are not streamed: fit results, regenerated references).
void write_atomic(const std::string& file, const std::string& text);

// Refuses (InputError naming `option`) an empty name and existing targets that are neither
// regular files, symbolic links (replaced, never followed) nor character devices (written in
// place). Returns true for a character device.
bool check_target(const std::string& file, const std::string& option);

}  // namespace luding::io
