// isac._core.run: `isac run` in-process. The sweep runs on its own thread
// with the GIL released while the calling (main) thread polls for Python's
// signals: Python's SIGINT handler only sets a flag, and KeyboardInterrupt
// can only be raised by the main thread holding the GIL. On one, the
// engine's stop flag ends the sweep between jobs, exactly as SIGINT does to
// the command line, and the KeyboardInterrupt is re-raised once the file is
// closed with every finished job in it.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <pybind11/stl.h>

#include "engine/run/run_job_file.hpp"
#include "python/src/bindings.hpp"

namespace isac::python {

namespace py = pybind11;

namespace {

// How often the main thread looks for a pending signal: short enough that
// Ctrl-C feels immediate, long enough to cost nothing.
constexpr std::chrono::milliseconds kSignalPoll{50};

run::RunReport run_polling_signals(const run::RunRequest& request, bool progress) {
  std::atomic<bool> stop{false};
  const run::RunHooks hooks{&std::cerr, progress && isatty(STDERR_FILENO) != 0, &stop};
  std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  run::RunReport report;
  std::exception_ptr error;

  std::thread worker([&] {
    try {
      report = run::run_job_file(request, hooks);
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    finished = true;
    finished_cv.notify_all();
  });

  std::optional<py::error_already_set> signal_error;
  for (;;) {
    bool done = false;
    {
      const py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      done = finished_cv.wait_for(lock, kSignalPoll, [&] { return finished; });
    }
    if (done) break;
    if (PyErr_CheckSignals() != 0) {
      // Keep the first exception (KeyboardInterrupt, or whatever a handler
      // raised) and let the sweep stop and close its file first.
      if (!signal_error) signal_error.emplace();
      PyErr_Clear();
      stop = true;
    }
  }
  {
    const py::gil_scoped_release release;
    worker.join();
  }
  if (signal_error) throw *signal_error;
  if (error) std::rethrow_exception(error);
  return report;
}

py::dict run(const std::string& job_file, std::optional<std::string> job_text,
             const std::string& output, int threads, bool resume, bool force, bool progress,
             std::optional<std::string> shard, bool strict) {
  run::RunRequest request;
  request.job_file = job_file;
  request.job_text = std::move(job_text);
  request.output = output;
  request.threads = threads;
  request.resume = resume;
  request.force = force;
  request.quiet = !progress;
  request.strict = strict;
  request.shard = std::move(shard);
  const run::RunReport report = run_polling_signals(request, progress);
  py::dict out;
  out["completed"] = report.stats.completed;
  out["already_done"] = report.already;
  out["owned"] = report.owned;
  out["seconds"] = report.stats.seconds;
  out["interrupted"] = report.stats.interrupted;
  return out;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("job_file"), py::arg("job_text"), py::arg("output"),
        py::arg("threads") = 0, py::arg("resume") = false, py::arg("force") = false,
        py::arg("progress") = true, py::arg("shard") = std::nullopt, py::arg("strict") = false,
        "Runs a job file (read from job_file, or job_text named job_file) into output, "
        "as `isac run`; raises KeyboardInterrupt after a stop, the finished jobs kept.");
}

}  // namespace isac::python
