#include "stringnet/sandbox/log_file.hpp"

#include <cerrno>
#include <cstring>

namespace stringnet {

namespace {

class StdioLogFile final : public LogFile {
 public:
  explicit StdioLogFile(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "w")) {
    if (!f_) throw WriteError(path_, std::strerror(errno));
  }
  ~StdioLogFile() override {
    if (f_) std::fclose(f_);  // only after a failure: close() reported it
  }
  StdioLogFile(const StdioLogFile&) = delete;
  StdioLogFile& operator=(const StdioLogFile&) = delete;

  void write(std::string_view text) override {
    if (!f_) throw WriteError(path_, "written after close");
    if (std::fwrite(text.data(), 1, text.size(), f_) != text.size())
      throw WriteError(path_, std::strerror(errno));
  }
  void close() override {
    if (!f_) return;
    std::FILE* f = f_;
    f_ = nullptr;  // forgotten first: a failing fclose has released the stream already
    const bool flushed = std::fflush(f) == 0;
    const int flush_errno = errno;
    if (std::fclose(f) != 0 || !flushed)
      throw WriteError(path_, std::strerror(flushed ? errno : flush_errno));
  }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

}  // namespace

std::unique_ptr<LogFile> open_stdio_log(const std::string& path) {
  return std::make_unique<StdioLogFile>(path);
}

}  // namespace stringnet
