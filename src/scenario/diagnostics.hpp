// Collects the error messages of one scenario load, each prefixed with where the problem is:
// "file.toml:12:9: ", or "--set key=value: " for a value that came from the command line.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace hvisim {

class Diagnostics {
 public:
  explicit Diagnostics(std::string source_name);

  // Marks key_path ("projectile.speed", "plate[1].gap") as set by the override override_text.
  void note_override(const std::string& key_path, const std::string& override_text);

  // "where: message", where is the override that set key_path if any, else the file position
  // (or just the file, for a region without a position).
  void error_at(std::string_view key_path, const toml::source_region& where, std::string_view message);

  // "where: key_path = value: message".
  void value_error(std::string_view key_path, const toml::node& value, std::string_view message);

  // "file: message".
  void file_error(std::string_view message);

  // value_error() for the value at key_path in root, or file_error() naming key_path if it is absent.
  void key_error(const toml::table& root, const std::string& key_path, std::string_view message);

  // "--set text: message".
  void override_error(std::string_view override_text, std::string_view message);

  bool has_errors() const { return !messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  // The override that set key_path or the value it is an element of ("projectile.size[1]"), if any.
  const std::string* override_setting(std::string_view key_path) const;

  std::string source_name_;
  std::map<std::string, std::string> override_text_by_key_;
  std::vector<std::string> messages_;
};

// A TOML value as it would be written in the file: "5 mm" with quotes, 12, true, [1, 2].
std::string toml_value_text(const toml::node& value);

// "a string", "an integer", "a float", "a boolean", "an array", "a table", ...
std::string_view toml_type_name(const toml::node& value);

}  // namespace hvisim
