// sculptkit-bench: Google Benchmark entry point. Each module registers its benchmarks in
// bench/bench_<module>.cpp; sizes are 10k–500k vertices, naive baselines run in the same binary.
#include <benchmark/benchmark.h>

#include <iostream>

#include "core/numerics/blas_info.h"

int main(int argc, char** argv) {
  std::cerr << "BLAS: " << sk::loaded_blas_description() << '\n';
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
