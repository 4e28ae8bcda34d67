#include "core/util/AtomicFile.h"

#include "core/util/Error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <unistd.h>

namespace trestle
{

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes)
{
  static std::atomic<unsigned> counter{ 0 };
  std::filesystem::path tmp = file;
  tmp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw FileError(file, std::string("cannot be created: ") + std::strerror(errno));
  std::error_code ignored;
  auto fail = [&](const std::string& why) {
    ::close(fd);
    std::filesystem::remove(tmp, ignored);
    throw FileError(file, why);
  };
  std::size_t done = 0;
  while (done < bytes.size())
  {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      fail(std::string("could not be written completely: ") +
        (n < 0 ? std::strerror(errno) : "no space left"));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0)
    fail(std::string("could not be flushed to disk: ") + std::strerror(errno));
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
  {
    std::filesystem::remove(tmp, ignored);
    throw FileError(file, "cannot be replaced: " + ec.message());
  }
}

} // namespace trestle
