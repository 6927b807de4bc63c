// UTF-8 checks for text that must become a TOML string (TOML strings are UTF-8; paths need not be).
#pragma once

#include <string>
#include <string_view>

namespace hvisim::utf8 {

// Whether text is well-formed UTF-8: no stray continuation bytes, overlong forms, surrogates (U+D800 to
// U+DFFF) or code points above U+10FFFF.
bool is_valid(std::string_view text);

// text with every byte that is not part of a well-formed sequence replaced by U+FFFD.
std::string with_invalid_replaced(std::string_view text);

}  // namespace hvisim::utf8
