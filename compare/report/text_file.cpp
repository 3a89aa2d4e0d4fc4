#include "compare/report/text_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/error.h"
#include "common/image/atomic_file.h"

namespace isotrace {
namespace {

// Plain POSIX calls rather than std::ofstream, whose failure bit forgets errno: a full disk
// (ENOSPC), a file-size limit (EFBIG) or a quota (EDQUOT) is then said as such.
[[noreturn]] void fail(const char* what) {
  throw Error(std::string(what) + ": " + std::strerror(errno));
}

}  // namespace

void write_text_file(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail("cannot create the file");
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        const int saved = errno;
        ::close(fd);
        errno = saved;
        fail("cannot write");
      }
      done += std::size_t(n);
    }
    if (::close(fd) != 0) fail("cannot write (at close)");
  });
}

}  // namespace isotrace
