#include "cleanup.hpp"
#include "text.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace luding::io {

namespace {
// States of a slot: free, being written (not yet visible to the handler), active.
enum : int { kFree = 0, kFilling = 1, kActive = 2 };
constexpr int kSlots = 64;
struct Slot {
  std::atomic<int> state{kFree};
  bool directory = false;
  char path[PATH_MAX] = {};
};
Slot slots[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Only async-signal-safe calls: unlink, rmdir (files first, then their directories).
void remove_registered() {
  for (int pass = 0; pass < 2; ++pass)
    for (auto& s : slots)
      if (s.state.load() == kActive && s.directory == (pass == 1)) pass == 0 ? ::unlink(s.path) : ::rmdir(s.path);
}

// Only async-signal-safe calls: unlink, rmdir, raise (the action was reset by SA_RESETHAND).
extern "C" void remove_and_reraise(int sig) {
  const int saved = errno;
  remove_registered();
  errno = saved;
  ::raise(sig);
}

class BlockedSignals {  // the handled signals, blocked in this thread for its lifetime
 public:
  BlockedSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~BlockedSignals() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};
}  // namespace

void emergency_exit(const char* message, int status) {
  remove_registered();
  const ssize_t ignored = ::write(2, message, std::strlen(message));
  (void)ignored;
  ::_exit(status);
}

void install_output_guards() {
  for (int fd = 0; fd <= 2; ++fd)
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) ::open("/dev/null", O_RDONLY);  // takes the lowest: fd
  std::signal(SIGPIPE, SIG_IGN);
  struct sigaction a {};
  a.sa_handler = remove_and_reraise;
  a.sa_flags = SA_RESETHAND;
  sigemptyset(&a.sa_mask);
  for (int s : kSignals) sigaddset(&a.sa_mask, s);  // one handler run at a time
  for (int s : kSignals) {
    struct sigaction old {};
    // A signal ignored by whoever started us (nohup, a background shell) stays ignored.
    if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(s, &a, nullptr);
  }
}

CleanupEntry::CleanupEntry(const std::string& path, bool directory) {
  if (path.size() >= PATH_MAX) throw std::runtime_error("path too long: " + path);
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
    slots[i].directory = directory;
    slots[i].state.store(kActive);
    slot_ = i;
    return;
  }
  throw std::runtime_error("too many temporary files at once (" + std::to_string(kSlots) + ")");
}

CleanupEntry& CleanupEntry::operator=(CleanupEntry&& o) noexcept {
  if (this != &o) {
    release();
    slot_ = o.slot_;
    o.slot_ = -1;
  }
  return *this;
}

void CleanupEntry::release() {
  if (slot_ >= 0) slots[slot_].state.store(kFree);
  slot_ = -1;
}

TempFile make_temp_file(const std::string& pattern) {
  BlockedSignals blocked;
  TempFile t;
  t.path = pattern;
  t.fd = ::mkostemp(t.path.data(), O_CLOEXEC);  // O_CREAT | O_EXCL, mode 0600: never follows a link
  if (t.fd < 0) throw std::runtime_error("cannot create a temporary file " + printable(pattern) + ": " + std::strerror(errno));
  try {
    t.entry = CleanupEntry(t.path, false);
  } catch (...) {
    ::close(t.fd);
    ::unlink(t.path.c_str());
    throw;
  }
  return t;
}

TempDir make_temp_dir(const std::string& pattern) {
  BlockedSignals blocked;
  TempDir t;
  t.path = pattern;
  if (!::mkdtemp(t.path.data()))  // mode 0700, created, never an existing directory
    throw std::runtime_error("cannot create a temporary directory " + printable(pattern) + ": " + std::strerror(errno));
  try {
    t.entry = CleanupEntry(t.path, true);
  } catch (...) {
    ::rmdir(t.path.c_str());
    throw;
  }
  return t;
}

namespace {
// XXXXXX → six random letters or digits (getrandom: no seed, no state shared between threads).
void randomise(std::string& name) {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  unsigned char bytes[6] = {};
  if (::getrandom(bytes, sizeof bytes, 0) != static_cast<ssize_t>(sizeof bytes))
    throw std::runtime_error(std::string("getrandom: ") + std::strerror(errno));
  for (std::size_t i = 0; i < 6; ++i) name[name.size() - 6 + i] = kChars[bytes[i] % 62];
}
}  // namespace

TempFile link_temp_file(int fd, const std::string& pattern) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    BlockedSignals blocked;
    TempFile t;
    t.path = pattern;
    randomise(t.path);
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, t.path.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      if (errno == EEXIST) continue;
      throw std::runtime_error("cannot create " + printable(t.path) + ": " + std::strerror(errno));
    }
    try {
      t.entry = CleanupEntry(t.path, false);
    } catch (...) {
      ::unlink(t.path.c_str());
      throw;
    }
    t.fd = fd;
    return t;
  }
  throw std::runtime_error("cannot find a free temporary name for " + pattern);
}

}  // namespace luding::io
