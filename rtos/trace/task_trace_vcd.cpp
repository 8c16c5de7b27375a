#include "rtos/trace/task_trace_vcd.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tte::rtos {

task_trace_vcd::task_trace_vcd(sc_core::sc_trace_file* file, const rtos& pe)
    : pe_(pe.name()),
      state_(new int[pe.task_count()]()), misses_(new int[pe.task_count()]()) {
    for (std::size_t i = 0; i < pe.task_count(); ++i) {
        const std::string base = std::string(pe.name()) + "." + pe.task(i).name;
        sc_core::sc_trace(file, state_[i], base + ".state");
        sc_core::sc_trace(file, misses_[i], base + ".deadline_misses");
    }
}

void task_trace_vcd::on_task_event(const task_info& task, const task_event& e) {
    if (task.pe != pe_) return;
    int& s = state_[task.index];
    switch (e.kind) {
    case task_event_kind::release: s = static_cast<int>(task_state::ready); break;
    case task_event_kind::start:
    case task_event_kind::resume: s = static_cast<int>(task_state::running); break;
    case task_event_kind::preempt: s = static_cast<int>(task_state::preempted); break;
    case task_event_kind::finish:
    case task_event_kind::abort: s = static_cast<int>(task_state::idle); break;
    case task_event_kind::deadline_miss: ++misses_[task.index]; break;
    case task_event_kind::release_skipped: break;
    }
}

void blank_vcd_date(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "r+b");
    if (!f) throw std::runtime_error("cannot open '" + path + "' to remove its date");
    // The header comes first; its $date block is within the first few hundred bytes.
    char head[512];
    const std::size_t n = std::fread(head, 1, sizeof head, f);
    const char* key = "$date";
    const char* begin = n >= std::strlen(key) ? static_cast<const char*>(std::memchr(head, '$', n)) : nullptr;
    bool ok = true;
    if (begin && static_cast<std::size_t>(begin - head) + 5 <= n && std::memcmp(begin, key, 5) == 0) {
        const std::size_t from = static_cast<std::size_t>(begin - head) + 5;
        const char* end = nullptr;
        for (std::size_t i = from; i + 4 <= n; ++i)
            if (std::memcmp(head + i, "$end", 4) == 0) {
                end = head + i;
                break;
            }
        if (end) {
            // Keep the line breaks, blank everything else between "$date" and "$end".
            for (char* c = head + from; c < end; ++c)
                if (*c != '\n' && *c != '\r') *c = ' ';
            ok = std::fseek(f, 0, SEEK_SET) == 0 && std::fwrite(head, 1, n, f) == n;
        }
    }
    if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write '" + path + "'");
}

} // namespace tte::rtos
