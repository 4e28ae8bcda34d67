#pragma once
// Minimal leveled logging to stderr; the GUI installs its own sink.

#include <functional>
#include <string>

namespace trestle::log
{

enum class Level
{
  Debug,
  Info,
  Warning,
  Error
};

using Sink = std::function<void(Level, const std::string&)>;

/// Replaces the sink (default: stderr, Info and above). Not thread-safe against concurrent logging.
void setSink(Sink sink);
void setMinimumLevel(Level level);
void write(Level level, const std::string& message);

inline void debug(const std::string& m) { write(Level::Debug, m); }
inline void info(const std::string& m) { write(Level::Info, m); }
inline void warning(const std::string& m) { write(Level::Warning, m); }
inline void error(const std::string& m) { write(Level::Error, m); }

} // namespace trestle::log
