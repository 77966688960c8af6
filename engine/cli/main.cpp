// `isac`: the command-line front end. Subcommands live in *_command.cpp.
//
// Exit codes: 0 success, 2 bad input (flags, job files, SDPA, JSON), 1 an
// internal failure. Every library reports bad input by throwing an exception
// derived from std::invalid_argument whose what() is one line naming the file,
// key or line; main turns it into "isac: error: ..." and exit code 2.
#include <iostream>
#include <stdexcept>

#include "engine/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"isac: multi-UAV integrated sensing and communication engine"};
  app.set_version_flag("--version", std::string("isac ") + ISAC_VERSION);
  app.require_subcommand(1);
  isac::cli::add_eval_command(app);
  isac::cli::add_rl_command(app);
  isac::cli::add_sdp_command(app);
  isac::cli::add_bf_command(app);
  isac::cli::add_run_command(app);
  isac::cli::add_summary_command(app);
  isac::cli::add_export_command(app);
  isac::cli::add_merge_command(app);
  isac::cli::add_validate_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a command's own exit code (e.g. 130)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    std::cerr << "isac: error: " << e.what() << " (see isac --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "isac: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "isac: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
