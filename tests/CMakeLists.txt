# One test executable per module; test paths mirror the module paths:
# core/<area>/<module>.h → tests/<area>/test_<module>.cpp → test_<module>, app/ui → tests/ui,
# the CLI → tests/cli. test_ui_*.cpp link the headless UI library as well.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE SK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(FILTER SK_TEST_SOURCES EXCLUDE REGEX "/fuzz/")
file(GLOB SK_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(sk_test_support STATIC ${SK_TEST_SUPPORT})
target_link_libraries(sk_test_support PUBLIC sculptkit_core sk_baselines GTest::gtest)
target_compile_definitions(sk_test_support PUBLIC
  SK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SK_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data"
  SK_CLI_PATH="$<TARGET_FILE:sculptkit-cli>")
# Tests run the CLI through SK_CLI_PATH, so it is built before anything that links the support.
add_dependencies(sk_test_support sculptkit-cli)

foreach(src ${SK_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sk_test_support GTest::gtest_main)
  if(name MATCHES "^test_ui_")
    target_link_libraries(${name} PRIVATE sculptkit_ui)
  endif()
  if(name STREQUAL "test_meshopt")  # compresses its inputs with meshoptimizer's encoder
    target_link_libraries(${name} PRIVATE meshoptimizer::meshoptimizer)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()

# Script-driven tests (Blender round trips, GUI under Xvfb, fuzz smoke runs) register themselves
# from tests/scripts_<area>.cmake (one file per area, each owned by that area). Blender is looked
# up once for all of them.
find_program(SK_BLENDER blender)
set(SK_BLENDER_RUN ${SK_BLENDER} -b --factory-startup --python-exit-code 1 --python)
file(GLOB SK_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts_*.cmake)
foreach(script ${SK_TEST_SCRIPTS})
  include(${script})
endforeach()
