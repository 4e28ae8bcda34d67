#include "core/io/LineChunkReader.h"

#include "core/io/ByteSource.h"
#include "core/util/Error.h"

#include <cstring>

namespace trestle
{
namespace
{
constexpr std::size_t kMaxLineBytes = 64 << 20;
}

LineChunkReader::LineChunkReader(ByteSource& source, std::uint64_t offset, std::size_t chunkBytes)
  : source_(source)
  , offset_(offset)
  , chunkBytes_(chunkBytes)
{
}

bool LineChunkReader::next(const char*& begin, const char*& end)
{
  std::size_t want = chunkBytes_;
  for (;;)
  {
    std::size_t got = want;
    const char* p = source_.view(offset_, got);
    if (got == 0)
      return false;
    std::size_t used = got;
    if (offset_ + got < source_.size())
    {
      const void* nl = ::memrchr(p, '\n', got);
      if (!nl)
      {
        if (want >= kMaxLineBytes)
          throw FileError(source_.name(), "has a line longer than 64 MB (not a text point cloud?)");
        want *= 4;
        continue;
      }
      used = static_cast<std::size_t>(static_cast<const char*>(nl) - p) + 1;
    }
    begin = p;
    end = p + used;
    offset_ += used;
    return true;
  }
}

} // namespace trestle
