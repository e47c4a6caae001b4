#include <vca/solver/blas_info.hpp>

#include <dlfcn.h>

namespace vca::solver {

// OpenBLAS exports openblas_get_config / openblas_set_num_threads; CHOLMOD links libblas.so.3,
// which Debian's alternatives point at OpenBLAS when libopenblas is installed. Looking the symbols
// up at run time tells which library the dynamic linker actually bound.
namespace {
void* lookup(const char* name) { return dlsym(RTLD_DEFAULT, name); }
}  // namespace

bool blas_is_openblas() { return lookup("openblas_get_config") != nullptr; }

std::string blas_description() {
  using Fn = char* (*)();
  if (void* f = lookup("openblas_get_config")) return reinterpret_cast<Fn>(f)();  // "OpenBLAS 0.3.21 ..."
  return "reference or unknown BLAS";
}

void set_blas_threads(int n) {
  using Fn = void (*)(int);
  if (void* f = lookup("openblas_set_num_threads")) reinterpret_cast<Fn>(f)(n);
}

}  // namespace vca::solver
