#pragma once
// Thread control for OpenMP kernels. Every kernel in rhap gives the same result for any thread
// count: work is split over independent lines/blocks and never reduced in a thread-dependent order.
namespace rhap {

// Number of threads OpenMP regions use (1 when built without OpenMP).
int num_threads();
// Sets the thread count for subsequent OpenMP regions; n >= 1.
void set_num_threads(int n);

// RAII: sets the thread count for a scope and restores the previous one.
class ScopedThreads {
 public:
  explicit ScopedThreads(int n) : previous_(num_threads()) { set_num_threads(n); }
  ~ScopedThreads() { set_num_threads(previous_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int previous_;
};

}  // namespace rhap
