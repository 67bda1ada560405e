#pragma once
// Bad data (a level, a rule file, an argument) is reported with one of these: it names the
// file, where in it, and what was found against what was expected. The CLI prints what()
// as one line and exits with code 2.

#include <stdexcept>
#include <string>

namespace edi::engine {

class InputError : public std::runtime_error {
public:
  /// `where` is a JSON Pointer ("/robot/sonar/range_m"), "line L, column C", or empty.
  InputError(std::string file, std::string where, std::string message)
      : std::runtime_error(format(file, where, message)),
        file_(std::move(file)),
        where_(std::move(where)),
        message_(std::move(message)) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& where() const { return where_; }
  [[nodiscard]] const std::string& message() const { return message_; }

private:
  static std::string format(const std::string& f, const std::string& w, const std::string& m) {
    std::string s = f.empty() ? std::string("(input)") : f;
    if (!w.empty()) s += ": " + w;
    return s + ": " + m;
  }
  std::string file_, where_, message_;
};

}  // namespace edi::engine
