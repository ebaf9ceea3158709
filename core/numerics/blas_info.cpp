#include "core/numerics/blas_info.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>

#include <fstream>
#include <string>

namespace sk {
namespace {

// Path of the shared object that defines the Fortran dgemm_ symbol CHOLMOD calls.
std::string dgemm_library_path() {
  void* symbol = dlsym(RTLD_DEFAULT, "dgemm_");
  Dl_info info{};
  if (!symbol || !dladdr(symbol, &info) || !info.dli_fname) return "";
  char resolved[PATH_MAX];
  if (realpath(info.dli_fname, resolved)) return resolved;
  return info.dli_fname;
}

std::string openblas_config() {
  using ConfigFn = char* (*)();
  auto fn = reinterpret_cast<ConfigFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  return fn ? std::string(fn()) : "";
}

}  // namespace

void set_blas_threads(int threads) {
  using SetThreadsFn = void (*)(int);
  auto fn = reinterpret_cast<SetThreadsFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (fn) fn(threads);
}

bool optimized_blas_loaded() {
  const std::string path = dgemm_library_path();
  return path.find("openblas") != std::string::npos || path.find("blis") != std::string::npos ||
         path.find("mkl") != std::string::npos;
}

std::string loaded_blas_description() {
  const std::string path = dgemm_library_path();
  if (path.empty()) return "no BLAS loaded";
  const std::string config = openblas_config();
  if (!config.empty()) return "OpenBLAS (" + config + ") — " + path;
  if (optimized_blas_loaded()) return "optimised BLAS — " + path;
  return "reference BLAS (slow; install libopenblas0-pthread) — " + path;
}

}  // namespace sk
