# Benchmark smoke run (label "bench"): the smallest size of every benchmark family must run to
# completion in CI. Speed itself is measured by hand with sculptkit-bench (see the README).
if(TARGET sculptkit-bench)
  add_test(NAME bench_smoke
    COMMAND sculptkit-bench
      "--benchmark_filter=^(Pick/Cast/10000|Select/Dab/10000|Relax/Iterations20/10000/real_time|Bandage/SolveOnly/1000/.*|Bandage/Dab/sculptkit/1000/.*|Bandage/KeepVolume/1000/.*|Transfer/Factor/26719/real_time|Live/(Bandage|Relax)Stroke/26719/.*|Pose/Skin/26719/real_time|Document/Open/106117/3/real_time)$"
      --benchmark_min_time=0.01)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 900
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED|error:")
endif()
