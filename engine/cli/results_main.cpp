// `isac-results`: the whole command set of `isac`, linked with HDF5. `isac`
// executes it for the command lines it does not run itself (results files,
// rl, the full --help listing; main.cpp), with the same argv, so it answers
// exactly as a single program would.
#include <hdf5.h>

#include "engine/cli/cli_app.hpp"
#include "engine/cli/commands.hpp"
#include "engine/cli/stop_signals.hpp"
#include "engine/io/hdf5_error.hpp"

int main(int argc, char** argv) {
  // Held already when `isac` executed this program (the mask survives exec);
  // held again for a direct start.
  isac::cli::hold_stop_signals();
  // Before any other HDF5 call: HDF5's exit handler closes files still open,
  // and on a file whose writes failed (a full disk) that close crashes in
  // H5F__close_cb. Every file is closed by its owner before exit anyway.
  H5dont_atexit();
  // No command may let HDF5 print its error stack: failures are reported as
  // one line each, through exceptions.
  isac::io::silence_hdf5_errors();
  using namespace isac::cli;
  return run_cli(
      argc, argv,
      {add_eval_command, add_rl_command, add_sdp_command, add_bf_command, add_run_command,
       add_summary_command, add_export_command, add_merge_command, add_validate_command});
}
