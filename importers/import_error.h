#pragma once
// What every importer reports: an error that names the file and the line (or the key or
// channel) at fault, warnings as data, and a progress callback that can cancel.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ridescope {

// A file that cannot be read as what it claims to be. what() is "FILE:LINE: message", or
// "FILE: message" when no line applies. Nothing of such a file is loaded.
class ImportError : public std::runtime_error {
 public:
  ImportError(std::string file, std::size_t line, const std::string& message);
  ImportError(std::string file, const std::string& message);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  // 1-based; 0 when no line applies
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::size_t line_ = 0;
  std::string message_;
};

// The user (or a caller) stopped the import; nothing is loaded.
class ImportCanceled : public std::runtime_error {
 public:
  ImportCanceled() : std::runtime_error("import canceled") {}
};

struct ImportWarning {
  std::size_t line = 0;  // 0 when it concerns the whole file
  std::string message;
};

// Called now and then with the bytes done and the bytes in all; returning false cancels.
using ImportProgress = std::function<bool(std::size_t done, std::size_t total)>;

}  // namespace ridescope
