#pragma once
// Shared memory of one processing element: named double variables through which tasks on
// the same PE communicate (paper §3.1.1, "Inter-task communication"). Race-free by
// construction: a task reads the committed values when it starts and its writes are
// committed when it finishes (job_context), so no task ever sees a half-written output.
//
// Names are resolved to ids once (declare/find); the hot path indexes a vector.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ttethernet/core/time.h"

namespace tte::rtos {

using var_id = std::uint32_t;

class shared_memory {
  public:
    // The id of `name`, creating it with `initial` if it does not exist yet.
    var_id declare(std::string_view name, double initial = 0);
    std::optional<var_id> find(std::string_view name) const;

    double get(var_id v) const { return values_[v].value; }
    void set(var_id v, double value, ps_t when) {
        values_[v].value = value;
        values_[v].written = when;
        ++values_[v].writes;
    }
    // Simulation time of the last write (-1: never written), and how many writes so far.
    ps_t written_at(var_id v) const { return values_[v].written; }
    std::uint64_t writes(var_id v) const { return values_[v].writes; }

    const std::string& name(var_id v) const { return names_[v]; }
    std::size_t size() const { return values_.size(); }

  private:
    struct slot {
        double value = 0;
        ps_t written = -1;
        std::uint64_t writes = 0;
    };
    std::vector<slot> values_;
    std::vector<std::string> names_;
    std::map<std::string, var_id, std::less<>> index_;
};

} // namespace tte::rtos
