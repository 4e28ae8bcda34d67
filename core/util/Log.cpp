#include "core/util/Log.h"

#include <cstdio>
#include <mutex>

namespace trestle::log
{
namespace
{
std::mutex gMutex;
Level gMinimum = Level::Info;
Sink gSink;

const char* prefix(Level level)
{
  switch (level)
  {
    case Level::Debug:
      return "debug: ";
    case Level::Info:
      return "";
    case Level::Warning:
      return "warning: ";
    case Level::Error:
      return "error: ";
  }
  return "";
}
} // namespace

void setSink(Sink sink)
{
  std::lock_guard<std::mutex> lock(gMutex);
  gSink = std::move(sink);
}

void setMinimumLevel(Level level)
{
  std::lock_guard<std::mutex> lock(gMutex);
  gMinimum = level;
}

void write(Level level, const std::string& message)
{
  std::lock_guard<std::mutex> lock(gMutex);
  if (level < gMinimum)
    return;
  if (gSink)
    gSink(level, message);
  else
    std::fprintf(stderr, "%s%s\n", prefix(level), message.c_str());
}

} // namespace trestle::log
