# libFuzzer targets (tests/fuzz/README.md), configured only with -DTTESIM_FUZZ=ON and clang;
# the libraries they link are instrumented by the flags set in the top-level CMakeLists.txt.
foreach(target scenario_loader pcf_decoder pcap_reader)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario_loader PRIVATE scenario)
target_link_libraries(fuzz_pcf_decoder PRIVATE ttethernet_core)
target_link_libraries(fuzz_pcap_reader PRIVATE traces)
