#pragma once
// A CSV trace of every frame that did not make it: drops (with their reason) and aborted
// transmissions (preemption), one row each, in simulation order:
//   time_ps,device,port,event,class,vl,seq,reason
// `port` is the peer the port faces; `event` is "drop" or "abort" (reason empty for aborts).
// Rows are written as they happen, so an interrupted run keeps all rows up to its end.
#include <cstdio>
#include <string>

#include "ttethernet/core/observer.h"

namespace tte::traces {

class drop_log : public tte::network_observer {
  public:
    // Throws std::runtime_error naming the file if it cannot be created.
    drop_log(const std::string& path, const network_names& names);
    ~drop_log() override;
    drop_log(const drop_log&) = delete;
    drop_log& operator=(const drop_log&) = delete;

    void on_drop(port_id at, const frame& f, drop_reason why, ps_t when) override;
    void on_abort(port_id at, const frame& f, ps_t first_bit, ps_t when) override;
    // Flushes and closes; throws std::runtime_error if a write failed. Idempotent.
    void close();
    std::uint64_t rows() const { return rows_; }

  private:
    void row(port_id at, const frame& f, const char* event, const char* reason, ps_t when);

    std::string path_;
    const network_names& names_;
    std::FILE* file_ = nullptr;
    std::uint64_t rows_ = 0;
};

} // namespace tte::traces
