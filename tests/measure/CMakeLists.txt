# The error measure (core/src/measure.cpp, bvh.cpp, sampling.cpp) and the attribute fit built on it
# (attribute_fit.cpp). The BVH and sampler tests reach into core/src for the internal headers.
lodkit_add_test(measure_tests
  SOURCES measure_test.cpp measure_real_mesh_test.cpp measure_budget_test.cpp bvh_test.cpp sampling_test.cpp
          attribute_fit_test.cpp
  LIBS lodkit_core)
target_include_directories(measure_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/src)

# Not a test: prints how long measuring takes on a subdivided bunny (see measure_timing.cpp); uses
# Debian's libmeshoptimizer-dev to make a 1 % LOD to measure against.
add_executable(measure_timing measure_timing.cpp)
target_link_libraries(measure_timing PRIVATE lodkit_core meshoptimizer)
target_compile_definitions(measure_timing PRIVATE LODKIT_SHARED_DATA="${LODKIT_SHARED_DATA}")
target_include_directories(measure_timing PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
