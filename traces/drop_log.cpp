#include "traces/drop_log.h"

#include <cerrno>
#include <cinttypes>
#include <cstring>
#include <stdexcept>

namespace tte::traces {

drop_log::drop_log(const std::string& path, const network_names& names) : path_(path), names_(names) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
    std::fputs("time_ps,device,port,event,class,vl,seq,reason,fault\n", file_);
}

drop_log::~drop_log() {
    try {
        close();
    } catch (...) {
        // Destructors must not throw; close() reports errors to callers that ask.
    }
}

void drop_log::row(port_id at, const frame& f, const char* event, const char* reason, const char* fault, ps_t when) {
    if (!file_) return;
    const auto& dev = names_.devices[at.device];
    const char* peer = at.port < dev.ports.size() ? dev.ports[at.port].peer.c_str() : "";
    std::fprintf(file_, "%" PRId64 ",%s,%s,%s,%s,%u,%" PRIu32 ",%s,%s\n", static_cast<std::int64_t>(when),
                 dev.name.c_str(), peer, event, to_string(f.cls), static_cast<unsigned>(f.vl), f.seq, reason,
                 fault ? fault : "");
    ++rows_;
}

void drop_log::on_drop(port_id at, const frame& f, drop_reason why, ps_t when) {
    row(at, f, "drop", to_string(why), fault_of_ ? fault_of_(at, f, why, when) : nullptr, when);
}

void drop_log::on_abort(port_id at, const frame& f, ps_t /*first_bit*/, ps_t when) { row(at, f, "abort", "", nullptr, when); }

void drop_log::close() {
    if (!file_) return;
    const bool failed = std::ferror(file_) != 0;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (failed || close_failed) throw std::runtime_error("writing " + path_ + " failed");
}

} // namespace tte::traces
