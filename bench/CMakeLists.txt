# Benchmark programs: they print figures; they are not tests.
find_library(MESHOPTIMIZER_LIBRARY meshoptimizer REQUIRED)

add_executable(simplify_bench simplify_bench.cpp)
target_include_directories(simplify_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(simplify_bench PRIVATE lodkit_core ${MESHOPTIMIZER_LIBRARY})

# Hoppe 1999 Tables 2 and 3, Figures 9/10 and the weight / fold-over sweeps (bench/README.md).
add_executable(paper_tables paper_tables.cpp)
target_include_directories(paper_tables PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(paper_tables PRIVATE lodkit_core ${MESHOPTIMIZER_LIBRARY})

# One simplification for instruction counting under callgrind (bench/instructions.sh).
add_executable(core_work core_work.cpp)
target_include_directories(core_work PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(core_work PRIVATE lodkit_core ${MESHOPTIMIZER_LIBRARY})

# The section-7 measure of simplify() on fixed inputs, for comparing two builds line by line.
add_executable(quality quality.cpp)
target_include_directories(quality PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(quality PRIVATE lodkit_core)

# meshopt_simplifySloppy, meshoptimizer 0.18's against lodkit_meshopt's (bench/sloppy_probe.sh).
if(TARGET lodkit_meshopt_0_18)
  foreach(variant stock lodkit)
    add_executable(sloppy_probe_${variant} sloppy_probe.cpp)
    target_include_directories(sloppy_probe_${variant} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support
                               $<TARGET_PROPERTY:lodkit_core,INTERFACE_INCLUDE_DIRECTORIES>)
  endforeach()
  target_link_libraries(sloppy_probe_stock PRIVATE ${MESHOPTIMIZER_LIBRARY})
  target_link_libraries(sloppy_probe_lodkit PRIVATE lodkit_meshopt_0_18)
endif()
