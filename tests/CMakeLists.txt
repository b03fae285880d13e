# Test suites: doctest executables registered with CTest, one folder per module. The real meshes and
# assets they read are in tests/data (tests/data/README.md: origins and licences).
find_path(DOCTEST_INCLUDE_DIR doctest/doctest.h REQUIRED)
set(LODKIT_SHARED_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_library(lodkit_test_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_main.cpp)
target_include_directories(lodkit_test_main PUBLIC ${DOCTEST_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(lodkit_test_main PUBLIC LODKIT_TEST_DATA="${LODKIT_SHARED_DATA}")

# lodkit_add_test(NAME sources... LIBS libs...)
function(lodkit_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE lodkit_test_main ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endfunction()

file(GLOB suites LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(suite ${suites})
  if(IS_DIRECTORY ${suite} AND EXISTS ${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
