file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
lodkit_add_test(core_tests SOURCES ${sources} LIBS lodkit_core_checked)
target_include_directories(core_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
target_link_libraries(core_tests PRIVATE lodkit_eigen)
