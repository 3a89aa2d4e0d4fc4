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
std::atomic<bool> g_interrupted{false};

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

// Files first, then folders: a folder whose files are gone can be removed. Twice, because the
// handler may run on another thread than the one writing (a GL driver's), which can still
// finish one rename into a staging folder while the first pass runs; it cannot start another
// (wait_if_interrupted).
void remove_registered() {
  for (int pass = 0; pass < 2; ++pass) {
    for (RemovedOnInterrupt::Kind kind :
         {RemovedOnInterrupt::Kind::file, RemovedOnInterrupt::Kind::folder}) {
      for (Slot& s : g_slots) {
        if (s.state.load(std::memory_order_acquire) != kLive || s.kind != kind) continue;
        if (kind == RemovedOnInterrupt::Kind::folder)
          remove_folder(s.path);
        else
          ::unlink(s.path);
      }
    }
  }
}

[[noreturn]] void clean_up_and_exit(int sig) {
  g_interrupted.store(true);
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

void wait_if_interrupted() {
  if (!g_interrupted.load()) return;
  for (;;) ::pause();  // the handler, on another thread, is cleaning up and will _exit
}

RemovedOnInterrupt::RemovedOnInterrupt(const std::string& path, Kind kind) {
  wait_if_interrupted();  // no new file once the clean-up has begun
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
