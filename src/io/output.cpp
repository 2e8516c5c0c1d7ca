#include "output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <climits>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "error.hpp"
#include "text.hpp"

namespace luding::io {

namespace {
std::runtime_error system_error(const std::string& what, const std::string& name) {
  return std::runtime_error(what + " " + printable(name) + ": " + std::strerror(errno));  // argv, escaped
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

// N when `path` is /proc/self/fd/N, /proc/thread-self/fd/N, /proc/<our pid>/fd/N or /dev/fd/N.
int descriptor_number(const std::string& path) {
  const std::string pid = "/proc/" + std::to_string(::getpid()) + "/fd/";
  for (const std::string& prefix : {std::string("/proc/self/fd/"), std::string("/proc/thread-self/fd/"), pid,
                                   std::string("/dev/fd/")}) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string n = path.substr(prefix.size());
    if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(n);
  }
  return -1;
}

// Files only need their data on disk: the directory fsync makes the rename durable. A filesystem
// that cannot fsync a directory (EINVAL) has nothing more to offer.
void sync_directory(const std::string& target) {
  std::string dir = std::filesystem::path(target).parent_path().string();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw system_error("cannot open the directory of", target);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  errno = err;
  if (rc != 0 && errno != EINVAL && errno != EROFS) throw system_error("cannot sync the directory of", target);
}

bool proc_fd_available() {
  static const bool ok = ::access("/proc/self/fd", X_OK) == 0;  // linkat of an O_TMPFILE goes through it
  return ok;
}
}  // namespace

int named_descriptor(const std::string& file) {
  std::filesystem::path path(file);
  for (int hop = 0; hop < 40; ++hop) {  // the kernel's own limit on a chain of links
    path = path.lexically_normal();
    if (const int n = descriptor_number(path.string()); n >= 0) return n;
    char buf[PATH_MAX];
    const ssize_t len = ::readlink(path.c_str(), buf, sizeof buf - 1);
    if (len <= 0) return -1;
    const std::filesystem::path next(std::string(buf, std::size_t(len)));
    path = next.is_absolute() ? next : path.parent_path() / next;
  }
  return -1;
}

namespace {
// The name a path ends at once its links are followed, also a dangling link's (not yet created)
// target; the existing prefix canonical, the rest lexically normal.
std::filesystem::path resolved(const std::string& file) {
  namespace fs = std::filesystem;
  fs::path p = fs::absolute(file);
  std::error_code ec;
  for (int hop = 0; hop < 40 && fs::is_symlink(p, ec); ++hop) {
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) break;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  const fs::path c = fs::weakly_canonical(p, ec);
  return (ec ? p : c).lexically_normal();
}
}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  return resolved(a) == resolved(b);
}

std::string temp_pattern(const std::string& target) {
  const std::filesystem::path t(target);
  std::string base = "." + t.filename().string();
  if (base.size() + 7 > 255) base = ".ludingcal";  // NAME_MAX of ext4, xfs, tmpfs, btrfs
  return (t.parent_path() / (base + ".XXXXXX")).string();
}

bool check_target(const std::string& file, const std::string& option) {
  if (file.empty()) throw InputError(option, "empty file name (omit " + option + " to write to stdout)");
  if (named_descriptor(file) >= 0) return true;  // /dev/stdout: written through, never replaced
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
                   "\"" + printable(file) + "\" is " + kind_of(st.st_mode) + "; give a regular file or a character device");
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
    in_place_ = true;
    owns_fd_ = true;
    if (const int n = named_descriptor(file); n >= 0) {  // the descriptor itself: its offset, its O_APPEND
      fd_ = ::fcntl(n, F_DUPFD_CLOEXEC, 3);
      if (fd_ < 0) throw system_error("cannot write", file);
      return;
    }
    fd_ = ::open(file.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) throw system_error("cannot open", file);
    return;
  }
  target_ = file;
  temp_pattern_ = temp_pattern(file);
  if (proc_fd_available()) {
    std::string dir = std::filesystem::path(file).parent_path().string();
    fd_ = ::open(dir.empty() ? "." : dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
    if (fd_ >= 0) {  // nothing visible in the directory until commit()
      owns_fd_ = anonymous_ = true;
      return;
    }
  }
  TempFile t = make_temp_file(temp_pattern_);  // no O_TMPFILE here (or no /proc): a named temporary
  fd_ = t.fd;
  owns_fd_ = true;
  temp_ = std::move(t.path);
  entry_ = std::move(t.entry);
}

Output::Output(Output&& o) noexcept
    : fd_(o.fd_),
      memory_(o.memory_),
      owns_fd_(o.owns_fd_),
      in_place_(o.in_place_),
      anonymous_(o.anonymous_),
      name_(std::move(o.name_)),
      target_(std::move(o.target_)),
      temp_(std::move(o.temp_)),
      temp_pattern_(std::move(o.temp_pattern_)),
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
  if (!owns_fd_ || in_place_) {  // stdout, a device, a descriptor: closing a duplicate reports a delayed error (NFS)
    const int fd = owns_fd_ ? fd_ : ::dup(fd_);
    owns_fd_ = false;
    if (fd < 0 || ::close(fd) != 0) throw system_error("cannot write", name_);
    return;
  }
  if (::fchmod(fd_, file_mode()) != 0) throw system_error("cannot set the mode of", name_);
  if (::fsync(fd_) != 0) throw system_error("cannot write", name_);  // the data, before any name points at it
  if (anonymous_) {
    TempFile t = link_temp_file(fd_, temp_pattern_);
    temp_ = std::move(t.path);
    entry_ = std::move(t.entry);
  }
  owns_fd_ = false;
  if (::close(fd_) != 0) throw system_error("cannot write", name_);  // delayed errors (NFS, quota)
  if (::rename(temp_.c_str(), target_.c_str()) != 0) throw system_error("cannot create", target_);
  temp_.clear();
  entry_.release();
  sync_directory(target_);  // the rename itself, durable: only now is the result written
}

void write_atomic(const std::string& file, const std::string& text) {
  Output out(file);
  out.write(text);
  out.commit();
}

}  // namespace luding::io
