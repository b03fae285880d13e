# Third-party headers. Natively they come from Debian's packages (tools/setup.sh installs them). Under
# em++ /usr/include must never be on the include path (its glibc headers break the build), so we point at
# a folder in the build tree holding links to just the headers we need.
set(LODKIT_SYSTEM_INCLUDE /usr/include CACHE PATH "Where Debian's -dev packages put their headers")

if(EMSCRIPTEN)
  set(LODKIT_THIRD_PARTY ${CMAKE_BINARY_DIR}/third_party_include)
  file(MAKE_DIRECTORY ${LODKIT_THIRD_PARTY})
  foreach(entry eigen3/Eigen:Eigen tiny_gltf.h:tiny_gltf.h nlohmann:nlohmann stb_image.h:stb_image.h
                stb_image_write.h:stb_image_write.h stb/stb_image.h:stb/stb_image.h
                stb/stb_image_write.h:stb/stb_image_write.h)
    string(REPLACE ":" ";" pair ${entry})
    list(GET pair 0 from)
    list(GET pair 1 to)
    if(EXISTS ${LODKIT_SYSTEM_INCLUDE}/${from} AND NOT EXISTS ${LODKIT_THIRD_PARTY}/${to})
      get_filename_component(parent ${LODKIT_THIRD_PARTY}/${to} DIRECTORY)
      file(MAKE_DIRECTORY ${parent})
      file(CREATE_LINK ${LODKIT_SYSTEM_INCLUDE}/${from} ${LODKIT_THIRD_PARTY}/${to} SYMBOLIC)
    endif()
  endforeach()
  add_library(lodkit_eigen INTERFACE)
  target_include_directories(lodkit_eigen SYSTEM INTERFACE ${LODKIT_THIRD_PARTY})
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_library(lodkit_eigen INTERFACE)
  target_link_libraries(lodkit_eigen INTERFACE Eigen3::Eigen)
endif()

# Debian's meshoptimizer source package, of the version the native library is (libmeshoptimizer-dev):
# the WASM pipeline compiles it (Debian ships meshoptimizer as a native library only), and the drop-in
# test builds its gltfpack. Fetched once per clone into .cache/ (tools/fetch_meshoptimizer_source.sh,
# apt with its own lists, the machine's apt state untouched); `out_var` is the folder, or empty when the
# fetch failed (no network) — callers then leave out what needs it, with a warning.
function(lodkit_meshoptimizer_source out_var)
  set(dir ${CMAKE_SOURCE_DIR}/.cache/meshoptimizer-source)
  if(NOT EXISTS ${dir}/src/meshoptimizer.h)
    message(STATUS "fetching Debian's meshoptimizer source into ${dir}")
    execute_process(COMMAND bash ${CMAKE_SOURCE_DIR}/tools/fetch_meshoptimizer_source.sh ${dir}
                    RESULT_VARIABLE fetch_result)
  endif()
  if(EXISTS ${dir}/src/meshoptimizer.h)
    set(${out_var} ${dir} PARENT_SCOPE)
  else()
    set(${out_var} "" PARENT_SCOPE)
  endif()
endfunction()
