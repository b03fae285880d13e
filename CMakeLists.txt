cmake_minimum_required(VERSION 3.25)
project(lodkit VERSION 0.1.7 LANGUAGES C CXX)

# Determinism (issue 2, item 8): the same input and options give bit-identical output, natively and under
# Emscripten. So: IEEE arithmetic only — no fast-math, and no fused multiply-add contraction, which the
# compiler would otherwise apply on some targets and not on others.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-ffp-contract=off -fno-fast-math)
if(NOT EMSCRIPTEN AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # x87 would round intermediates differently from WASM; SSE2 is the x86-64 baseline anyway.
  add_compile_options(-msse2 -mfpmath=sse)
endif()

option(LODKIT_BUILD_TESTS "Build the doctest suites" ON)
option(LODKIT_BUILD_BENCH "Build the benchmark programs" ON)
# Sanitizers for every target, e.g. -DLODKIT_SANITIZE=address,undefined (tools/test.sh runs the C++ suites
# under both; a report fails the test: UBSan halts on its first finding), with LODKIT_ASSERT and libstdc++'s
# assertions on in every library.
set(LODKIT_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(LODKIT_SANITIZE AND NOT EMSCRIPTEN)
  # libstdc++'s checks too (an out-of-range operator[], even &v[0] of an empty vector, aborts).
  add_compile_options(-fsanitize=${LODKIT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=${LODKIT_SANITIZE})
endif()

include(cmake/Dependencies.cmake)

add_subdirectory(core)
foreach(module pipeline engine_integration wasm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(LODKIT_BUILD_TESTS AND NOT EMSCRIPTEN)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LODKIT_BUILD_BENCH AND NOT EMSCRIPTEN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
