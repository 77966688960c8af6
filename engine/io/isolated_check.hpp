#pragma once
// A check of an untrusted file run in a fork()ed child under resource limits,
// before the process opens the file itself. libhdf5 1.10 still crashes (a
// null read decoding a shared message) or asks for a terabyte (its metadata
// cache) on some damaged files, below every check isac can make on the raw
// bytes; in a child, such a crash or allocation becomes a one-line refusal
// instead of the end of the process.
//
// The child inherits the parent's address space, HDF5 state included: it
// leaves with _exit, so that neither HDF5's atexit handlers (which would
// close and flush files the parent owns) nor stdio buffers run twice. Only
// the forking thread exists in the child, so the check must not need other
// threads (OpenMP's pool, say) nor a lock another thread may hold; a child
// that blocks is killed at the wall-time limit.
#include <cstdint>
#include <functional>
#include <string>

namespace isac::io {

struct IsolationLimits {
  std::uint64_t memory_bytes = 0;  // address space the child may add to what it inherits
  unsigned cpu_seconds = 0;
  unsigned wall_seconds = 0;
};

// The limits for checking a file of `file_bytes`: what reading its metadata
// and the validated columns can need, with room to spare (the largest
// legitimate files are over 1 GiB), far below the terabyte a damaged size
// can ask for.
IsolationLimits limits_for_file(std::uint64_t file_bytes);

// Runs `check` in a child with core dumps off, the limits above and its
// standard streams on /dev/null. Returns if it returned. If it threw
// std::invalid_argument, throws one with the same message (a ResultsFileError
// if the message starts with "<path>: ");
// another exception, std::runtime_error with its message (what the process
// would have reported had it run the check itself). If the child was killed
// by a signal, ran out of memory or time, or ended without a verdict, throws
// ResultsFileError("<path>: is damaged: ...").
void run_isolated(const std::string& path, const IsolationLimits& limits,
                  const std::function<void()>& check);

}  // namespace isac::io
