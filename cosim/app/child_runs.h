#pragma once
// `ttesim run` as child processes of this one (SystemC elaborates once per process, so every
// run of a sweep, a suite or a comparison is its own process): `jobs` at a time, output of
// each in its directory's run.log, the exact command in command.txt, and the child's exit
// status and CPU time (wait4) afterwards.
#include <string>
#include <vector>

namespace tte::app {

struct child_run {
    std::string scenario;             // file
    std::string dir;                  // --out
    std::string duration;             // --duration, "" = the file's
    std::vector<std::string> sets;    // --set values
    // results
    int status = -1;                  // exit code; 128 + signal when killed
    double cpu_seconds = 0;           // user + system of the child
    double max_rss_kib = 0;
};

// Starts args[0] with `args` as its argv, stdout and stderr into the file `log`. Throws
// std::runtime_error when the process cannot be started.
int spawn(const std::vector<std::string>& args, const std::string& log);
// spawn() and wait: the exit status (128 + signal when killed).
int run_logged(const std::vector<std::string>& args, const std::string& log);

// Runs `self run <scenario> --quiet --out <dir> ...` for every entry. Throws
// std::runtime_error when a process cannot be started.
void run_children(std::vector<child_run>& runs, const std::string& self, unsigned jobs);

} // namespace tte::app
