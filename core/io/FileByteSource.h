#pragma once
// A ByteSource over a regular file, read with pread into one reused buffer. Opening checks the
// things users get wrong (missing file, directory, no permission) and says which one it is.

#include "core/io/ByteSource.h"
#include "core/util/Array.h"

#include <filesystem>

namespace trestle
{

class FileByteSource final : public ByteSource
{
public:
  explicit FileByteSource(const std::filesystem::path& file);
  ~FileByteSource() override;
  FileByteSource(const FileByteSource&) = delete;
  FileByteSource& operator=(const FileByteSource&) = delete;

  std::uint64_t size() const noexcept override { return size_; }
  const char* view(std::uint64_t offset, std::size_t& length) override;
  const char* viewAt(std::uint64_t offset, std::size_t& length, Array<char>& scratch) const override;
  const std::string& name() const noexcept override { return name_; }

private:
  void readInto(std::uint64_t offset, std::size_t length, char* out) const;

  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string name_;
  Array<char> buffer_;
};

} // namespace trestle
