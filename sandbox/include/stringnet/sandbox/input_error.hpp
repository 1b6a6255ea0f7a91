#pragma once
// Bad input: a message that names the file, the field and the problem. The CLI turns it into
// exit status 2 (docs/outputs.md).
#include <stdexcept>
#include <string>

namespace stringnet {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(file + ": " + (field.empty() ? "" : field + ": ") + problem),
        file_(file),
        field_(field),
        problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, field_, problem_;
};

}  // namespace stringnet
