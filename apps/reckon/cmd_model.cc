#include "commands.h"
namespace reckon::cli {
void register_model_commands(CLI::App&) {}
}  // namespace reckon::cli
