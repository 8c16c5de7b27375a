# Every tests/<area>/**/*_test.cpp is one executable; gtest_discover_tests makes each TEST its
# own CTest entry, i.e. its own process, so each may elaborate one SystemC design.
include(GoogleTest)

add_library(test_support STATIC support/sc_main_gtest.cpp support/test_paths.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_support PUBLIC PkgConfig::SYSTEMC GTest::gtest GTest::gmock)
target_compile_definitions(test_support PRIVATE
  TTESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TTESIM_BINARY="$<TARGET_FILE:ttesim>")

file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS test_srcs)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REGEX REPLACE "\\.cpp$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  add_executable(${name} ${src})
  # Link only the area under test, so each area builds on its own.
  if(rel MATCHES "^ttethernet/")
    set(lib ttethernet)
  elseif(rel MATCHES "^traces/")
    set(lib traces)
  elseif(rel MATCHES "^cosim/scenario/")
    set(lib scenario)
  else()
    set(lib cosim)
  endif()
  target_link_libraries(${name} PRIVATE test_support ${lib})
  if(lib STREQUAL "cosim")
    add_dependencies(${name} ttesim)   # end-to-end tests run the real command
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
