# csmp: an interpreter for IBM CSMP (S/360 CSMP, CSMP III) simulation decks.
# Sections: options / dependencies / one library per pipeline stage / csmp / tests / fuzz.
cmake_minimum_required(VERSION 3.20)
project(csmp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# --- options
option(CSMP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CSMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSMP_FUZZ "Build the libFuzzer target (clang only)" OFF)
option(CSMP_PYTHON "Build the Python module (when pybind11 and NumPy are found)" ON)
option(CSMP_HOT_TEXT "Link csmp with the code a run executes laid out together (lld)" ON)

include(cmake/Warnings.cmake)
if(CSMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every function in a section of its own, so that the link of csmp can lay out the code
# ordinary runs execute together, in the order of cmake/hot-text.txt (scripts/hot-text.sh
# writes it): a small deck's run then touches a few dozen pages of code where it touched
# a page in every 64 KiB of the program, and on a virtual machine each first touch of a
# page is a fault of about ten microseconds (docs/performance.md, "Page faults").
if(CSMP_HOT_TEXT AND NOT CSMP_SANITIZE AND NOT CSMP_FUZZ)
  find_program(CSMP_LLD NAMES ld.lld)
  if(CSMP_LLD)
    add_compile_options(-ffunction-sections)
    set(_csmp_hot_text ON)
  else()
    message(STATUS "ld.lld not found (Debian: lld): csmp is linked without its hot-text layout")
  endif()
endif()

# --- dependencies (all from Debian 12; scripts/setup.sh installs them)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(Boost 1.74 REQUIRED)
# SUNDIALS: Debian's own source built at -O3 by scripts/build-sundials.sh when it is there
# (Debian's libsundials-dev is compiled without optimisation; docs/performance.md), else
# Debian's shared libraries. Same version, same results; only the speed differs.
set(CSMP_SUNDIALS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/build-deps/sundials"
    CACHE PATH "prefix of an optimised SUNDIALS build (empty: Debian's libsundials-dev)")
# METHOD STIFF's sparse Jacobians use SUNDIALS' KLU linear solver (SuiteSparse's KLU from
# libsuitesparse-dev); both SUNDIALS builds have it.
set(_csmp_sundials_components cvode arkode nvecserial sunmatrixdense sunlinsoldense
    sunmatrixsparse sunlinsolklu sunnonlinsolfixedpoint sunnonlinsolnewton)
if(CSMP_SUNDIALS_DIR AND EXISTS "${CSMP_SUNDIALS_DIR}/lib/cmake/sundials/SUNDIALSConfig.cmake"
   AND NOT EXISTS "${CSMP_SUNDIALS_DIR}/lib/libsundials_sunlinsolklu.a")
  # A tree built before KLU was enabled: scripts/build-sundials.sh rebuilds it (its version
  # stamp changed); until then Debian's libraries, which have KLU, are used.
  message(WARNING "${CSMP_SUNDIALS_DIR} has no KLU linear solver (run scripts/build-sundials.sh); "
                  "using Debian's libsundials-dev")
  set(_csmp_sundials_tree_ok OFF)
elseif(CSMP_SUNDIALS_DIR AND EXISTS "${CSMP_SUNDIALS_DIR}/lib/cmake/sundials/SUNDIALSConfig.cmake")
  set(_csmp_sundials_tree_ok ON)
else()
  set(_csmp_sundials_tree_ok OFF)
endif()
if(_csmp_sundials_tree_ok)
  # SUNDIALS_DIR is forced: a tree first configured before the optimised build existed
  # would otherwise keep the cached path to Debian's libraries.
  set(SUNDIALS_DIR "${CSMP_SUNDIALS_DIR}/lib/cmake/sundials" CACHE PATH "" FORCE)
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS ${_csmp_sundials_components} CONFIG
               PATHS "${CSMP_SUNDIALS_DIR}/lib/cmake/sundials" NO_DEFAULT_PATH)
  set(CSMP_SUNDIALS_BUILD "-O3 static build of Debian's source (${CSMP_SUNDIALS_DIR})")
else()
  # The cached path may still name the optimised tree: it was removed since the last
  # configure, or it is unusable now (built before KLU was enabled).
  string(FIND "${SUNDIALS_DIR}" "${CSMP_SUNDIALS_DIR}" _csmp_cached_tree)
  if(SUNDIALS_DIR AND (NOT EXISTS "${SUNDIALS_DIR}/SUNDIALSConfig.cmake" OR
                       (CSMP_SUNDIALS_DIR AND _csmp_cached_tree EQUAL 0)))
    unset(SUNDIALS_DIR CACHE)
  endif()
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS ${_csmp_sundials_components})
  set(CSMP_SUNDIALS_BUILD "Debian libsundials-dev (unoptimised; scripts/build-sundials.sh)")
endif()
message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: ${CSMP_SUNDIALS_BUILD}")
# The csmp program links SuiteSparse's static archives (Debian's libsuitesparse-dev has
# them) where they exist: every shared library costs the dynamic loader time at each
# start, and a small deck's whole run is a few milliseconds (docs/performance.md). A
# target that sets CSMP_STATIC_DEPS gets the archives; the Python module, a shared
# object, keeps the shared libraries.
if(TARGET SUNDIALS::KLU)
  get_target_property(_csmp_klu_libs SUNDIALS::KLU INTERFACE_LINK_LIBRARIES)
  set(_csmp_klu_chosen)
  foreach(_lib IN LISTS _csmp_klu_libs)
    string(REGEX REPLACE "\\.so$" ".a" _archive "${_lib}")
    if(NOT _archive STREQUAL _lib AND EXISTS "${_archive}")
      list(APPEND _csmp_klu_chosen
           "$<IF:$<BOOL:$<TARGET_PROPERTY:CSMP_STATIC_DEPS>>,${_archive},${_lib}>")
    else()
      list(APPEND _csmp_klu_chosen "${_lib}")
    endif()
  endforeach()
  set_property(TARGET SUNDIALS::KLU PROPERTY INTERFACE_LINK_LIBRARIES "${_csmp_klu_chosen}")
endif()
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
# Python module (docs/python.md): Debian's interpreter, pybind11 and NumPy. Not in a
# sanitized tree: the interpreter is not built with the sanitizers' runtime.
set(CSMP_PYTHON_BUILD OFF)
if(CSMP_PYTHON AND NOT CSMP_SANITIZE AND NOT CSMP_FUZZ)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)  # a pyenv first on PATH lacks Debian's packages
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(CSMP_PYTHON_BUILD ON)
    message(STATUS "Python module: ${Python3_EXECUTABLE} ${Python3_VERSION}, pybind11 ${pybind11_VERSION}")
  else()
    message(STATUS "Python module: not built (pybind11-dev and python3-dev not found; scripts/setup.sh)")
  endif()
endif()
# The module is a shared object, so the libraries it links must be position-independent;
# -fno-semantic-interposition keeps the inlining and direct calls of the non-PIC build
# (nothing interposes these symbols: the module hides them, the program links them whole).
set(CSMP_PYTHON_BUILD_DONE ${CSMP_PYTHON_BUILD} CACHE INTERNAL "the Python module is built")
if(CSMP_PYTHON_BUILD)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# --- one static library per pipeline stage; each globs its own folder so that the
# stages can be built and tested on their own.
function(csmp_stage name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    # A stage with no code yet is an interface library, so the others still configure.
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
    return()
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
  csmp_warnings(${name})
endfunction()

csmp_stage(csmp_base src/base fmt::fmt-header-only)
csmp_stage(csmp_deck src/deck csmp_base)
csmp_stage(csmp_parse src/parse csmp_deck Boost::headers)
csmp_stage(csmp_sema src/sema csmp_parse csmp_fortran)
csmp_stage(csmp_eval src/eval csmp_sema)
csmp_stage(csmp_solve src/solve csmp_base SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial
           SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixsparse
           SUNDIALS::sunlinsolklu SUNDIALS::sunnonlinsolfixedpoint SUNDIALS::sunnonlinsolnewton
           Eigen3::Eigen)
csmp_stage(csmp_output src/output csmp_base nlohmann_json::nlohmann_json)
csmp_stage(csmp_native src/native csmp_eval ${CMAKE_DL_LIBS})
csmp_stage(csmp_driver src/driver csmp_eval csmp_solve csmp_output csmp_fortran)
csmp_stage(csmp_fortran src/fortran csmp_base)
csmp_stage(csmp_sweep src/sweep csmp_driver Boost::headers)
csmp_stage(csmp_compare src/compare csmp_base)
csmp_stage(csmp_plot src/plot csmp_output)

# The command line's code but main() is a library too: the Python module prepares and
# runs a deck with the same functions (cli/run_setup.hpp).
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
list(REMOVE_ITEM cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp)
add_library(csmp_cli STATIC ${cli_srcs})
target_link_libraries(csmp_cli PUBLIC csmp_driver csmp_native csmp_sweep csmp_compare csmp_plot
                      CLI11::CLI11)
csmp_warnings(csmp_cli)
add_executable(csmp src/cli/main.cpp)
target_link_libraries(csmp PRIVATE csmp_cli)
csmp_warnings(csmp)
# Few shared libraries for a quick start: libstdc++, libgcc and SuiteSparse linked in (fmt
# is header-only), so the loader maps only libc and libm. Not under the sanitizers, whose
# runtimes expect the shared C++ library.
if(NOT CSMP_SANITIZE AND NOT CSMP_FUZZ)
  set_target_properties(csmp PROPERTIES CSMP_STATIC_DEPS ON)
  target_link_options(csmp PRIVATE -static-libstdc++ -static-libgcc)
endif()
if(_csmp_hot_text)
  set(_csmp_order "${CMAKE_CURRENT_SOURCE_DIR}/cmake/hot-text.txt")
  # Names the list has and the program does not (another compiler, changed code) are
  # skipped: the layout is a matter of speed only.
  target_link_options(csmp PRIVATE -fuse-ld=lld "LINKER:--symbol-ordering-file=${_csmp_order}"
                      "LINKER:--no-warn-symbol-ordering")
  set_target_properties(csmp PROPERTIES LINK_DEPENDS "${_csmp_order}")
endif()

# --- the Python module `csmp` in build/python (import with PYTHONPATH=build/python)
if(CSMP_PYTHON_BUILD)
  file(GLOB python_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/python/*.cpp)
  pybind11_add_module(csmp_python MODULE ${python_srcs})
  set_target_properties(csmp_python PROPERTIES OUTPUT_NAME csmp
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
  target_link_libraries(csmp_python PRIVATE csmp_cli)
  target_compile_definitions(csmp_python PRIVATE CSMP_VERSION="${PROJECT_VERSION}")
  # The static libraries' symbols stay inside the module (no clash with another extension).
  target_link_options(csmp_python PRIVATE -Wl,--exclude-libs,ALL)
  csmp_warnings(csmp_python)
endif()

# --- tests: one GoogleTest binary per stage (tests/unit/<stage>_*_test.cpp)
if(CSMP_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  include(GoogleTest)
  function(csmp_test stage lib)
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/unit/${stage}_*test.cpp)
    if(srcs)
      add_executable(test_${stage} ${srcs})
      target_link_libraries(test_${stage} PRIVATE ${lib} GTest::gtest_main)
      target_compile_definitions(test_${stage} PRIVATE
        CSMP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" CSMP_BINARY="$<TARGET_FILE:csmp>")
      csmp_warnings(test_${stage})
      gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60)
    endif()
  endfunction()
  csmp_test(base csmp_base)
  csmp_test(deck csmp_deck)
  csmp_test(parse csmp_parse)
  csmp_test(sema csmp_sema)
  csmp_test(eval csmp_eval)
  csmp_test(native csmp_native)
  csmp_test(solve csmp_solve)
  csmp_test(output csmp_output)
  csmp_test(driver csmp_driver)
  csmp_test(fortran csmp_fortran)
  if(TARGET test_fortran)
    target_link_libraries(test_fortran PRIVATE Eigen3::Eigen)
  endif()
  csmp_test(compare csmp_compare)
  csmp_test(sweep csmp_sweep)
  csmp_test(plot csmp_plot)
  # End-to-end: the real binary on the decks under tests/ (golden tables, error texts).
  csmp_test(cli csmp_sweep)
  if(TARGET test_cli)
    add_dependencies(test_cli csmp)
    target_link_libraries(test_cli PRIVATE Eigen3::Eigen csmp_cli)
  endif()
  # A sweep sharded over GNU parallel, merged and compared with the unsharded run
  # (skipped, with the reason, when parallel is not installed).
  add_test(NAME sweep_gnu_parallel
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/sweeps/parallel_test.sh
                   $<TARGET_FILE:csmp> ${CMAKE_CURRENT_SOURCE_DIR}/../shared/bench/decks/m4_sweep_list.csm
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep-parallel)
  set_tests_properties(sweep_gnu_parallel PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The Python module's pytest suite (tests/python), on the module just built.
  if(CSMP_PYTHON_BUILD)
    add_test(NAME python_module
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
    set_tests_properties(python_module PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/python;CSMP_BINARY=$<TARGET_FILE:csmp>;CSMP_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()

# --- fuzz: libFuzzer targets (configure with clang++): the card reader and the parser,
# and the whole front end up to the evaluation program
if(CSMP_FUZZ)
  add_executable(fuzz_parse tests/fuzz/parse_deck_fuzzer.cpp)
  target_link_libraries(fuzz_parse PRIVATE csmp_parse)
  add_executable(fuzz_analyze tests/fuzz/analyze_deck_fuzzer.cpp)
  target_link_libraries(fuzz_analyze PRIVATE csmp_eval csmp_sema csmp_fortran csmp_parse)
  foreach(fuzzer fuzz_parse fuzz_analyze)
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
