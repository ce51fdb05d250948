# vibra: mechanical-vibration analysis library (libvibra) and CLI (vibra).
#
# The library is built area by area (../DESIGN: base < model < modal < response <
# spectra < ... ; signal uses only base; io < write < plot < report above the core).
# Each area is one OBJECT library from src/AREA/*.c, compiled once for both the static
# and the shared library. Sources are picked up by folder (src/AREA/*.c, cli/*.c,
# tests/AREA/test_*.c), so adding a module means adding files, not editing this list.
cmake_minimum_required(VERSION 3.18)
project(vibra VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# C++ only for the number-conversion shim (src/base/numconv.cc over fast_float and
# {fmt}'s Dragonbox): no exceptions, no RTTI, every symbol hidden but vb_*.
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(VIBRA_WITH_PLOT "Build the PLplot plotting layer" ON)
option(VIBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VIBRA_TESTS "Build the Criterion test suite" ON)
option(VIBRA_BENCH "Build the benchmarks" ON)
option(VIBRA_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(OpenMP COMPONENTS C)
find_package(Threads REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(BLAS REQUIRED IMPORTED_TARGET openblas)
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
# Large sparse models: CHOLMOD and UMFPACK (SuiteSparse, no pkg-config files in
# Debian 12) and ARPACK; SQLite for batch results and the measurement store.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
# SHA-256 content hashes of stored measurements (src/store/).
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
# Exact, fast number text, both header-only: fast_float parses, {fmt}'s Dragonbox
# gives the shortest round-trip digits (vibra/base/numconv.h, src/base/numconv.cc).
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
find_path(FMT_INCLUDE_DIR fmt/format-inl.h REQUIRED)
# MPI is optional: without it `vibra batch` runs on one machine only.
find_package(MPI COMPONENTS C)
pkg_check_modules(SNDFILE IMPORTED_TARGET sndfile)
pkg_check_modules(MATIO IMPORTED_TARGET matio)
if(VIBRA_WITH_PLOT)
  pkg_check_modules(PLPLOT IMPORTED_TARGET plplot)
  if(NOT PLPLOT_FOUND)
    message(STATUS "PLplot not found: building without plots")
    set(VIBRA_WITH_PLOT OFF)
  endif()
endif()

set(VIBRA_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-format-truncation
    -Wno-missing-field-initializers
    -Werror)
if(VIBRA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VIBRA_FUZZ)
  # Everything instrumented for coverage and checked by ASan and UBSan; clang
  # warns differently from gcc, so its warnings do not stop the fuzz build.
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VIBRA_FUZZ needs clang (CC=clang-14)")
  endif()
  list(REMOVE_ITEM VIBRA_WARNINGS -Werror -Wno-format-truncation)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Areas in rank order: an area may use only those before it (signal: only base;
# ident: only base and signal);
# tests/layering.sh checks it.
set(VIBRA_AREAS base model modal response spectra rotor machine isolation nonlinear signal ident io store write)
if(VIBRA_WITH_PLOT)
  list(APPEND VIBRA_AREAS plot report)
endif()
# No fused multiply-adds unless the source writes fma(): results must not depend on
# the compiler (Clang contracts a*b+c by default, GCC does not in ISO C mode) or on
# the instruction set a kernel copy was built for (the response-spectrum copies are
# bit-identical by construction, tests/spectra/test_rspec.c).
add_compile_options(-ffp-contract=off)
# The response-spectrum kernel's running maxima vectorise only when comparisons
# may be if-converted (no FP exceptions are relied on anywhere in vibra).
set_source_files_properties(src/spectra/rspec.c PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

set(VIBRA_PUBLIC_DEPS PkgConfig::LAPACKE PkgConfig::BLAS PkgConfig::FYAML PkgConfig::GSL
    PkgConfig::FFTW PkgConfig::ARPACK PkgConfig::SQLITE3 PkgConfig::NETTLE ${CHOLMOD_LIBRARY} ${UMFPACK_LIBRARY}
    ${SUITESPARSECONFIG_LIBRARY} Threads::Threads m)
set(VIBRA_PC_REQUIRES "lapacke openblas libfyaml gsl fftw3 arpack sqlite3 nettle")
set(VIBRA_DEFS "")
if(SNDFILE_FOUND)
  list(APPEND VIBRA_PUBLIC_DEPS PkgConfig::SNDFILE)
  list(APPEND VIBRA_DEFS VIBRA_HAVE_SNDFILE=1)
  string(APPEND VIBRA_PC_REQUIRES " sndfile")
endif()
if(MATIO_FOUND)
  list(APPEND VIBRA_PUBLIC_DEPS PkgConfig::MATIO)
  list(APPEND VIBRA_DEFS VIBRA_HAVE_MATIO=1)
  string(APPEND VIBRA_PC_REQUIRES " matio")
endif()
if(VIBRA_WITH_PLOT)
  list(APPEND VIBRA_PUBLIC_DEPS PkgConfig::PLPLOT)
  list(APPEND VIBRA_DEFS VIBRA_HAVE_PLOT=1)
  string(APPEND VIBRA_PC_REQUIRES " plplot")
endif()
if(OpenMP_C_FOUND)
  list(APPEND VIBRA_PUBLIC_DEPS OpenMP::OpenMP_C)
endif()

configure_file(include/vibra/version.h.in ${CMAKE_BINARY_DIR}/include/vibra/version.h @ONLY)

set(VIBRA_OBJECTS "")
foreach(area ${VIBRA_AREAS})
  file(GLOB area_sources CONFIGURE_DEPENDS src/${area}/*.c src/${area}/*.cc)
  add_library(vibra_${area} OBJECT ${area_sources})
  target_include_directories(vibra_${area}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
    PRIVATE ${CMAKE_SOURCE_DIR}/src ${SUITESPARSE_INCLUDE_DIR})
  target_include_directories(vibra_${area} SYSTEM PRIVATE ${FAST_FLOAT_INCLUDE_DIR}
    ${FMT_INCLUDE_DIR})
  target_compile_options(vibra_${area} PRIVATE ${VIBRA_WARNINGS}
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
  # Only what the public headers declare is exported: each header in include/vibra/
  # wraps its declarations in #pragma GCC visibility push(default) / pop.
  set_target_properties(vibra_${area} PROPERTIES C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(vibra_${area} PUBLIC ${VIBRA_DEFS})
  target_link_libraries(vibra_${area} PUBLIC ${VIBRA_PUBLIC_DEPS})
  list(APPEND VIBRA_OBJECTS $<TARGET_OBJECTS:vibra_${area}>)
endforeach()

function(vibra_library target type)
  add_library(${target} ${type} ${VIBRA_OBJECTS})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_definitions(${target} PUBLIC ${VIBRA_DEFS})
  target_link_libraries(${target} PUBLIC ${VIBRA_PUBLIC_DEPS})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME vibra)
endfunction()

vibra_library(vibra_static STATIC)
vibra_library(vibra_shared SHARED)
set_target_properties(vibra_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

file(GLOB VIBRA_CLI_SOURCES CONFIGURE_DEPENDS cli/*.c)
add_executable(vibra ${VIBRA_CLI_SOURCES})
target_include_directories(vibra PRIVATE ${CMAKE_SOURCE_DIR}/cli ${CMAKE_SOURCE_DIR}/src)
target_compile_options(vibra PRIVATE ${VIBRA_WARNINGS})
target_link_libraries(vibra PRIVATE vibra_static)
if(MPI_C_FOUND)
  target_link_libraries(vibra PRIVATE MPI::MPI_C)
  target_compile_definitions(vibra PRIVATE VIBRA_HAVE_MPI=1)
endif()

install(TARGETS vibra vibra_static vibra_shared
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vibra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/include/vibra/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vibra)
configure_file(vibra.pc.in ${CMAKE_BINARY_DIR}/vibra.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/vibra.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

enable_testing()
# The area layering (DESIGN.md, Layout: areas): includes, *_impl.h privacy, cycles, unique
# file names, the area objects' vb_* symbols and libvibra.so's exports; and the check's
# own test on temporary copies with one deliberate fault each.
add_test(NAME layering COMMAND sh ${CMAKE_SOURCE_DIR}/tests/layering.sh ${CMAKE_SOURCE_DIR}
         ${CMAKE_BINARY_DIR})
add_test(NAME layering_selftest COMMAND sh ${CMAKE_SOURCE_DIR}/tests/layering_selftest.sh
         ${CMAKE_SOURCE_DIR})
set_tests_properties(layering_selftest PROPERTIES ENVIRONMENT "CC=${CMAKE_C_COMPILER}")
if(VIBRA_TESTS)
  pkg_check_modules(CRITERION REQUIRED IMPORTED_TARGET criterion)
  set(VIBRA_TEST_SOURCES "")
  foreach(area ${VIBRA_AREAS})
    file(GLOB area_tests CONFIGURE_DEPENDS tests/${area}/test_*.c)
    list(APPEND VIBRA_TEST_SOURCES ${area_tests})
  endforeach()
  foreach(src ${VIBRA_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} tests/check.c)
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
    target_compile_options(${name} PRIVATE ${VIBRA_WARNINGS} -Wno-conversion)
    target_compile_definitions(${name} PRIVATE
      VIBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" VIBRA_BINARY_DIR="${CMAKE_BINARY_DIR}")
    target_link_libraries(${name} PRIVATE vibra_static PkgConfig::CRITERION)
    add_test(NAME ${name} COMMAND ${name} --jobs 1)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "OPENBLAS_NUM_THREADS=1;OMP_NUM_THREADS=2;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endforeach()
  # One ctest per CLI script (cli_<name>), so ctest -j runs them side by side.
  file(GLOB VIBRA_CLI_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cli/t_*.sh)
  foreach(script ${VIBRA_CLI_SCRIPTS})
    get_filename_component(script_name ${script} NAME_WE)
    string(REGEX REPLACE "^t_" "cli_" test_name ${script_name})
    add_test(NAME ${test_name} COMMAND sh ${CMAKE_SOURCE_DIR}/tests/cli/run.sh
             $<TARGET_FILE:vibra> ${CMAKE_SOURCE_DIR} ${script})
    set_tests_properties(${test_name} PROPERTIES ENVIRONMENT
      "OPENBLAS_NUM_THREADS=1;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endforeach()
  if(VIBRA_WITH_PLOT)
    # The HTML report in headless Chromium; skipped (exit 77) when Chromium is absent.
    add_test(NAME report_browser COMMAND sh ${CMAKE_SOURCE_DIR}/tests/browser/report_browser.sh
             $<TARGET_FILE:vibra> ${CMAKE_SOURCE_DIR})
    set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                         ENVIRONMENT
      "OPENBLAS_NUM_THREADS=1;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
    # The fleet report of a synthetic plant's store in headless Chromium (issue 16).
    add_test(NAME fleet_browser COMMAND sh ${CMAKE_SOURCE_DIR}/tests/browser/fleet_browser.sh
             $<TARGET_FILE:vibra> ${CMAKE_SOURCE_DIR})
    set_tests_properties(fleet_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                         ENVIRONMENT
      "OPENBLAS_NUM_THREADS=1;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endif()
endif()

# Fuzz harnesses, one per reader family (tests/fuzz/, docs/fuzzing.md). Each is
# built twice: replay_<target> (the harness and tests/fuzz/replay.c) is a ctest
# test over the target's corpus and regression inputs in every build, and with
# VIBRA_FUZZ fuzz_<target> is the libFuzzer binary that `make fuzz` runs.
set(VIBRA_FUZZ_TARGETS model_yaml record_at2 record_esm record_smc record_text signal_csv
    signal_uff signal_mat signal_wav design_spectrum load_table machine_yaml design_table
    matrix_market batch_manifest route_yaml frfset_csv frfset_uff geometry modes_json
    point_map)
function(vibra_fuzz_harness exe target)
  add_executable(${exe} tests/fuzz/fuzz_${target}.c tests/fuzz/fuzz_common.c ${ARGN})
  target_include_directories(${exe} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests/fuzz)
  target_compile_options(${exe} PRIVATE ${VIBRA_WARNINGS})
  target_compile_definitions(${exe} PRIVATE VIBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${exe} PRIVATE vibra_static)
endfunction()
if(VIBRA_TESTS)
  foreach(t ${VIBRA_FUZZ_TARGETS})
    vibra_fuzz_harness(replay_${t} ${t} tests/fuzz/replay.c)
    set(inputs ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/${t})
    if(EXISTS ${CMAKE_SOURCE_DIR}/tests/fuzz/regress/${t})
      list(APPEND inputs ${CMAKE_SOURCE_DIR}/tests/fuzz/regress/${t})
    endif()
    add_test(NAME fuzz_replay_${t} COMMAND replay_${t} ${inputs})
    set_tests_properties(fuzz_replay_${t} PROPERTIES TIMEOUT 120 ENVIRONMENT
      "OPENBLAS_NUM_THREADS=1;OMP_NUM_THREADS=1;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endforeach()
endif()
if(VIBRA_FUZZ)
  foreach(t ${VIBRA_FUZZ_TARGETS})
    vibra_fuzz_harness(fuzz_${t} ${t})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(VIBRA_BENCH)
  file(GLOB VIBRA_BENCH_SOURCES CONFIGURE_DEPENDS bench/bench_*.c)
  foreach(src ${VIBRA_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
    target_compile_options(${name} PRIVATE ${VIBRA_WARNINGS} -Wno-conversion)
    target_link_libraries(${name} PRIVATE vibra_static)
  endforeach()
endif()

# One figure of each plot kind, for docs/plots.md (docs/gen-plots.sh).
if(VIBRA_WITH_PLOT)
  add_executable(plot_gallery examples/plot_gallery.c)
  target_compile_options(plot_gallery PRIVATE ${VIBRA_WARNINGS} -Wno-conversion)
  target_link_libraries(plot_gallery PRIVATE vibra_static)
endif()

# The Python package (python/vibra, docs/python.md): installed into the folder Debian's
# python3 searches under the prefix (lib/python3.X/dist-packages: /usr/local/lib/python3.11/
# dist-packages for the default prefix), with _config.py recording the install-time
# libdir so `import vibra` finds the installed libvibra.so. Its pytest suite is a ctest
# test when a python3 with numpy and pytest is found (Debian's /usr/bin/python3 first).
# In the sanitizer build python3 runs with libasan preloaded (the instrumented libvibra.so
# needs it first in the process) and without LeakSanitizer (the interpreter's own
# allocations at exit are not leaks of ours; the C tests check leaks).
find_program(VIBRA_PYTHON3 NAMES python3 HINTS /usr/bin)
set(VIBRA_PYTHON_DIR "" CACHE STRING "Python package folder, relative to the install prefix")
if(VIBRA_PYTHON3 AND NOT VIBRA_PYTHON_DIR)
  execute_process(COMMAND ${VIBRA_PYTHON3} -c
                  "import sys; print('python%d.%d' % sys.version_info[:2])"
                  OUTPUT_VARIABLE vibra_py_ver OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(VIBRA_PYTHON_DIR "lib/${vibra_py_ver}/dist-packages")
elseif(NOT VIBRA_PYTHON_DIR)
  set(VIBRA_PYTHON_DIR "lib/python3/dist-packages")
endif()
install(DIRECTORY python/vibra DESTINATION ${VIBRA_PYTHON_DIR}
        PATTERN "__pycache__" EXCLUDE PATTERN "_config.py" EXCLUDE)
install(CODE "file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${VIBRA_PYTHON_DIR}/vibra/_config.py\"
  \"# Written by make install: where the installed libvibra.so is.\\nLIBDIR = '\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}'\\n\")")
if(VIBRA_TESTS AND VIBRA_PYTHON3)
  execute_process(COMMAND ${VIBRA_PYTHON3} -c "import numpy, pytest"
                  RESULT_VARIABLE vibra_py_ok OUTPUT_QUIET ERROR_QUIET)
  set(vibra_py_env "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;VIBRA_LIBRARY=$<TARGET_FILE:vibra_shared>;VIBRA_CLI=$<TARGET_FILE:vibra>;PYTHONDONTWRITEBYTECODE=1;OPENBLAS_NUM_THREADS=1")
  if(VIBRA_SANITIZE)
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE vibra_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT EXISTS "${vibra_libasan}")
      set(vibra_py_ok 1)
    endif()
    list(APPEND vibra_py_env "LD_PRELOAD=${vibra_libasan}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  if(vibra_py_ok EQUAL 0)
    add_test(NAME python_pytest COMMAND ${VIBRA_PYTHON3} -m pytest -q -p no:cacheprovider
             ${CMAKE_SOURCE_DIR}/python/tests)
    set_tests_properties(python_pytest PROPERTIES TIMEOUT 600 ENVIRONMENT "${vibra_py_env}")
  else()
    message(STATUS "vibra: ${VIBRA_PYTHON3} lacks numpy or pytest (or no libasan for the "
                   "sanitizer build); the Python tests are not registered")
  endif()
endif()
