#include "cosim/app/child_runs.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace tte::app {

namespace {
int exit_status(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0); }
} // namespace

int spawn(const std::vector<std::string>& args, const std::string& log) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start a child process (fork failed)");
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(args[0].c_str(), argv.data());
        _exit(127);
    }
    return pid;
}

int run_logged(const std::vector<std::string>& args, const std::string& log) {
    const pid_t pid = spawn(args, log);
    int st = 0;
    while (waitpid(pid, &st, 0) < 0) {
    }
    return exit_status(st);
}

void run_children(std::vector<child_run>& runs, const std::string& self, unsigned jobs) {
    jobs = std::max(1u, jobs);
    std::map<pid_t, std::size_t> active;
    std::size_t next = 0;
    while (next < runs.size() || !active.empty()) {
        while (next < runs.size() && active.size() < jobs) {
            child_run& r = runs[next];
            std::filesystem::create_directories(r.dir);
            std::vector<std::string> args = {self, "run", r.scenario, "--quiet", "--out", r.dir};
            if (!r.duration.empty()) args.insert(args.end(), {"--duration", r.duration});
            for (const auto& s : r.sets) args.insert(args.end(), {"--set", s});
            {
                std::ofstream cmd(r.dir + "/command.txt");
                for (const auto& a : args) cmd << "'" << a << "' ";
                cmd << "\n";
            }
            active.emplace(spawn(args, r.dir + "/run.log"), next++);
        }
        int st = 0;
        struct rusage ru {};
        const pid_t done = wait4(-1, &st, 0, &ru);
        if (done < 0) break;
        const auto it = active.find(done);
        if (it == active.end()) continue;
        child_run& r = runs[it->second];
        r.status = exit_status(st);
        r.cpu_seconds = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                        static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
        r.max_rss_kib = static_cast<double>(ru.ru_maxrss);
        active.erase(it);
    }
}

} // namespace tte::app
