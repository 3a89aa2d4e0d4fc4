// What an interrupted run leaves behind: nothing. `isotrace` installs handlers for SIGINT and
// SIGTERM that remove every temporary file and staging folder still registered here, say so in
// one line, and exit with 128 + the signal's number (130, 143), as a shell reports a process
// ended by that signal. Files are written under temporary names and renamed into place
// (common/image/atomic_file.h), and a report folder is staged beside its final place
// (compare/report/report_folder.h), so what the handler removes is never a finished result.
//
// The handler may run on any thread (GL drivers start their own), at any moment, so it uses
// only async-signal-safe calls: unlink, rmdir, and a raw directory listing for a staging
// folder, whose entries are plain files. Registration is lock-free, on a fixed table; a path
// that does not fit (more than kMaxRegistered at once, or longer than PATH_MAX) is not
// registered, and an interrupt would then leave that one file behind.
#pragma once

#include <string>

namespace isotrace {

inline constexpr int kMaxRegistered = 64;

// On a thread other than the handler's, once an interrupt's clean-up has begun: waits for the
// process to end instead of going on. Called before a temporary file is created and before it
// is renamed into place, so that no file appears after the clean-up has looked.
void wait_if_interrupted();

// Installs the SIGINT and SIGTERM handlers (the CLI does, once, at start; library users and
// tests that do not call it keep the default behaviour of those signals).
void install_interrupt_cleanup();

// While alive, `path` is removed if the process is interrupted: a file by unlink, a folder by
// unlinking its entries and then rmdir. Destroying it forgets the path without touching it.
class RemovedOnInterrupt {
 public:
  enum class Kind { file, folder };
  RemovedOnInterrupt(const std::string& path, Kind kind);
  ~RemovedOnInterrupt();
  RemovedOnInterrupt(const RemovedOnInterrupt&) = delete;
  RemovedOnInterrupt& operator=(const RemovedOnInterrupt&) = delete;

 private:
  int slot_ = -1;  // -1: not registered (the table was full or the path too long)
};

// While alive, an interrupt waits: the handler records it and returns, and the last of these
// to end acts on it then (cleans up and exits). For a step that must not stop half done, such
// as replacing a report folder by its staged successor: a few renames, milliseconds.
class InterruptsDeferred {
 public:
  InterruptsDeferred();
  ~InterruptsDeferred();
  InterruptsDeferred(const InterruptsDeferred&) = delete;
  InterruptsDeferred& operator=(const InterruptsDeferred&) = delete;
};

}  // namespace isotrace
