#include "core/io/FileByteSource.h"

#include "core/util/Error.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace trestle
{

FileByteSource::FileByteSource(const std::filesystem::path& file)
  : name_(file.string())
{
  struct stat st{};
  if (::stat(file.c_str(), &st) != 0)
    throw FileError(file, errno == ENOENT ? "no such file" : std::strerror(errno));
  if (S_ISDIR(st.st_mode))
    throw FileError(file, "is a directory, not a point cloud file");
  if (!S_ISREG(st.st_mode))
    throw FileError(file, "is not a regular file");
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0)
    throw FileError(file, std::string("cannot be opened for reading: ") + std::strerror(errno));
  size_ = static_cast<std::uint64_t>(st.st_size);
  ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
}

FileByteSource::~FileByteSource()
{
  if (fd_ >= 0)
    ::close(fd_);
}

const char* FileByteSource::view(std::uint64_t offset, std::size_t& length)
{
  return viewAt(offset, length, buffer_);
}

const char* FileByteSource::viewAt(std::uint64_t offset, std::size_t& length, Array<char>& scratch) const
{
  if (offset >= size_)
  {
    length = 0;
    return scratch.data();
  }
  length = static_cast<std::size_t>(std::min<std::uint64_t>(length, size_ - offset));
  if (scratch.size() < length)
    scratch = Array<char>(length);
  readInto(offset, length, scratch.data());
  return scratch.data();
}

void FileByteSource::readInto(std::uint64_t offset, std::size_t length, char* out) const
{
  std::size_t got = 0;
  while (got < length)
  {
    const ssize_t r = ::pread(fd_, out + got, length - got, static_cast<off_t>(offset + got));
    if (r < 0)
    {
      if (errno == EINTR)
        continue;
      throw FileError(name_, std::string("read failed: ") + std::strerror(errno));
    }
    if (r == 0)
      throw FileError(name_, "ended early while being read (was it truncated meanwhile?)");
    got += static_cast<std::size_t>(r);
  }
}

} // namespace trestle
