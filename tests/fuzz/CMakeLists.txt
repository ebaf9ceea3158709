# libFuzzer harnesses (clang only): fuzz_obj, fuzz_gltf, fuzz_selection.
# The core is compiled a second time here with coverage + ASan + UBSan instrumentation, so the
# regular targets of this build tree stay uninstrumented. tinygltf is compiled from the system
# header as well (Debian ships it as an uninstrumented shared library, which would hide its JSON
# and accessor parsing from both the fuzzer's coverage and the sanitizers).
# Run them with scripts/run-fuzzers.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SK_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

set(SK_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

# The core links Debian's libtinygltf; here its implementation is compiled in instead.
set(SK_FUZZ_CORE_SOURCES ${SK_CORE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/tinygltf_impl.cpp)

add_library(sk_core_fuzz STATIC ${SK_FUZZ_CORE_SOURCES})
target_include_directories(sk_core_fuzz PUBLIC ${CMAKE_SOURCE_DIR} /usr/include/stb)
target_compile_options(sk_core_fuzz PUBLIC ${SK_FUZZ_FLAGS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(sk_core_fuzz PUBLIC -fsanitize=address,undefined)
# Same dependencies as sculptkit_core, except that tinygltf is compiled in (above) and its image
# decoder comes from Debian's libstb.
get_target_property(SK_CORE_LIBRARIES sculptkit_core LINK_LIBRARIES)
list(REMOVE_ITEM SK_CORE_LIBRARIES sk::tinygltf)
target_link_libraries(sk_core_fuzz PUBLIC ${SK_CORE_LIBRARIES} stb)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/tinygltf_impl.cpp PROPERTIES
                            COMPILE_OPTIONS "-w")

foreach(harness fuzz_obj fuzz_gltf fuzz_selection)
  add_executable(${harness} ${harness}.cpp fuzz_support.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${harness} PRIVATE sk_core_fuzz)
endforeach()
