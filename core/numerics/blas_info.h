// Which BLAS library CHOLMOD's supernodal path runs on in this process. The reference BLAS is
// much slower on large factors, so front ends print this at startup and in `info`.
#pragma once
#include <string>

namespace sk {

// Inputs: none. Output: e.g. "OpenBLAS 0.3.21 (pthread) — /usr/lib/.../libopenblas.so.0", or
// "reference BLAS — …" when the slow Netlib library is loaded.
std::string loaded_blas_description();

// Sets the number of threads of the loaded OpenBLAS (no-op for other BLAS libraries). Interactive
// front ends use 1: the region factorizations are small, and OpenBLAS threads that spin while the
// UI and solver threads hold the cores slow small factors down by an order of magnitude.
void set_blas_threads(int threads);

// True when an optimised BLAS (OpenBLAS, BLIS, MKL) is mapped into the process.
bool optimized_blas_loaded();

}  // namespace sk
