cmake_minimum_required(VERSION 3.25)
project(sculptkit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SK_WERROR "Treat warnings as errors (CI)" OFF)
option(SK_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(SK_BUILD_GUI "Build the OpenGL app" ON)
option(SK_BUILD_BENCH "Build the benchmarks" ON)
option(SK_BUILD_FUZZERS "Build libFuzzer harnesses (needs clang)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra)
if(SK_WERROR)
  add_compile_options(-Werror)
endif()
if(SK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(third_party)
find_package(Threads REQUIRED)

# ---- core: geometry, IO, solvers. No OpenGL, no UI. ----
# Every include is rooted at the project: #include "core/mesh/mesh.h", "app/ui/live_tool.h".
file(GLOB_RECURSE SK_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp)
add_library(sculptkit_core STATIC ${SK_CORE_SOURCES})
target_include_directories(sculptkit_core PUBLIC ${CMAKE_SOURCE_DIR})
find_package(draco REQUIRED)  # KHR_draco_mesh_compression input (Debian: libdraco-dev)
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression input (Debian: libmeshoptimizer-dev)
target_link_libraries(sculptkit_core PUBLIC sk::eigen sk::openmesh sk::tinygltf sk::cholmod Threads::Threads ${CMAKE_DL_LIBS})
target_link_libraries(sculptkit_core PRIVATE draco::draco meshoptimizer::meshoptimizer)

# ---- UI logic without a window (document, tools, undo, dialogs): testable headless ----
file(GLOB SK_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/ui/*.cpp)
add_library(sculptkit_ui STATIC ${SK_UI_SOURCES})
target_link_libraries(sculptkit_ui PUBLIC sculptkit_core)

# ---- what both programs share (argument parsing; the transfer report, also for Python) ----
file(GLOB SK_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/common/*.cpp)
add_library(sculptkit_common STATIC ${SK_COMMON_SOURCES})
target_link_libraries(sculptkit_common PUBLIC sculptkit_core)
target_include_directories(sculptkit_common PUBLIC ${CMAKE_SOURCE_DIR})

# ---- batch tool: links only the core ----
file(GLOB SK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/cli/*.cpp)
add_executable(sculptkit-cli ${SK_CLI_SOURCES})
target_link_libraries(sculptkit-cli PRIVATE sculptkit_core sculptkit_common)

# ---- Python module `sculptkit` and the Blender add-on (need pybind11) ----
add_subdirectory(app/python)
# The USD helper process of core/io/usd_bridge.cpp: the Python with usd-core, and its script.
set(SK_USD_PYTHON ${Python_EXECUTABLE})
if(NOT SK_USD_PYTHON)
  set(SK_USD_PYTHON python3)
endif()
set_property(SOURCE core/io/usd_bridge.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  SK_USD_PYTHON="${SK_USD_PYTHON}"
  SK_USD_HELPER="${CMAKE_SOURCE_DIR}/app/python/sculptkit/usd_helper.py")
add_subdirectory(app/blender)

if(SK_BUILD_GUI)
  file(GLOB SK_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.cpp)
  add_library(sculptkit_render STATIC ${SK_RENDER_SOURCES})
  target_link_libraries(sculptkit_render PUBLIC sculptkit_core sk::opengl sk::glm)
  target_compile_definitions(sculptkit_render PUBLIC SK_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")

  file(GLOB SK_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/gui/*.cpp)
  add_executable(sculptkit ${SK_GUI_SOURCES})
  target_link_libraries(sculptkit PRIVATE sculptkit_ui sculptkit_render sculptkit_common sk::imgui_glfw_gl3)
endif()

# Reference implementations that tests and benchmarks compare against; not part of the product.
file(GLOB SK_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/support/baselines/*.cpp)
list(FILTER SK_BASELINE_SOURCES EXCLUDE REGEX "/test_[^/]*\\.cpp$")
add_library(sk_baselines STATIC ${SK_BASELINE_SOURCES})
target_link_libraries(sk_baselines PUBLIC sculptkit_core)

if(SK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB SK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_executable(sculptkit-bench ${SK_BENCH_SOURCES})
  target_link_libraries(sculptkit-bench PRIVATE sculptkit_ui sk_baselines benchmark::benchmark)
  target_compile_definitions(sculptkit-bench PRIVATE
    SK_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
endif()

enable_testing()
add_subdirectory(tests)
if(SK_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
