# lodkit_meshopt (issue 18, item 1): meshoptimizer's simplifier by its own names and signatures
# (meshopt_simplifier.h), so a program builds meshoptimizer without src/simplifier.cpp and links this
# instead. liblodkit_meshopt.{a,so} has meshoptimizer 1.x's signatures; liblodkit_meshopt_0_18.a has
# 0.18's (Debian 12's meshoptimizer and its gltfpack, which tests/capi/gltfpack_drop_in.test.mjs builds).
# Each carries the core inside it and needs nothing of meshoptimizer: link one LODkit library per program
# (this or liblodkit), since both contain the core.
set(lodkit_meshopt_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/meshopt_simplifier.cpp ${CMAKE_CURRENT_SOURCE_DIR}/grid_clustering.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../src/drop_in.cpp $<TARGET_OBJECTS:lodkit_core>)

function(lodkit_meshopt_library name kind abi)
  add_library(${name} ${kind} ${lodkit_meshopt_sources})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lodkit_meshopt>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../include
    $<TARGET_PROPERTY:lodkit_core,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(${name} PUBLIC LODKIT_MESHOPT_ABI=${abi})
  if(abi LESS 1000)
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/debug_hooks.cpp)  # 0.18's -sd hooks
  endif()
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra)
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()

lodkit_meshopt_library(lodkit_meshopt_static STATIC 1000)
set_target_properties(lodkit_meshopt_static PROPERTIES OUTPUT_NAME lodkit_meshopt EXPORT_NAME meshopt_static)
target_link_libraries(lodkit_meshopt_static INTERFACE stdc++ m)

lodkit_meshopt_library(lodkit_meshopt_shared SHARED 1000)
set_target_properties(lodkit_meshopt_shared PROPERTIES OUTPUT_NAME lodkit_meshopt EXPORT_NAME meshopt
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_options(lodkit_meshopt_shared PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/meshopt.map -Wl,--no-undefined)
set_property(TARGET lodkit_meshopt_shared APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/meshopt.map)
target_link_libraries(lodkit_meshopt_shared PRIVATE m)

lodkit_meshopt_library(lodkit_meshopt_0_18 STATIC 180)
set_target_properties(lodkit_meshopt_0_18 PROPERTIES EXPORT_NAME meshopt_0_18)
target_link_libraries(lodkit_meshopt_0_18 INTERFACE stdc++ m)

install(FILES meshopt_simplifier.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lodkit_meshopt COMPONENT lodkit)
install(TARGETS lodkit_meshopt_static lodkit_meshopt_shared lodkit_meshopt_0_18 EXPORT lodkitTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lodkit
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lodkit)
