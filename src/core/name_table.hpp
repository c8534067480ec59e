// NameTable: the one table of names an enum has, so that printing a value and reading it
// back (a command-line flag, a scene key, a JSON report) cannot disagree, and every list of
// choices in a message or a --help text comes from the same place.
//
//   inline constexpr NameTable<FrameMode, 3> kFrameModeNames{{{
//       {FrameMode::Auto, "auto"}, {FrameMode::SortLast, "sort-last"}, {FrameMode::SortMiddle, "sort-middle"}}}};
//   kFrameModeNames.name(FrameMode::SortLast)       // "sort-last"
//   kFrameModeNames.find("sort-middle")             // FrameMode::SortMiddle (nullopt for others)
//   kFrameModeNames.parse(text, "--mode")           // or Error "--mode: 'x' is not one of auto, ..."
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace strata {

template <class Enum, std::size_t N>
struct NameTable {
  std::array<std::pair<Enum, std::string_view>, N> entries;

  /// The value's name ("?" for a value the table lacks, which is a bug).
  constexpr std::string_view name(Enum value) const {
    for (const auto& [v, n] : entries)
      if (v == value) return n;
    return "?";
  }
  /// The value named `text`, if any.
  constexpr std::optional<Enum> find(std::string_view text) const {
    for (const auto& [v, n] : entries)
      if (n == text) return v;
    return std::nullopt;
  }
  /// The value named `text`; otherwise strata::Error "<what>: 'text' is not one of a, b, c".
  Enum parse(std::string_view text, std::string_view what) const {
    if (const auto v = find(text)) return *v;
    fail("{}: '{}' is not one of {}", what, text, list());
  }
  /// Every name, in the table's order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [v, n] : entries) out.emplace_back(n);
    return out;
  }
  /// "a, b, c".
  std::string list() const {
    std::string out;
    for (const auto& [v, n] : entries) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
  }
};

}  // namespace strata
