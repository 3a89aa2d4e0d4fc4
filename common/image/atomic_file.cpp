#include "common/image/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include "common/error.h"
#include "common/interrupt/interrupt_cleanup.h"

namespace isotrace {

namespace fs = std::filesystem;

namespace {

// `text` with every mention of the temporary file replaced by the file the user asked for.
std::string naming_target(std::string text, const std::string& temp, const std::string& path) {
  for (std::size_t at = text.find(temp); at != std::string::npos;
       at = text.find(temp, at + path.size()))
    text.replace(at, temp.size(), path);
  return text;
}

}  // namespace

std::string temporary_name_for(const std::string& path) {
  // The pid and a counter keep concurrent writers (threads or processes) of the same target
  // from sharing a temporary file.
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temp_path)>& write) {
  if (path.empty()) throw Error("no output file name given");
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw Error("cannot write: directory '" + dir.string() + "' does not exist", {path});
  }
  if (fs::is_directory(target, ec)) {
    throw Error("cannot write: a directory of that name exists", {path});
  }

  const std::string temp = temporary_name_for(path);
  // Registered before the file exists, so that there is no moment at which an interrupt
  // would leave it behind (common/interrupt/interrupt_cleanup.h).
  const RemovedOnInterrupt removed_on_interrupt(temp, RemovedOnInterrupt::Kind::file);
  auto discard = [&] {
    std::error_code ignored;
    fs::remove(temp, ignored);
  };
  try {
    write(temp);
  } catch (const Error& e) {
    discard();
    // Errors from the writer may name the temporary file; the user knows only `path`.
    throw Error(naming_target(e.message(), temp, path), {path}, e.key());
  } catch (const std::exception& e) {
    discard();
    // OpenEXR's messages name the file it was given ("Cannot open image file
    // \"out.exr.tmp.123.0\". Permission denied."): the temporary one.
    throw Error("cannot write: " + naming_target(e.what(), temp, path), {path});
  } catch (...) {
    discard();
    throw Error("cannot write: unknown failure", {path});
  }
  wait_if_interrupted();  // an interrupt's clean-up may be running on another thread
  fs::rename(temp, target, ec);
  if (ec) {
    discard();
    throw Error("cannot write: rename from temporary file failed: " + ec.message(), {path});
  }
}

}  // namespace isotrace
