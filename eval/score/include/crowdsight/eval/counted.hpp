// A count with its noun in the right number ("1 seed", "3 seeds"), for every log line and caption.
#pragma once

#include <concepts>
#include <string>
#include <string_view>

namespace crowdsight::eval {

/// std::to_string(n) + " " + (n == 1 ? one : many). `one` / `many` may carry a verb that agrees with the
/// count ("more was" / "more were").
template <std::integral N>
std::string counted(N n, std::string_view one, std::string_view many) {
  std::string s = std::to_string(n);
  s += ' ';
  s += n == 1 ? one : many;
  return s;
}

}  // namespace crowdsight::eval
