// Starting worker threads where the system may refuse: std::thread throws std::system_error
// (EAGAIN) at the limit of processes and threads of the user (RLIMIT_NPROC, `ulimit -u`) or
// when no memory is left for a stack, and std::bad_alloc for its state. startThreads starts
// as many as it can and says which one could not start and why; the caller decides between
// fewer workers and stopping. The threads already started are joined by the destructor, so
// an exception never leaves a joinable std::thread behind (that is std::terminate).
#pragma once

#include <new>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace amos {

class StartedThreads {
 public:
  StartedThreads() = default;
  StartedThreads(StartedThreads&&) = default;
  StartedThreads& operator=(StartedThreads&&) = delete;
  ~StartedThreads() { join(); }

  int started() const { return static_cast<int>(threads_.size()); }
  // "cannot start worker thread 3 of 8: Resource temporarily unavailable", or empty.
  const std::string& failure() const { return failure_; }
  void join() {
    for (std::thread& t : threads_)
      if (t.joinable()) t.join();
  }

  // Starts n threads running fn() (fewer if the system refuses one; no more are tried then).
  template <class F>
  static StartedThreads start(int n, const F& fn, const char* what) {
    StartedThreads s;
    s.threads_.reserve(static_cast<size_t>(n > 0 ? n : 0));
    for (int i = 0; i < n; ++i) {
      const char* cause = nullptr;
      std::error_code code;
      try {
        s.threads_.emplace_back(fn);
        continue;
      } catch (const std::system_error& e) {
        code = e.code();
      } catch (const std::bad_alloc&) {
        cause = "out of memory";
      }
      s.failure_ = std::string("cannot start ") + what + " " + std::to_string(i + 1) + " of " + std::to_string(n) + ": " +
                   (cause ? std::string(cause) : code.message());
      break;
    }
    return s;
  }

 private:
  std::vector<std::thread> threads_;
  std::string failure_;
};

template <class F>
StartedThreads startThreads(int n, const F& fn, const char* what = "worker thread") {
  return StartedThreads::start(n, fn, what);
}

}  // namespace amos
