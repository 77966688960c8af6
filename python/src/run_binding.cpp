// isac._core.run: `isac run` in-process. The sweep runs on its own thread
// with the GIL released while the calling (main) thread polls for Python's
// signals: Python's SIGINT handler only sets a flag, and KeyboardInterrupt
// can only be raised by the main thread holding the GIL. On one, the
// engine's stop flag ends the sweep between jobs, exactly as SIGINT does to
// the command line, and the KeyboardInterrupt is re-raised once the file is
// closed with every finished job in it. The engine's messages (progress,
// warnings, the closing line) are collected and written to Python's
// sys.stderr by the main thread, so that a notebook shows them: its
// sys.stderr is the kernel's stream, not file descriptor 2.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <utility>

#include <pybind11/stl.h>

#include "engine/run/run_job_file.hpp"
#include "python/src/bindings.hpp"

namespace isac::python {

namespace py = pybind11;

namespace {

// How often the main thread looks for a pending signal: short enough that
// Ctrl-C feels immediate, long enough to cost nothing.
constexpr std::chrono::milliseconds kSignalPoll{50};

// What the sweep's threads write, held until the main thread takes it.
class MessageBuffer final : public std::streambuf {
 public:
  std::string take() {
    const std::lock_guard lock(mutex_);
    return std::exchange(text_, {});
  }

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const std::lock_guard lock(mutex_);
    text_.push_back(traits_type::to_char_type(c));
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::lock_guard lock(mutex_);
    text_.append(s, static_cast<std::size_t>(n));
    return n;
  }

 private:
  std::mutex mutex_;
  std::string text_;
};

// Writes text to sys.stderr. Ctrl-C may arrive while Python runs the
// stream's write (its handler raises there): that KeyboardInterrupt is
// returned, to be treated as a signal is. A stream that fails otherwise
// (closed, say) loses the text and does not stop the sweep.
std::optional<py::error_already_set> write_to_python_stderr(const std::string& text) {
  if (text.empty()) return std::nullopt;
  try {
    const py::object err = py::module_::import("sys").attr("stderr");
    if (err.is_none()) return std::nullopt;
    err.attr("write")(text);
    err.attr("flush")();
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_KeyboardInterrupt)) return std::move(e);
  }
  return std::nullopt;
}

// A terminal, or a Jupyter kernel (whose front end redraws a line on '\r'),
// gets the progress line redrawn in place; anything else a line every few
// seconds.
bool redraws_in_place() {
  const py::object err = py::module_::import("sys").attr("stderr");
  if (err.is_none()) return false;
  if (py::module_::import("sys").attr("modules").contains("ipykernel")) return true;
  try {
    return err.attr("isatty")().cast<bool>();
  } catch (const py::error_already_set&) {
    return false;
  }
}

run::RunReport run_polling_signals(const run::RunRequest& request, bool progress) {
  std::atomic<bool> stop{false};
  MessageBuffer buffer;
  std::ostream messages(&buffer);
  const run::RunHooks hooks{&messages, progress && redraws_in_place(), &stop};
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
    std::optional<py::error_already_set> raised = write_to_python_stderr(buffer.take());
    if (done) break;
    if (!raised && PyErr_CheckSignals() != 0) raised.emplace();
    if (raised) {
      // Keep the first exception (KeyboardInterrupt, or whatever a handler
      // or the stream raised) and let the sweep stop and close its file first.
      if (!signal_error) signal_error = std::move(raised);
      PyErr_Clear();
      stop = true;
    }
  }
  {
    const py::gil_scoped_release release;
    worker.join();
  }
  std::optional<py::error_already_set> raised = write_to_python_stderr(buffer.take());
  if (!signal_error) signal_error = std::move(raised);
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
