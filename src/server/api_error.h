#pragma once
#include <stdexcept>
#include <string>

namespace server {

// A request the API refuses: becomes an HTTP status with {"error": message}, and "line" when the
// refusal is about one line of an uploaded file.
struct ApiError : std::runtime_error {
  ApiError(int status_code, const std::string& message, int line_number = 0)
      : std::runtime_error(message), status(status_code), line(line_number) {}
  int status;
  int line;
};

}  // namespace server
