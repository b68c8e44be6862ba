// reckon: the command line. Every analysis command takes --json and then
// prints exactly one JSON document on stdout; errors are one line on stderr
// and a non-zero exit.
#include <exception>
#include <iostream>
#include <string>

#include "cli_common.h"
#include "commands.h"
#include "common/error.h"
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
  reckon::cli::register_study_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // A usage error (unknown option, unconvertible value) is one line too.
    std::cerr << "reckon: error: " << e.what() << "\n";
    return e.get_exit_code();
  } catch (const reckon::InputError& e) {
    // The library names its own fields; the line names the flag (cli_common.h).
    const std::string flag = reckon::cli::flag_for_field(e.field());
    const std::string what = e.what(), head = e.field() + " = ";
    if (flag != e.field() && what.compare(0, head.size(), head) == 0)
      std::cerr << "reckon: error: " << flag << " = " << what.substr(head.size()) << "\n";
    else
      std::cerr << "reckon: error: " << what << "\n";
    return 2;
  } catch (const reckon::NumericalError& e) {
    std::cerr << "reckon: numerical error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "reckon: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
