#include "core/util/Error.h"
#include "core/util/Hash.h"

#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace trestle;

TEST(Hash, EqualBytesEqualHashAndOneBitChangesIt)
{
  std::vector<unsigned char> a(1000, 5), b = a;
  EXPECT_EQ(hashBytes(a.data(), a.size()), hashBytes(b.data(), b.size()));
  for (std::size_t i : { 0u, 31u, 32u, 999u })
  {
    b = a;
    b[i] ^= 1;
    EXPECT_NE(hashBytes(a.data(), a.size()), hashBytes(b.data(), b.size())) << i;
  }
  EXPECT_NE(hashBytes(a.data(), 999), hashBytes(a.data(), 1000)); // length matters
  EXPECT_NE(hashBytes(a.data(), 10, 1), hashBytes(a.data(), 10, 2)); // seed matters
}

TEST(Hash, FileChecksumFollowsContent)
{
  const auto f = std::filesystem::temp_directory_path() / ("hash-" + std::to_string(::getpid()));
  std::vector<char> data(20u << 20);
  for (std::size_t i = 0; i < data.size(); ++i)
    data[i] = static_cast<char>(i * 7);
  std::ofstream(f, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size()));
  const std::string c1 = fileChecksum(f);
  EXPECT_EQ(c1.size(), 16u);
  EXPECT_EQ(fileChecksum(f), c1);
  data[15u << 20] ^= 1;
  std::ofstream(f, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size()));
  EXPECT_NE(fileChecksum(f), c1);
  std::filesystem::remove(f);
  EXPECT_THROW(fileChecksum(f), FileError);
  EXPECT_THROW(fileChecksum(std::filesystem::temp_directory_path()), FileError);
}
