#pragma once
// Long C++ work called from Python: it runs in a worker thread with the GIL released, while
// the calling thread waits in slices of kSlice and between them takes the GIL and lets Python
// run its signal handlers. On Ctrl-C (PyErr_CheckSignals fails: KeyboardInterrupt is set) the
// work's interrupt flag is set, the worker joined and the KeyboardInterrupt raised. The
// work's own exceptions are rethrown in the calling thread. The work must not touch Python.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>

namespace mg::python {

inline constexpr std::chrono::milliseconds kSlice{50};

// `work(const std::atomic<bool>& interrupt)`; returns what it returns.
template <class Work>
auto run_interruptible(Work&& work) {
  using R = std::invoke_result_t<Work&, const std::atomic<bool>&>;
  using Stored = std::conditional_t<std::is_void_v<R>, bool, R>;
  std::atomic<bool> interrupt{false};
  std::optional<Stored> result;
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread worker([&] {
    try {
      if constexpr (std::is_void_v<R>) work(interrupt), result.emplace(true);
      else result.emplace(work(interrupt));
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard lock(m);
    done = true;
    cv.notify_all();
  });
  for (;;) {
    {
      pybind11::gil_scoped_release release;
      std::unique_lock lock(m);
      if (cv.wait_for(lock, kSlice, [&] { return done; })) break;
    }
    if (PyErr_CheckSignals() != 0) {
      interrupt = true;
      {
        pybind11::gil_scoped_release release;
        worker.join();
      }
      throw pybind11::error_already_set();
    }
  }
  worker.join();
  if (error) std::rethrow_exception(error);
  if constexpr (!std::is_void_v<R>) return std::move(*result);
}

}  // namespace mg::python
