// Error messages with file positions for scenario loading.
#include "scenario/diagnostics.hpp"

#include <sstream>

#include <fmt/format.h>

namespace hvisim {

Diagnostics::Diagnostics(std::string source_name) : source_name_(std::move(source_name)) {}

void Diagnostics::note_override(const std::string& key_path, const std::string& override_text) {
  override_text_by_key_[key_path] = override_text;
}

const std::string* Diagnostics::override_setting(std::string_view key_path) const {
  for (const auto& [key, text] : override_text_by_key_) {
    const bool same_key =
        key_path.starts_with(key) && (key_path.size() == key.size() || key_path[key.size()] == '[');
    if (same_key) return &text;
  }
  return nullptr;
}

void Diagnostics::error_at(std::string_view key_path, const toml::source_region& where,
                           std::string_view message) {
  if (const std::string* override_text = override_setting(key_path)) {
    override_error(*override_text, message);
  } else if (where.begin.line == 0) {
    file_error(message);
  } else {
    messages_.push_back(
        fmt::format("{}:{}:{}: {}", source_name_, where.begin.line, where.begin.column, message));
  }
}

void Diagnostics::value_error(std::string_view key_path, const toml::node& value, std::string_view message) {
  error_at(key_path, value.source(), fmt::format("{} = {}: {}", key_path, toml_value_text(value), message));
}

void Diagnostics::file_error(std::string_view message) {
  messages_.push_back(fmt::format("{}: {}", source_name_, message));
}

void Diagnostics::key_error(const toml::table& root, const std::string& key_path, std::string_view message) {
  if (const toml::node* value = root.at_path(key_path).node()) {
    value_error(key_path, *value, message);
  } else {
    file_error(fmt::format("{}: {}", key_path, message));
  }
}

void Diagnostics::override_error(std::string_view override_text, std::string_view message) {
  messages_.push_back(fmt::format("--set {}: {}", override_text, message));
}

std::string toml_value_text(const toml::node& value) {
  if (const auto* text = value.as_string()) return fmt::format("{:?}", text->get());
  if (const auto* number = value.as_floating_point()) return fmt::format("{}", number->get());
  if (const auto* array = value.as_array()) {
    std::string out = "[";
    for (const auto& element : *array) {
      if (out.size() > 1) out += ", ";
      out += toml_value_text(element);
    }
    return out + "]";
  }
  std::ostringstream out;
  value.visit([&out](const auto& concrete) { out << concrete; });
  return out.str();
}

std::string_view toml_type_name(const toml::node& value) {
  switch (value.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time of day";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

}  // namespace hvisim
