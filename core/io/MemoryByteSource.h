#pragma once
// A ByteSource over a buffer the caller owns (fuzzing, tests, data already in memory).

#include "core/io/ByteSource.h"

#include <algorithm>

namespace trestle
{

class MemoryByteSource final : public ByteSource
{
public:
  MemoryByteSource(const void* data, std::size_t size, std::string name)
    : data_(static_cast<const char*>(data))
    , size_(data ? size : 0)
    , name_(std::move(name))
  {
  }
  std::uint64_t size() const noexcept override { return size_; }
  const char* view(std::uint64_t offset, std::size_t& length) override
  {
    if (offset >= size_)
    {
      length = 0;
      return data_;
    }
    length = static_cast<std::size_t>(std::min<std::uint64_t>(length, size_ - offset));
    return data_ + offset;
  }
  const char* viewAt(std::uint64_t offset, std::size_t& length, Array<char>&) const override
  {
    if (offset >= size_)
    {
      length = 0;
      return data_;
    }
    length = static_cast<std::size_t>(std::min<std::uint64_t>(length, size_ - offset));
    return data_ + offset;
  }
  const std::string& name() const noexcept override { return name_; }

private:
  const char* data_;
  std::size_t size_;
  std::string name_;
};

} // namespace trestle
