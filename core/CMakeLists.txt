# lodkit_core: the wedge mesh, the quadrics, the collapse engine and the error measure.
# C++17, Eigen only, no exceptions; built natively and with em++.
file(GLOB LODKIT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# EIGEN_DONT_VECTORIZE: WASM builds Eigen scalar; natively its SSE2 kernels would round the small solves
# differently in the last bits, and native and WASM results must be identical (issue 2, item 8).
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
endif()

function(lodkit_core_library name asserts)
  add_library(${name} STATIC ${LODKIT_CORE_SOURCES})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE lodkit_eigen)
  if(NOT EMSCRIPTEN)
    target_link_libraries(${name} PUBLIC Threads::Threads)
  endif()
  target_compile_options(${name} PRIVATE -fno-exceptions -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE EIGEN_NO_DEBUG EIGEN_DONT_PARALLELIZE EIGEN_MPL2_ONLY EIGEN_DONT_VECTORIZE
    LODKIT_ASSERTS=${asserts})
endfunction()

# The product's library: assertions in Debug and in sanitized builds (-DLODKIT_SANITIZE=…), where every
# suite that links it (pipeline, C ABI, measure, fuzz corpora) then checks the invariants too.
# lodkit_core_checked: the same sources with every LODKIT_ASSERT on, for the core's test suite (optimized
# like the product, so the suite runs the code that ships, plus its invariant checks), and libstdc++'s own
# checks too: an out-of-range operator[] (even &v[0] of an empty vector) aborts. A sanitized build's
# lodkit_core is already that library (the top level turns libstdc++'s checks on everywhere there), so
# there it is one library under both names, built once.
if(LODKIT_SANITIZE)
  lodkit_core_library(lodkit_core 1)
  if(LODKIT_BUILD_TESTS)
    add_library(lodkit_core_checked ALIAS lodkit_core)
  endif()
else()
  lodkit_core_library(lodkit_core $<IF:$<CONFIG:Debug>,1,0>)
  if(LODKIT_BUILD_TESTS AND NOT EMSCRIPTEN)
    lodkit_core_library(lodkit_core_checked 1)
    target_compile_definitions(lodkit_core_checked PRIVATE _GLIBCXX_ASSERTIONS)
  endif()
endif()
