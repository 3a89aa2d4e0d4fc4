// A report folder written as one unit. Its files are written into a staging folder beside it,
// "<name>.incomplete.<pid>", and only when every one is there does the staging folder take the
// report folder's place: the earlier report stays whole until that moment, and a run that
// stops before it (an error, a full disk, SIGINT or SIGTERM) leaves the earlier report as it
// was. A reader never sees the files of two runs side by side.
//
// The swap is one renameat2(RENAME_EXCHANGE) where the file system has it (ext4, xfs, btrfs,
// tmpfs), else two renames with nothing else between them; interrupts wait for it
// (common/interrupt/interrupt_cleanup.h). Files in the folder that the earlier report did not
// write (its report.json lists its own) are the user's: they are moved into the new folder
// before the swap, so that they survive it. Only a SIGKILL or a power cut between those moves
// and the swap can leave them in the staging folder, under the name that says it is
// incomplete, not lost.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace isotrace {

class RemovedOnInterrupt;

class StagedFolder {
 public:
  // Creates the staging folder (and the report folder's missing parents), registered for
  // removal on an interrupt. Throws isotrace::Error naming `dir`.
  explicit StagedFolder(const std::string& dir);
  // Without commit(), the staging folder and everything in it is removed.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where to write the files.
  const std::string& path() const { return staging_; }

  // Puts the staged folder in the report folder's place. `earlier_report` names the files of
  // the report the folder held (stale_report_files.h); every other entry is moved across.
  void commit(const std::vector<std::string>& earlier_report);

 private:
  std::string dir_;      // as the user gave it, for messages
  std::string target_;   // absolute, normalised
  std::string staging_;  // absolute
  std::unique_ptr<RemovedOnInterrupt> removed_on_interrupt_;
  bool committed_ = false;
};

}  // namespace isotrace
