#pragma once
// Which BLAS CHOLMOD's supernodal factorisation runs on. Debian's default reference BLAS is much
// slower than OpenBLAS (NOTES-deps.md), so the benchmark and `vca solve -v` report it.
#include <string>

namespace vca::solver {

/// "OpenBLAS <config>" if OpenBLAS is the BLAS loaded in this process, else "reference or unknown".
std::string blas_description();
/// True if OpenBLAS is the BLAS in use.
bool blas_is_openblas();
/// Limit OpenBLAS to @p n threads (no effect with another BLAS). A sweep that runs one solve per
/// core calls this with 1 so that BLAS threads do not oversubscribe the cores.
void set_blas_threads(int n);

}  // namespace vca::solver
