# Hardening tests (issue 7) run sculptkit-cli, so it must be built before them.
foreach(test_target test_bad_input test_atomic_file test_numerical_safety)
  if(TARGET ${test_target})
    add_dependencies(${test_target} sculptkit-cli)
  endif()
endforeach()
