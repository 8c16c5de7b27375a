#pragma once
// A CSV trace of every frame that did not make it: drops (with their reason) and aborted
// transmissions (preemption), one row each, in simulation order:
//   time_ps,device,port,event,class,vl,seq,reason,fault
// `port` is the peer the port faces; `event` is "drop" or "abort" (reason empty for aborts);
// `fault` names the scripted fault that caused the drop (empty when none did, or when no
// fault lookup is set).
// Rows are written as they happen, so an interrupted run keeps all rows up to its end.
#include <cstdio>
#include <functional>
#include <string>

#include "ttethernet/core/observer.h"

namespace tte::traces {

class drop_log final : public tte::network_observer {
  public:
    // Throws std::runtime_error naming the file if it cannot be created.
    drop_log(const std::string& path, const network_names& names);
    // Which scripted fault caused a drop: its description, or nullptr/"" for none. Asked once
    // per drop row, never on the frame path.
    using fault_lookup = std::function<const char*(port_id at, const frame& f, drop_reason why, ps_t when)>;
    void set_fault_lookup(fault_lookup f) { fault_of_ = std::move(f); }
    ~drop_log() override;
    drop_log(const drop_log&) = delete;
    drop_log& operator=(const drop_log&) = delete;

    void on_drop(port_id at, const frame& f, drop_reason why, ps_t when) override;
    void on_abort(port_id at, const frame& f, ps_t first_bit, ps_t when) override;
    // Flushes and closes; throws std::runtime_error if a write failed. Idempotent.
    void close();
    std::uint64_t rows() const { return rows_; }

  private:
    void row(port_id at, const frame& f, const char* event, const char* reason, const char* fault, ps_t when);

    std::string path_;
    const network_names& names_;
    fault_lookup fault_of_;
    std::FILE* file_ = nullptr;
    std::uint64_t rows_ = 0;
};

} // namespace tte::traces
