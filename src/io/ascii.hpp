// Character classes of the text formats, without <cctype>'s locale.
#pragma once

namespace strata::io {

/// What isspace() is in the C locale: space, \n, \r, \t, \f, \v.
constexpr bool is_ascii_space(char c) {
  return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v';
}

}  // namespace strata::io
