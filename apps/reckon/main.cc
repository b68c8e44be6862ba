// reckon: the command line. Every analysis command takes --json and then
// prints exactly one JSON document on stdout; errors are one line on stderr
// and a non-zero exit.
#include <csignal>
#include <exception>
#include <iostream>
#include <string>

#include "cli_common.h"
#include "commands.h"
#include "common/error_line.h"
#include "common/option_checks.h"
#include "common/output_file.h"
#include "lti/blas_threads.h"

int main(int argc, char** argv) {
  reckon::lti::use_single_threaded_blas();  // parallelism is over runs and points
  CLI::App app{"reckon: predict, compensate and measure the effect of time delay on piloted aircraft"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "reckon 0.1.0");
  reckon::cli::register_model_commands(app);
  reckon::cli::register_lti_commands(app);
  reckon::cli::register_link_commands(app);
  reckon::cli::register_stats_commands(app);
  reckon::cli::register_design_commands(app);
  reckon::cli::register_hq_commands(app);
  reckon::cli::register_sim_commands(app);
  reckon::cli::register_link_study_commands(app);
  reckon::cli::register_record_commands(app);
  reckon::cli::register_identify_commands(app);
  reckon::cli::register_study_commands(app);
  reckon::cli::register_reproduce_all_command(app);
  reckon::check_every_option(app, reckon::cli::option_ranges());
  // A closed pipe on stdout is a write error reported on the error line
  // (finish_standard_output), not a silent death by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    app.parse(argc, argv);
    reckon::finish_standard_output();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // A usage error (unknown option, unconvertible value, excluded
    // combination) is invalid input: exit 2 like every other, not CLI11's own.
    return reckon::report_usage_error("reckon", e.what());
  } catch (...) {
    // The library names its own fields; the line names the flag (cli_common.h).
    return reckon::report_error("reckon", std::current_exception(), reckon::cli::flag_for_field);
  }
  return 0;
}
