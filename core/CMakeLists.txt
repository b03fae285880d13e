# lodkit_core: the wedge mesh, the quadrics, the collapse engine and the error measure.
# C++17, Eigen only, no exceptions; built natively and with em++.
file(GLOB LODKIT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lodkit_core STATIC ${LODKIT_CORE_SOURCES})
target_include_directories(lodkit_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(lodkit_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lodkit_core PRIVATE lodkit_eigen)
target_compile_options(lodkit_core PRIVATE -fno-exceptions -Wall -Wextra)
# EIGEN_DONT_VECTORIZE: WASM builds Eigen scalar; natively its SSE2 kernels would round the small solves
# differently in the last bits, and native and WASM results must be identical (issue 2, item 8).
target_compile_definitions(lodkit_core PRIVATE EIGEN_NO_DEBUG EIGEN_DONT_PARALLELIZE EIGEN_MPL2_ONLY EIGEN_DONT_VECTORIZE)
