cmake_minimum_required(VERSION 3.20)
project(ttesim VERSION 0.1 LANGUAGES CXX)

# Debian's libsystemc is built as C++17 (sc_api_version_..._cxx201703L): match it.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# .ci/sanitize builds build-asan with it and runs the whole suite there. UB aborts (no recovery),
# so a finding fails its test instead of scrolling past in the log.
option(TTESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TTESIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets of tests/fuzz (tests/fuzz/README.md): clang only, in a build directory of
# their own (tests/fuzz/run.sh makes build-fuzz). Every library is instrumented for coverage and
# the sanitizers; only the fuzz targets link libFuzzer's main. UB aborts, so it is a finding.
option(TTESIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; use a separate build directory)" OFF)
if(TTESIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TTESIM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# ODE's headers choose dReal from ode/precision.h (double unless dIDESINGLE is defined) and
# the imported target carries the library's own cflags; the library must have been built
# with the same precision, which its .pc file records. (Checked again at run time with
# dCheckConfiguration in plant/vehicle/ode_vehicle.cpp.)
pkg_get_variable(ODE_PRECISION ode precision)
if(NOT ODE_PRECISION STREQUAL "dDOUBLE" OR ODE_CFLAGS MATCHES "dSINGLE|dIDESINGLE")
  message(FATAL_ERROR "ODE must be built in double precision (ode.pc says '${ODE_PRECISION}', cflags '${ODE_CFLAGS}')")
endif()

# One library per concern; sources are every .cpp under the folder (no list to keep in sync).
function(ttesim_library name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPS" ${ARGN})
  set(srcs)
  foreach(d IN LISTS ARG_DIRS)
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
    add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

# ttethernet_core: frames, codec, observer hooks, schedule maths, sync roles (no processes).
ttesim_library(ttethernet_core DIRS ttethernet/core ttethernet/schedule ttethernet/sync DEPS PkgConfig::SYSTEMC)
ttesim_library(ttethernet DIRS ttethernet/link ttethernet/port ttethernet/device ttethernet/switch
               ttethernet/endsystem ttethernet/clock DEPS ttethernet_core)
ttesim_library(traces DIRS traces DEPS ttethernet_core PkgConfig::PCAP Threads::Threads)
ttesim_library(rtos DIRS rtos DEPS ttethernet)
# components: the software layer's task bodies (ACC), plain C++.
ttesim_library(components DIRS cosim/components DEPS)
ttesim_library(scenario DIRS cosim/scenario DEPS ttethernet_core yaml-cpp components)
ttesim_library(cosim DIRS cosim/elab cosim/bench DEPS scenario ttethernet traces rtos plant)
# plant: models in plain C++ (Eigen, ODE); only plant/wrapper uses SystemC.
ttesim_library(plant DIRS plant DEPS PkgConfig::SYSTEMC Eigen3::Eigen PkgConfig::ODE)

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cosim/app/*.cpp)
add_executable(ttesim ${app_srcs})
target_link_libraries(ttesim PRIVATE cosim Boost::program_options)

# Test-only: ttesim whose egress ports forget the inter-frame gap (egress_port.cpp), built for
# tests/e2e/validate_test.cpp only. Its own egress_port object comes before the libraries, so
# the linker never takes the archive's.
add_executable(ttesim-mutant-no-ifg EXCLUDE_FROM_ALL ${app_srcs} ttethernet/port/egress_port.cpp)
target_compile_definitions(ttesim-mutant-no-ifg PRIVATE TTESIM_MUTANT_NO_IFG)
target_link_libraries(ttesim-mutant-no-ifg PRIVATE cosim Boost::program_options)

# The live tools of the measured suite (validation/measured/README.md), next to ttesim.
foreach(tool tt_sender be_flooder capture)
  string(REPLACE "_" "-" exe "ttesim-${tool}")
  add_executable(${exe} validation/measured/tools/${tool}.cpp validation/measured/tools/raw_link.cpp)
  target_link_libraries(${exe} PRIVATE scenario ttethernet_core Boost::program_options PkgConfig::PCAP)
endforeach()

enable_testing()
add_subdirectory(tests)
if(TTESIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
