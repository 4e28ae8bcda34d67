// Temporary: formats whose reader/writer has not landed yet say so instead of failing to link.
// Each function moves to its format's own file when it is written.
#include "core/io/AsciiIO.h"
#include "core/util/Error.h"

namespace trestle
{
namespace
{
[[noreturn]] void notYet(const std::filesystem::path& f, const char* what)
{
  throw FileError(f, std::string(what) + " is not implemented yet");
}
} // namespace
PointCloud readAscii(const std::filesystem::path& f, Progress*) { notYet(f, "ASCII reading"); }
PointCloud readAsciiBuffer(const void*, std::size_t, const std::string& n) { notYet(n, "ASCII reading"); }
void writeAscii(const PointCloud&, const std::filesystem::path& f, const WriteOptions&, Progress*) { notYet(f, "ASCII writing"); }
} // namespace trestle
