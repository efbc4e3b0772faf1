#include "importers/import_error.h"

namespace ridescope {

ImportError::ImportError(std::string file, std::size_t line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

ImportError::ImportError(std::string file, const std::string& message)
    : std::runtime_error(file + ": " + message), file_(std::move(file)), message_(message) {}

}  // namespace ridescope
