#include "core/config/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/common/errors.hpp"

namespace aar {
namespace {

/// "N MiB" when `n` is a whole number of MiB, else "N bytes".
std::string Bytes(std::size_t n) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  if (n >= kMiB && n % kMiB == 0) return std::to_string(n / kMiB) + " MiB";
  return std::to_string(n) + " bytes";
}

/// Closes a file descriptor when it goes out of scope.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string ReadInputFile(const std::string& path, const char* what, std::size_t max_bytes) {
  const std::string kind = what;
  auto fail = [&](const std::string& problem) -> InputError {
    return InputError(path + ": " + problem);
  };
  // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting for one; the
  // type is then taken from the open descriptor, so the file cannot be swapped after the check
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) throw fail("cannot open " + kind + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw fail("cannot stat " + kind + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    const char* type = S_ISDIR(st.st_mode)    ? "a directory"
                       : S_ISFIFO(st.st_mode) ? "a FIFO"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "a device";
    throw fail(std::string("not a regular file but ") + type + "; a " + kind + " must be one");
  }
  const auto size = static_cast<unsigned long long>(st.st_size);
  if (size > max_bytes) {
    throw fail(kind + " of " + std::to_string(size) + " bytes exceeds the limit of " +
               Bytes(max_bytes));
  }
  // read at most one byte more than the limit: a file that grew meanwhile is refused, not read on
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd.get(), text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw fail("cannot read " + kind + ": " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > size) throw fail(kind + " changed while being read");
  text.resize(got);
  return text;
}

}  // namespace aar
