#pragma once
// A timing diagram of the tasks of every PE in a window of simulation time, in the style of
// paper Fig. 13: one lane per task (grouped by PE), a box while the job runs, a tick at each
// release and a dotted line at each job's deadline; missed deadlines in red. Written as a
// standalone SVG. Only events inside the window are kept, so memory is bounded whatever the
// length of the run.
#include <map>
#include <string>
#include <vector>

#include "rtos/kernel/task_observer.h"

namespace tte::rtos {

class timing_diagram final : public task_observer {
  public:
    timing_diagram(ps_t from, ps_t to) : from_(from), to_(to) {}

    void on_task_event(const task_info& task, const task_event& e) override;

    // The SVG document; `title` goes on top. Jobs still running at `to` are cut at `to`.
    std::string svg(const std::string& title) const;

    struct job {
        ps_t release = 0, deadline = -1, finish = -1;
        std::vector<std::pair<ps_t, ps_t>> runs;   // running intervals
        bool missed = false;
    };
    struct lane {
        std::string pe, task;
        bool isr = false;
        std::vector<job> jobs;
        ps_t running_since = -1;
    };
    const std::vector<lane>& lanes() const { return lanes_; }
    std::uint64_t misses_in_window() const;

  private:
    lane& lane_of(const task_info& t);

    ps_t from_, to_;
    std::vector<lane> lanes_;
    std::map<std::pair<std::string, std::uint16_t>, std::size_t> index_;
};

} // namespace tte::rtos
