#pragma once
// The one error type for bad input: it always names the file, the field and the offending value,
// so a user can fix the mission without reading code.
#include <stdexcept>
#include <string>

namespace glocal {

class MissionError : public std::runtime_error {
 public:
  MissionError(std::string file, std::string field, std::string value, const std::string& problem)
      : std::runtime_error(file + ": " + field + " = '" + value + "': " + problem),
        file_(std::move(file)), field_(std::move(field)), value_(std::move(value)) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }

 private:
  std::string file_;
  std::string field_;
  std::string value_;
};

}  // namespace glocal
