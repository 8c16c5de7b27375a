#include "traces/sync_trace.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <iomanip>
#include <stdexcept>

namespace tte::traces {
namespace {

bool counts_as_restart(sync_state from, sync_state to) {
    const bool was_up = from == sync_state::sync || from == sync_state::stable || from == sync_state::tentative_sync;
    return was_up && (to == sync_state::integrate || to == sync_state::unsync);
}

} // namespace

sync_trace::sync_trace(const std::string& path, const network_names& names) : path_(path), names_(names) {
    if (path.empty()) return;
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
    std::fputs("time_ps,device,event,from,to,value_ps,reason\n", file_);
    pending_.reserve(block_bytes + 256);
}

sync_trace::~sync_trace() {
    try {
        close();
    } catch (...) {
        // Destructors must not throw; callers that care call close().
    }
}

void sync_trace::row(ps_t when, const std::string& device, const char* event, const char* from, const char* to,
                     long long value, const char* reason) {
    if (!file_) return;
    // time_ps,device,event,from,to,value_ps,"reason" — built in a buffer written in blocks:
    // a large network writes a row per device and integration cycle (over a million per
    // simulated second at 1024 end systems), and fprintf's format parsing was most of a row's
    // cost.
    char number[24];
    const auto append_number = [&](long long v) {
        const auto end = std::to_chars(number, number + sizeof number, v).ptr;
        pending_.append(number, static_cast<std::size_t>(end - number));
    };
    append_number(static_cast<long long>(when));
    pending_ += ',';
    pending_ += device;
    pending_ += ',';
    pending_ += event;
    pending_ += ',';
    pending_ += from;
    pending_ += ',';
    pending_ += to;
    pending_ += ',';
    append_number(value);
    pending_ += ",\"";
    pending_ += reason;
    pending_ += "\"\n";
    if (pending_.size() >= block_bytes) write_pending();
}

void sync_trace::write_pending() {
    // A failed write sets the stream's error flag, which close() reports.
    if (!pending_.empty()) std::fwrite(pending_.data(), 1, pending_.size(), file_);
    pending_.clear();
}

void sync_trace::on_sync_state(std::uint16_t device, sync_state from, sync_state to, const char* reason, ps_t when) {
    device_summary& d = summary(device);
    if (is_synchronised(to) && !is_synchronised(from)) d.synchronised_since = when;
    d.state = to;
    ++d.transitions;
    if (to == sync_state::stable && d.first_stable < 0) d.first_stable = when;
    if (counts_as_restart(from, to)) ++d.restarts;
    row(when, names_.devices[device].name, "state", to_string(from), to_string(to), 0, reason);
}

void sync_trace::on_clock_step(std::uint16_t device, ps_t delta, const char* why, ps_t when) {
    device_summary& d = summary(device);
    ++d.clock_steps;
    const bool correction = is_synchronised(d.state) && when > d.synchronised_since;
    if (correction && std::llabs(delta) > d.largest_step_in_sync) d.largest_step_in_sync = std::llabs(delta);
    row(when, names_.devices[device].name, "clock", "", "", delta, why);
}

void sync_trace::precision_sample(ps_t when, ps_t spread, std::size_t devices) {
    ++samples_;
    if (spread > worst_precision_) worst_precision_ = spread;
    const std::string n = std::to_string(devices);
    row(when, "*", "precision", "", n.c_str(), spread, "");
}

void sync_trace::fault_marker(ps_t when, const std::string& target, bool start, const std::string& what) {
    row(when, target, "fault", "", start ? "start" : "end", 0, what.c_str());
}

sync_trace::device_summary& sync_trace::summary(std::uint16_t device) {
    if (device >= devices_.size()) {
        devices_.resize(std::max<std::size_t>(device + 1, names_.devices.size()));
        reported_.resize(devices_.size());
    }
    if (!reported_[device]) {
        reported_[device] = true;
        ++reported_count_;
    }
    return devices_[device];
}

const sync_trace::device_summary* sync_trace::device(std::uint16_t d) const {
    return d < reported_.size() && reported_[d] ? &devices_[d] : nullptr;
}

void sync_trace::print_summary(std::ostream& out) const {
    if (reported_count_ == 0) return;
    out << "Synchronisation (state now, first STABLE, restarts, largest correction in SYNC/STABLE):\n";
    for (std::size_t idx = 0; idx < devices_.size(); ++idx) {
        if (!reported_[idx]) continue;
        const device_summary& d = devices_[idx];
        out << "  " << std::left << std::setw(12) << names_.devices[idx].name << std::right << std::setw(22)
            << to_string(d.state) << "  ";
        if (d.first_stable >= 0)
            out << "STABLE at " << std::fixed << std::setprecision(6) << static_cast<double>(d.first_stable) / ps_per_ms
                << " ms";
        else
            out << "never STABLE       ";
        out << "  restarts " << d.restarts << "  max correction " << std::setprecision(3)
            << static_cast<double>(d.largest_step_in_sync) / ps_per_ns << " ns\n";
    }
    out << "  worst precision in SYNC/STABLE: " << std::fixed << std::setprecision(3)
        << static_cast<double>(worst_precision_) / ps_per_ns << " ns over " << samples_ << " samples\n";
}

void sync_trace::close() {
    if (!file_) return;
    write_pending();
    const bool failed = std::ferror(file_) != 0;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (failed || close_failed) throw std::runtime_error("writing " + path_ + " failed");
}

} // namespace tte::traces
