#include "commands.h"
namespace reckon::cli {
void register_lti_commands(CLI::App&) {}
}  // namespace reckon::cli
