#pragma once
// Errors that reach a user: each names what failed and why, in one sentence.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace trestle
{

/// Base of every error Trestle reports to a user; what() is a complete, readable message.
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& message);
};

/// An input file that cannot be read or written; the message names the file.
class FileError : public Error
{
public:
  FileError(const std::filesystem::path& file, const std::string& problem);
  const std::filesystem::path& file() const noexcept { return file_; }
  const std::string& problem() const noexcept { return problem_; }

private:
  std::filesystem::path file_;
  std::string problem_;
};

/// Thrown by long operations when their Progress handle asked to stop.
class Cancelled : public Error
{
public:
  Cancelled();
};

} // namespace trestle
