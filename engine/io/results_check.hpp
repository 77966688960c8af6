#pragma once
// The read-only checks a results file passes before this process trusts it
// (summary, export, merge's shards, run --resume), and the same checks run
// in a child process (isolated_check.hpp), where a file that crashes libhdf5
// is refused as damaged instead of ending the process.
#include <string>

namespace isac::io {

// What ResultsReader checks on open (the raw structures, manifest, every
// dataset's shape, flags, statuses, history lengths), the provenance, and
// every object header and chunk index of the file: all the metadata a
// reader goes on to use, and none of the rows. Throws ResultsFileError.
void check_results_in_process(const std::string& path);

// check_results_in_process in a child, with limits scaled to the file's
// size. Throws ResultsFileError("<path>: is damaged: ...") if the child is
// killed by a signal or runs out of its limits, and its refusal otherwise.
void check_results_isolated(const std::string& path);

}  // namespace isac::io
