#include "engine/cli/cli_app.hpp"

#include <iostream>
#include <stdexcept>
#include <string>

#include "engine/cli/stop_signals.hpp"

namespace isac::cli {

int run_cli(int argc, char** argv, std::initializer_list<AddCommand> commands) {
  CLI::App app{"isac: multi-UAV integrated sensing and communication engine"};
  app.set_version_flag("--version", std::string("isac ") + ISAC_VERSION);
  app.require_subcommand(1);
  for (const AddCommand add : commands) add(app);
  for (CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() != "run" && command->get_name() != "merge") {
      command->preparse_callback([](std::size_t) { release_stop_signals(); });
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

}  // namespace isac::cli
