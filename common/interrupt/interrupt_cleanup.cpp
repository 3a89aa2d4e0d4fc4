#include "common/interrupt/interrupt_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace isotrace {
namespace {

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  RemovedOnInterrupt::Kind kind = RemovedOnInterrupt::Kind::file;
  char path[PATH_MAX] = {};
};

Slot g_slots[kMaxRegistered];
std::atomic<int> g_deferring{0};
std::atomic<int> g_pending{0};

void say(const char* text) {
  ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

// Removes the plain entries of a folder and then the folder, with the raw getdents64 call:
// opendir and readdir may allocate, which a signal handler must not.
void remove_folder(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) static char buffer[8192];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        // struct linux_dirent64: d_ino (8), d_off (8), d_reclen (2), d_type (1), d_name.
        unsigned short length = 0;
        std::memcpy(&length, buffer + at + 16, sizeof length);
        const char* name = buffer + at + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) ::unlinkat(fd, name, 0);
        at += length;
      }
    }
    ::close(fd);
  }
  ::rmdir(path);
}

void remove_registered() {
  for (Slot& s : g_slots) {
    if (s.state.load(std::memory_order_acquire) != kLive) continue;
    if (s.kind == RemovedOnInterrupt::Kind::folder)
      remove_folder(s.path);
    else
      ::unlink(s.path);
  }
}

[[noreturn]] void clean_up_and_exit(int sig) {
  remove_registered();
  say(sig == SIGINT ? "isotrace: interrupted (SIGINT); no partial output left\n"
                    : "isotrace: terminated (SIGTERM); no partial output left\n");
  ::_exit(128 + sig);
}

void on_signal(int sig) {
  if (g_deferring.load() > 0) {
    g_pending.store(sig);
    return;
  }
  clean_up_and_exit(sig);
}

}  // namespace

void install_interrupt_cleanup() {
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  // Both signals are held while the handler runs, so a SIGTERM during a SIGINT's clean-up
  // waits instead of starting a second one.
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

RemovedOnInterrupt::RemovedOnInterrupt(const std::string& path, Kind kind) {
  if (path.size() >= PATH_MAX) return;
  for (int i = 0; i < kMaxRegistered; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    g_slots[i].kind = kind;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kLive, std::memory_order_release);
    slot_ = i;
    return;
  }
}

RemovedOnInterrupt::~RemovedOnInterrupt() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree, std::memory_order_release);
}

InterruptsDeferred::InterruptsDeferred() {
  g_deferring.fetch_add(1);
}

InterruptsDeferred::~InterruptsDeferred() {
  if (g_deferring.fetch_sub(1) == 1) {
    if (const int sig = g_pending.exchange(0)) clean_up_and_exit(sig);
  }
}

}  // namespace isotrace
