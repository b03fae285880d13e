file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
lodkit_add_test(core_tests SOURCES ${sources} LIBS lodkit_core_checked)
target_include_directories(core_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
target_link_libraries(core_tests PRIVATE lodkit_eigen)
# The golden traces' bits are those of the Release build's code generation (an -O2 or sanitized build
# differs in the last bit of some costs, e.g. 0x1.3d317e0adab4ap-43 against ...49p-43 on pirate.obj);
# other builds run the same traces with their validation after every collapse, but do not compare bits.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT LODKIT_SANITIZE)
  target_compile_definitions(core_tests PRIVATE LODKIT_GOLDEN_BITS=1)
endif()
# The golden traces once more against the shipped library (lodkit_core, assertions off): the checked
# build's code generation can differ from it in the last bits — it once did, when -O3 elided float
# roundings in one of them — and the bits that matter are the product's.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT LODKIT_SANITIZE)
  lodkit_add_test(core_golden_shipped SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/golden_trace_test.cpp LIBS lodkit_core)
  target_include_directories(core_golden_shipped PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
  target_link_libraries(core_golden_shipped PRIVATE lodkit_eigen)
  target_compile_definitions(core_golden_shipped PRIVATE LODKIT_GOLDEN_BITS=1)
endif()
