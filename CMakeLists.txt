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

option(TTESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TTESIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
find_package(GTest REQUIRED)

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
ttesim_library(traces DIRS traces DEPS ttethernet_core PkgConfig::PCAP)
ttesim_library(rtos DIRS rtos DEPS ttethernet)
ttesim_library(scenario DIRS cosim/scenario DEPS ttethernet_core yaml-cpp)
ttesim_library(cosim DIRS cosim/elab cosim/bench DEPS scenario ttethernet traces rtos)

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cosim/app/*.cpp)
add_executable(ttesim ${app_srcs})
target_link_libraries(ttesim PRIVATE cosim Boost::program_options)

enable_testing()
add_subdirectory(tests)
