#include "core/fault_injection.hpp"

#include <cstdlib>
#include <string>

namespace hvisim {

bool fault_requested(std::string_view fault, std::int64_t step) {
  const char* value = std::getenv("HVISIM_FAULT_INJECT");
  if (value == nullptr) return false;
  const std::string_view spec(value);
  const std::size_t at = spec.find('@');
  if (at == std::string_view::npos || spec.substr(0, at) != fault) return false;
  return std::strtoll(std::string(spec.substr(at + 1)).c_str(), nullptr, 10) == step;
}

}  // namespace hvisim
