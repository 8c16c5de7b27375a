# Every tests/<area>/**/*_test.cpp is one executable; gtest_discover_tests makes each TEST its
# own CTest entry, i.e. its own process, so each may elaborate one SystemC design.
include(GoogleTest)

add_library(test_support STATIC support/sc_main_gtest.cpp support/test_paths.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_support PUBLIC PkgConfig::SYSTEMC GTest::gtest GTest::gmock)
# sc_main lives in this static library and is only referenced from libsystemc's main():
# make the linker pull it in.
target_link_options(test_support INTERFACE "LINKER:--undefined=sc_main")
target_compile_definitions(test_support PRIVATE
  TTESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TTESIM_BINARY="$<TARGET_FILE:ttesim>")

# Network benches built from scenario text (tests/support/bench.h).
add_library(test_bench STATIC support/bench.cpp)
target_link_libraries(test_bench PUBLIC test_support cosim)

file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS test_srcs)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REGEX REPLACE "\\.cpp$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  add_executable(${name} ${src})
  # Link only what the area needs, so traces/ and the loader build and test on their own;
  # model tests build their benches from scenario text, so they link the whole network.
  if(rel MATCHES "^traces/")
    set(lib traces)
  elseif(rel MATCHES "^rtos/")
    set(lib rtos)
  elseif(rel MATCHES "^cosim/scenario/")
    set(lib scenario)
  elseif(rel MATCHES "^plant/")
    set(lib plant)
  elseif(rel MATCHES "^cosim/components/")
    set(lib components plant)   # the closed-loop tests drive the vehicle plant
  else()
    set(lib test_bench)
  endif()
  target_link_libraries(${name} PRIVATE test_support ${lib})
  if(lib STREQUAL "test_bench")
    add_dependencies(${name} ttesim)   # end-to-end tests run the real command
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The IFG mutation test runs a ttesim built with a broken port (CMakeLists.txt).
if(TARGET e2e_validate_test)
  add_dependencies(e2e_validate_test ttesim-mutant-no-ifg)
endif()
