// Which BLAS library CHOLMOD's supernodal path runs on in this process. The reference BLAS is
// 1.7–2.9× slower on large factors, so front ends print this at startup and in `info`.
#pragma once
#include <string>

namespace sk {

// Inputs: none. Output: e.g. "OpenBLAS 0.3.21 (pthread) — /usr/lib/.../libopenblas.so.0", or
// "reference BLAS — …" when the slow Netlib library is loaded.
std::string loaded_blas_description();

// True when an optimised BLAS (OpenBLAS, BLIS, MKL) is mapped into the process.
bool optimized_blas_loaded();

}  // namespace sk
