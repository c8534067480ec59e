#include "core/error.hpp"

namespace strata {
namespace {

std::string render(const SourceLocation& where, const std::string& message) {
  std::string out = where.file;
  if (where.line) out += fmt::format(":{}", *where.line);
  if (where.byte) out += fmt::format(": byte {}", *where.byte);
  return out + ": " + message;
}

}  // namespace

Error::Error(std::string message) : std::runtime_error(message), message_(std::move(message)) {}

Error::Error(SourceLocation where, std::string message)
    : std::runtime_error(render(where, message)), message_(std::move(message)), where_(std::move(where)) {}

}  // namespace strata
