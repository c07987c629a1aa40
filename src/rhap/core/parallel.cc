#include "rhap/core/parallel.h"

#include <string>

#include "rhap/core/error.h"
#ifdef _OPENMP
#include <omp.h>
#endif

namespace rhap {

int num_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void set_num_threads(int n) {
  check(n >= 1, "set_num_threads", "thread count must be >= 1, got " + std::to_string(n));
#ifdef _OPENMP
  omp_set_num_threads(n);
#endif
}

}  // namespace rhap
