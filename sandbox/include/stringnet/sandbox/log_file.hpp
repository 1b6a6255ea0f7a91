#pragma once
// The writer seam of the recorder: each log (trajectory.csv, strings.csv, events.jsonl) is a
// LogFile made by a LogFileFactory. The default writes through stdio; a test passes a factory
// whose files fail at the N-th write, as a full disk does. Every failure throws WriteError
// naming the file and the reason.
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace stringnet {

/// A file could not be written (disk full, I/O error): the run ends with exit status 1.
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::string& path, const std::string& reason)
      : std::runtime_error("cannot write " + path + ": " + reason) {}
};

class LogFile {
 public:
  virtual ~LogFile() = default;
  /// Appends `text`; throws WriteError when it cannot.
  virtual void write(std::string_view text) = 0;
  /// Flushes and closes (once); throws WriteError when the data did not reach the file.
  virtual void close() = 0;
};

using LogFileFactory = std::function<std::unique_ptr<LogFile>(const std::string& path)>;

/// A LogFile on stdio: creates (truncates) `path`; throws WriteError when it cannot.
std::unique_ptr<LogFile> open_stdio_log(const std::string& path);

}  // namespace stringnet
