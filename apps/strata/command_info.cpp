#include "apps/strata/commands.hpp"
namespace strata::cli {
void add_info_command(CLI::App&) {}
void add_generate_command(CLI::App&) {}
void add_convert_command(CLI::App&) {}
}
