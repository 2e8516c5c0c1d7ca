#include "output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "error.hpp"

namespace luding::io {

namespace {
std::runtime_error system_error(const std::string& what, const std::string& name) {
  return std::runtime_error(what + " " + name + ": " + std::strerror(errno));
}

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISBLK(m)) return "a block device";
  return "not a regular file";
}

// The permissions a new file would get (0666 minus the umask), as the temporary is made 0600.
mode_t file_mode() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  return 0666 & ~mask;
}
}  // namespace

bool check_target(const std::string& file, const std::string& option) {
  if (file.empty()) throw InputError(option, "empty file name (omit " + option + " to write to stdout)");
  struct stat st {};
  if (::lstat(file.c_str(), &st) != 0) return false;  // a new file (or an unreachable one: creating it says why)
  if (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode)) {
    // A link is replaced by the rename, not written through, unless it names a character device
    // (/dev/stdout, /dev/tty): stat follows it to find out.
    if (S_ISLNK(st.st_mode) && ::stat(file.c_str(), &st) == 0 && S_ISCHR(st.st_mode)) return true;
    return false;
  }
  if (S_ISCHR(st.st_mode)) return true;
  throw InputError(option,
                   "\"" + file + "\" is " + kind_of(st.st_mode) + "; give a regular file or a character device");
}

Output Output::standard_output() {
  std::cout.flush();  // whatever went through iostreams comes first
  Output o;
  o.fd_ = 1;
  o.name_ = "stdout";
  return o;
}

Output Output::in_memory(std::string& into) {
  Output o;
  o.memory_ = &into;
  o.name_ = "memory";
  return o;
}

Output::Output(const std::string& file, const std::string& option) : name_(file) {
  if (check_target(file, option)) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) throw system_error("cannot open", file);
    owns_fd_ = true;
    return;
  }
  const std::filesystem::path target(file);
  std::string pattern = (target.parent_path() / ".").string();  // ".NAME.XXXXXX" next to the target
  pattern += target.filename().string();
  pattern += ".XXXXXX";
  TempFile t = make_temp_file(pattern);
  fd_ = t.fd;
  owns_fd_ = true;
  temp_ = std::move(t.path);
  entry_ = std::move(t.entry);
  target_ = file;
}

Output::Output(Output&& o) noexcept
    : fd_(o.fd_),
      memory_(o.memory_),
      owns_fd_(o.owns_fd_),
      name_(std::move(o.name_)),
      target_(std::move(o.target_)),
      temp_(std::move(o.temp_)),
      entry_(std::move(o.entry_)),
      buffer_(std::move(o.buffer_)) {
  o.fd_ = -1;
  o.owns_fd_ = false;
  o.temp_.clear();
}

Output::~Output() {
  if (owns_fd_) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void Output::write_all(std::string_view text) {
  if (memory_) return void(memory_->append(text));
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      throw system_error("cannot write", name_);
    }
    p += n;
    left -= std::size_t(n);
  }
}

void Output::flush() {
  std::string pending;
  pending.swap(buffer_);  // dropped on error too: a failed output is not retried
  write_all(pending);
  pending.clear();
  buffer_.swap(pending);  // keeps the capacity
}

void Output::commit() {
  flush();
  if (memory_) return;
  if (!owns_fd_) {  // stdout stays open; closing a duplicate reports a delayed error (NFS) all the same
    const int dup = ::dup(fd_);
    if (dup < 0 || ::close(dup) != 0) throw system_error("cannot write", name_);
    return;
  }
  if (!temp_.empty() && ::fchmod(fd_, file_mode()) != 0) throw system_error("cannot set the mode of", temp_);
  owns_fd_ = false;
  if (::close(fd_) != 0) throw system_error("cannot write", name_);  // delayed errors (NFS, quota)
  if (temp_.empty()) return;
  if (::rename(temp_.c_str(), target_.c_str()) != 0) throw system_error("cannot create", target_);
  temp_.clear();
  entry_.release();
}

void write_atomic(const std::string& file, const std::string& text) {
  Output out(file);
  out.write(text);
  out.commit();
}

}  // namespace luding::io
