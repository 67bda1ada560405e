#include "json_source.hpp"

#include "edi/engine/errors.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_set>
#include <vector>

namespace edi::engine {
namespace {

std::string line_col(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// Finds the first byte where nesting exceeds the limit, outside strings; npos if none.
std::size_t too_deep_at(const std::string& text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

// nlohmann's messages start with "[json.exception.x.n] parse error at line L, column C: ".
std::string strip_nlohmann_prefix(std::string what) {
  if (auto p = what.find("] "); p != std::string::npos && what.rfind("[json.exception", 0) == 0)
    what = what.substr(p + 2);
  if (auto p = what.find("column "); p != std::string::npos) {
    if (auto q = what.find(": ", p); q != std::string::npos) what = what.substr(q + 2);
  }
  return what;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  // Only a regular file is read: a directory, a device or a FIFO is said to be one, not
  // read as an empty or endless text (cli_test: "a directory, a FIFO or /dev/null as a
  // level is named for what it is").
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(path, "", "is a directory; expected a file");
    if (!S_ISREG(st.st_mode))
      throw InputError(path, "", "not a regular file (a device, a FIFO or a socket); expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open file: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read file");
  return ss.str();
}

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file, "line 1, column 1", "the file is empty; expected a JSON object");
  if (const auto at = too_deep_at(text); at != std::string::npos)
    throw InputError(file, line_col(text, at),
                     "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels; expected a level object a few levels deep");

  // Track keys per open object to reject duplicates, which JSON parsers silently collapse.
  std::vector<std::unordered_set<std::string>> open_objects;
  std::string duplicate;
  auto callback = [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start)
      open_objects.emplace_back();
    else if (event == E::object_end && !open_objects.empty())
      open_objects.pop_back();
    else if (event == E::key && !open_objects.empty() && duplicate.empty()) {
      const auto key = parsed.get<std::string>();
      if (!open_objects.back().insert(key).second) duplicate = key;
    }
    return true;
  };
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text, callback);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(file, line_col(text, byte), "invalid JSON: " + strip_nlohmann_prefix(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // Number overflow (1e999): locate the literal for the message.
    std::string msg = strip_nlohmann_prefix(e.what());
    std::string where;
    if (auto a = msg.find('\''), b = msg.rfind('\''); a != std::string::npos && b > a) {
      if (auto pos = text.find(msg.substr(a + 1, b - a - 1)); pos != std::string::npos) where = line_col(text, pos);
    }
    throw InputError(file, where, msg + "; expected a finite number");
  }
  if (!duplicate.empty())
    throw InputError(file, "", "duplicate key '" + duplicate + "'; expected each key once per object");
  return doc;
}

std::string json_pointer(const std::vector<std::string>& tokens) {
  if (tokens.empty()) return "/";
  std::string out;
  for (const auto& t : tokens) {
    out += '/';
    for (char c : t) {
      if (c == '~')
        out += "~0";
      else if (c == '/')
        out += "~1";
      else
        out += c;
    }
  }
  return out;
}

}  // namespace edi::engine
