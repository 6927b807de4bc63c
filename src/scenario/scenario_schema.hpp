// The sections of a scenario file and the keys each one allows.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace hvisim {

struct SectionSchema {
  std::string_view name;    // "projectile"
  bool is_array_of_tables;  // [[plate]]
  bool is_required;
  bool accepts_any_key;  // [derived]: written by hvisim for information, ignored on input
  std::span<const std::string_view> keys;
};

std::span<const SectionSchema> scenario_sections();

// nullptr if there is no such section.
const SectionSchema* find_section(std::string_view name);

// "[projectile]" or "[[plate]]".
std::string section_header(const SectionSchema& section);

// Names of all sections, for suggestions.
std::span<const std::string_view> section_names();

// "a, b, c".
std::string join_names(std::span<const std::string_view> names);

}  // namespace hvisim
