#pragma once
// The libFuzzer entry for a check function of the *_entry.h headers: a check that reports a
// problem aborts, so libFuzzer saves the input as a crash file like any other finding.
// libsystemc.so (linked through the libraries) calls sc_main from its own main(); libFuzzer's
// main comes first and never calls it, but the linker wants the symbol: a stub.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#define TTESIM_FUZZ_TARGET(check)                                                         \
    extern "C" int sc_main(int, char**) { return 1; }                                     \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {   \
        const std::string problem = check(data, size);                                    \
        if (!problem.empty()) {                                                           \
            std::fprintf(stderr, "ttesim fuzz check failed: %s\n", problem.c_str());     \
            std::abort();                                                                 \
        }                                                                                 \
        return 0;                                                                         \
    }
