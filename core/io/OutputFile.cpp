#include "core/io/OutputFile.h"

#include "core/util/Error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace trestle
{

OutputFile::OutputFile(const std::filesystem::path& file)
  : file_(file)
{
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw FileError(file, std::string("cannot be created: ") + std::strerror(errno));
}

OutputFile::~OutputFile()
{
  if (fd_ >= 0)
    ::close(fd_);
}

void OutputFile::write(const void* data, std::size_t size)
{
  const char* p = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t w = ::write(fd_, p, size);
    if (w < 0)
    {
      if (errno == EINTR)
        continue;
      throw FileError(file_, std::string("write failed: ") + std::strerror(errno));
    }
    p += w;
    size -= static_cast<std::size_t>(w);
  }
}

void OutputFile::writeAt(std::uint64_t offset, const void* data, std::size_t size) const
{
  const char* p = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t w = ::pwrite(fd_, p, size, static_cast<off_t>(offset));
    if (w < 0)
    {
      if (errno == EINTR)
        continue;
      throw FileError(file_, std::string("write failed: ") + std::strerror(errno));
    }
    p += w;
    offset += static_cast<std::uint64_t>(w);
    size -= static_cast<std::size_t>(w);
  }
}

void OutputFile::close()
{
  if (fd_ < 0)
    return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0)
    throw FileError(file_, std::string("write failed on close: ") + std::strerror(errno));
}

} // namespace trestle
