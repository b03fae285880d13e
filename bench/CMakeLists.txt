# Benchmark programs: they print figures; they are not tests.
find_library(MESHOPTIMIZER_LIBRARY meshoptimizer REQUIRED)

add_executable(simplify_bench simplify_bench.cpp)
target_link_libraries(simplify_bench PRIVATE lodkit_core ${MESHOPTIMIZER_LIBRARY})
