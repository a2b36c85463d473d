cmake_minimum_required(VERSION 3.25)
project(replan LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(mujoco REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CURL REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

set(REPLAN_WARNINGS -Wall -Wextra)

# Sanitized builds (docs/hardening.md): REPLAN_SANITIZE=address,undefined compiles and links
# everything with those sanitizers; a report aborts the program, so a test that triggers one fails.
set(REPLAN_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
# Fuzz targets under fuzz/ (libFuzzer, needs clang): the libraries get coverage instrumentation
# with ASan and UBSan; tests and benchmarks are left out of such a build.
option(REPLAN_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(REPLAN_BENCHMARKS "Build the programs under benchmarks/" ON)
if(REPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "REPLAN_FUZZ needs clang (e.g. CC=clang-14 CXX=clang++-14)")
  endif()
  if(NOT REPLAN_SANITIZE)
    set(REPLAN_SANITIZE address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(REPLAN_SANITIZE)
  add_compile_options(-fsanitize=${REPLAN_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${REPLAN_SANITIZE})
endif()

# One static library per layer (a folder under src/replan/ and its subfolders), linked bottom up:
# common <- sim <- control <- agent/bench/reasoner; common <- llm.
function(replan_layer name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/replan/${name}/*.cc
       ${CMAKE_SOURCE_DIR}/src/replan/${name}/*/*.cc)
  if(NOT sources)
    return()
  endif()
  add_library(replan_${name} STATIC ${sources})
  target_include_directories(replan_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(replan_${name} PRIVATE ${REPLAN_WARNINGS})
  target_compile_definitions(replan_${name} PUBLIC REPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(replan_${name} PUBLIC ${ARGN})
endfunction()

replan_layer(common nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt yaml-cpp Threads::Threads)
# The source commit, found again at every build and compiled in (BuildCommit()).
set(REPLAN_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/build_info.cc)
add_custom_target(replan_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${REPLAN_BUILD_INFO}
          -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${REPLAN_BUILD_INFO}
  COMMENT "Recording the source commit")
target_sources(replan_common PRIVATE ${REPLAN_BUILD_INFO})
add_dependencies(replan_common replan_build_info)
replan_layer(sim replan_common mujoco::mujoco OpenGL::EGL OpenGL::OpenGL PkgConfig::STB)
replan_layer(control replan_sim)
replan_layer(llm replan_common CURL::libcurl PkgConfig::HTTPLIB)
replan_layer(bench replan_control)
replan_layer(agent replan_bench replan_llm)
replan_layer(reasoner replan_agent)
replan_layer(harness replan_agent replan_reasoner)

# Everything the CLI and the agent-level tests link.
add_library(replan_core INTERFACE)
foreach(layer common sim control llm bench agent reasoner harness)
  if(TARGET replan_${layer})
    target_link_libraries(replan_core INTERFACE replan_${layer})
  endif()
endforeach()

file(GLOB REPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/replan/cli/*.cc)
add_executable(replan ${REPLAN_CLI_SOURCES})
target_compile_options(replan PRIVATE ${REPLAN_WARNINGS})
target_link_libraries(replan PRIVATE replan_core CLI11::CLI11)

if(REPLAN_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# Tests: one executable per folder under tests/, labelled with the folder name.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB REPLAN_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
foreach(dir ${REPLAN_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(layer ${dir} NAME)
    file(GLOB layer_sources CONFIGURE_DEPENDS ${dir}/*_test.cc)
    if(layer_sources)
      add_executable(${layer}_tests ${layer_sources})
      target_compile_options(${layer}_tests PRIVATE ${REPLAN_WARNINGS})
      # tests/<layer> links replan_<layer> when that layer exists, else everything.
      if(layer STREQUAL "motion")
        target_link_libraries(${layer}_tests PRIVATE replan_control)
      elseif(TARGET replan_${layer})
        target_link_libraries(${layer}_tests PRIVATE replan_${layer})
      else()
        target_link_libraries(${layer}_tests PRIVATE replan_core)
      endif()
      target_link_libraries(${layer}_tests PRIVATE GTest::gtest_main GTest::gmock)
      gtest_discover_tests(${layer}_tests PROPERTIES LABELS ${layer} TIMEOUT 3000 DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

# `replan bench --slurm` against a real single-node Slurm started by the script (about 10 s, 30 s
# when it installs slurm-wlm and munge); skipped (exit 77) when not root or apt cannot install.
add_test(NAME slurm_array COMMAND ${CMAKE_SOURCE_DIR}/scripts/slurm-test.sh $<TARGET_FILE:replan>)
set_tests_properties(slurm_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# The report pages in headless Chromium (a one-cell bench, about a minute); skipped (exit 77)
# without Chromium and chromedriver.
add_test(NAME pages_in_chromium COMMAND ${CMAKE_SOURCE_DIR}/scripts/pages-test.sh $<TARGET_FILE:replan>)
set_tests_properties(pages_in_chromium PROPERTIES LABELS pages SKIP_RETURN_CODE 77 TIMEOUT 900)

# Benchmarks: one program per file under benchmarks/.
if(REPLAN_BENCHMARKS)
find_package(benchmark REQUIRED)
file(GLOB REPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/benchmarks/*.cc)
foreach(src ${REPLAN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${REPLAN_WARNINGS})
  target_link_libraries(${name} PRIVATE replan_core benchmark::benchmark)
endforeach()
endif()

# The benchmark runner's tests run the replan executable itself.
if(TARGET harness_tests)
  add_dependencies(harness_tests replan)
  target_compile_definitions(harness_tests PRIVATE REPLAN_BINARY="$<TARGET_FILE:replan>")
endif()
