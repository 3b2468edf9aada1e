#include "io/results_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/error.h"
#include "io/json.h"

namespace scout::io {

std::string results_line(const RunMetrics& m) {
  std::string s;
  append_number(s, m.completeness);
  s += ' ';
  append_number(s, m.accuracy);
  if (m.early_exit) {
    s += ' ';
    append_number(s, m.exit_time);
  }
  s += '\n';
  return s;
}

void append_line(const std::string& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  const ssize_t n = ::write(fd, line.data(), line.size());
  const int write_error = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(line.size())) {
    throw InputError(
        path, 0,
        std::string("cannot append: ") + (n < 0 ? std::strerror(write_error) : "short write"));
  }
}

}  // namespace scout::io
