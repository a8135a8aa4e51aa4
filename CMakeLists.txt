cmake_minimum_required(VERSION 3.25)
project(graspkit VERSION 0.1.0 LANGUAGES C CXX)

# Options --------------------------------------------------------------------------------------
option(GRASPKIT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GRASPKIT_FUZZ "Build libFuzzer targets (requires clang)" OFF)
option(GRASPKIT_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(GRASPKIT_WERROR "Treat warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Dependencies (see DEPENDENCIES.md in the project's shared notes) -----------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio imgcodecs features2d)
find_package(Ceres REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings and sanitizers are applied through an interface target so third-party code is untouched.
add_library(graspkit_warnings INTERFACE)
target_compile_options(graspkit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local -Wno-unused-parameter)
if(GRASPKIT_WERROR)
  target_compile_options(graspkit_warnings INTERFACE -Werror)
endif()
if(GRASPKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Tests that run long searches use smaller budgets under the sanitizers (10-20x slower).
  add_compile_definitions(GRASPKIT_SANITIZED=1)
endif()

# Git hash for `grasp --version` and the provenance of every result, read at each build (not at
# configure time, which would leave it stale after a commit).
set(GRASPKIT_GIT_HASH_HEADER ${CMAKE_BINARY_DIR}/generated/graspkit/models/git_hash.hpp)
add_custom_target(graspkit_git_hash
                  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${GRASPKIT_GIT_HASH_HEADER}
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_hash.cmake
                  BYPRODUCTS ${GRASPKIT_GIT_HASH_HEADER}
                  COMMENT "git hash"
                  VERBATIM)

include(cmake/graspkit.cmake)

# Libraries: cli -> reports -> {analysis, control} -> models; datasets (generator) uses all below reports.
add_subdirectory(models)
add_subdirectory(analysis)
add_subdirectory(control)
add_subdirectory(datasets)
add_subdirectory(reports)
add_subdirectory(cli)

if(PROJECT_IS_TOP_LEVEL)
  enable_testing()
  add_subdirectory(tests)
  if(GRASPKIT_BUILD_BENCH AND NOT GRASPKIT_SANITIZE)
    add_subdirectory(bench)
  endif()
  if(GRASPKIT_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()
