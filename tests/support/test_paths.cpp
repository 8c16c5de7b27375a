#include "tests/support/test_paths.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

namespace tte::test {

std::string source_path(const std::string& rel) { return std::string(TTESIM_SOURCE_DIR) + "/" + rel; }
std::string ttesim_binary() { return TTESIM_BINARY; }

std::string scratch_dir(const std::string& name) {
    namespace fs = std::filesystem;
    // Under the build tree, wherever the test is run from.
    const fs::path p = fs::path(TTESIM_BINARY).parent_path() / "test-scratch" / name;
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

int run_command(const std::string& cmd, std::string* output) {
    FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
    if (!pipe) return -1;
    std::array<char, 4096> buf{};
    std::string out;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
    const int status = pclose(pipe);
    if (output) *output = std::move(out);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace tte::test
