# graspkit_library(<name> DEPS <targets...>)
# One library per top-level folder: headers in <folder>/include/graspkit/<folder>/, sources in
# <folder>/src/. Sources are globbed (CONFIGURE_DEPENDS) so adding a file needs no CMake edit.
function(graspkit_library name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT srcs)  # a folder whose parts are all header-only (so far)
    add_library(graspkit_${name} INTERFACE)
    target_include_directories(graspkit_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(graspkit_${name} INTERFACE ${ARG_DEPS})
  else()
    add_library(graspkit_${name} STATIC ${srcs})
    target_include_directories(graspkit_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(graspkit_${name} PUBLIC ${ARG_DEPS} PRIVATE graspkit_warnings ${ARG_PRIVATE_DEPS})
  endif()
  add_library(graspkit::${name} ALIAS graspkit_${name})
endfunction()

# graspkit_test_suite(<folder> DEPS <targets...>): all tests/<folder>/*_test.cpp in one executable,
# discovered by CTest.
function(graspkit_test_suite folder)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${folder}_tests ${srcs})
  target_link_libraries(${folder}_tests PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock graspkit_warnings)
  target_compile_definitions(${folder}_tests PRIVATE
    GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRASPKIT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    GRASPKIT_GRASP_EXE="$<TARGET_FILE:grasp>")
  add_dependencies(${folder}_tests grasp)
  gtest_discover_tests(${folder}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
