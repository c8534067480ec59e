#include "apps/strata/usage_error.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/nearest_names.hpp"

namespace strata::cli {
namespace {

/// The candidate nearest to `given`, if it is near enough to be what was meant (a third of
/// the letters wrong, at least two, or `given` a prefix of it): core/nearest_names.hpp.
std::optional<std::string> nearest(const std::string& given, const std::vector<std::string>& candidates) {
  const std::vector<std::string> near = nearest_names(given, candidates, 1);
  if (near.empty()) return std::nullopt;
  return near.front();
}

/// The subcommands of `app` that can be named.
std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (!sub->get_name().empty()) names.push_back(sub->get_name());
  return names;
}

/// Every option name (--long and -s) of `app` and of the apps above it, whose options reach it.
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* a = &app; a != nullptr; a = a->get_parent())
    for (const CLI::Option* option : a->get_options()) {
      for (const auto& l : option->get_lnames()) names.push_back("--" + l);
      for (const auto& s : option->get_snames()) names.push_back("-" + s);
    }
  return names;
}

bool is_option(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return false;
  return !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');  // -1.5 is a value
}

/// The message CLI11 gives, on one line.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

std::string usage_error(const CLI::App& app, const CLI::Error& error) {
  // The deepest command given, and its name as typed ("generate box: ...").
  const CLI::App* command = &app;
  std::string where;
  while (!command->get_subcommands().empty()) {
    command = command->get_subcommands().front();
    where += (where.empty() ? "" : " ") + command->get_name();
  }
  const std::string prefix = where.empty() ? "" : where + ": ";
  // What was left over says more than CLI11's first complaint ("--values is required" when
  // the user typed --value).
  for (const std::string& arg : app.remaining(true)) {
    if (is_option(arg)) {
      const std::string name = arg.substr(0, arg.find('='));
      const auto near = nearest(name, option_names(*command));
      return fmt::format("{}unknown option '{}'{}", prefix, name,
                         near ? fmt::format("; did you mean '{}'?", *near) : std::string(" (see --help)"));
    }
    const std::vector<std::string> commands = command_names(*command);
    if (!commands.empty()) {
      const auto near = nearest(arg, commands);
      return fmt::format("{}unknown command '{}'; {}", prefix, arg,
                         near ? fmt::format("did you mean '{}'?", *near)
                              : fmt::format("the commands are {}", fmt::join(commands, ", ")));
    }
    return fmt::format("{}unexpected argument '{}'", prefix, arg);
  }
  const std::vector<std::string> commands = command_names(*command);
  if (!commands.empty() && command->get_subcommands().empty() && command->get_require_subcommand_min() > 0)
    return fmt::format("{}a command is required: {}", prefix, fmt::join(commands, ", "));
  // A global option's error is not the command's ("--threads: Value 0 not in range ...").
  const std::string message = one_line(error.what());
  for (const CLI::Option* option : app.get_options())
    for (const auto& l : option->get_lnames())
      if (message.starts_with("--" + l + ":")) return message;
  return prefix + message;
}

}  // namespace strata::cli
