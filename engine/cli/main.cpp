// `isac`: the command-line front end. Subcommands live in *_command.cpp.
//
// Exit codes: 0 success, 2 bad input (flags, job files, SDPA, JSON), 1 an
// internal failure. Every library reports bad input by throwing an exception
// derived from std::invalid_argument whose what() is one line naming the file,
// key or line; main turns it into "isac: error: ..." and exit code 2.
#include <iostream>
#include <stdexcept>

#include <hdf5.h>

#include "engine/cli/commands.hpp"
#include "engine/cli/stop_signals.hpp"
#include "engine/io/hdf5_error.hpp"

int main(int argc, char** argv) {
  isac::cli::hold_stop_signals();
  // Before any other HDF5 call: HDF5's exit handler closes files still open,
  // and on a file whose writes failed (a full disk) that close crashes in
  // H5F__close_cb. Every file is closed by its owner before exit anyway.
  H5dont_atexit();
  // No command may let HDF5 print its error stack: failures are reported as
  // one line each, through exceptions.
  isac::io::silence_hdf5_errors();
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
  for (CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() != "run" && command->get_name() != "merge") {
      command->preparse_callback([](std::size_t) { isac::cli::release_stop_signals(); });
    }
  }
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
