#pragma once
// Invalid input: names the JSON path and the offending value (docs/cli.md, exit code 2).
#include <stdexcept>
#include <string>

namespace luding::io {

class InputError : public std::runtime_error {
 public:
  InputError(std::string path, const std::string& message)
      : std::runtime_error(path.empty() ? message : path + ": " + message), path_(std::move(path)), message_(message) {}
  const std::string& path() const { return path_; }
  const std::string& message() const { return message_; }  // without the path

 private:
  std::string path_;
  std::string message_;
};

}  // namespace luding::io
