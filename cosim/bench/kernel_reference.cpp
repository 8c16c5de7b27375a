#include "cosim/bench/kernel_reference.h"

#include <chrono>
#include <ctime>

#include <systemc>

namespace tte::cosim {
namespace {

class notifier : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(notifier);
    notifier(sc_core::sc_module_name name, std::uint64_t count) : sc_core::sc_module(name), left_(count) {
        SC_METHOD(step);
        sensitive << event_;
        dont_initialize();
        event_.notify(step_);
    }
    std::uint64_t done() const { return done_; }

  private:
    void step() {
        ++done_;
        if (--left_ > 0) event_.notify(step_);
    }
    sc_core::sc_event event_;
    const sc_core::sc_time step_ = sc_core::sc_time::from_value(1000);   // 1 ns at 1 ps resolution
    std::uint64_t left_;
    std::uint64_t done_ = 0;
};

} // namespace

kernel_reference_result run_kernel_reference(std::uint64_t count) {
    notifier n("kernel_reference", count);
    const std::uint64_t delta0 = sc_core::sc_delta_count();
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    sc_core::sc_start();   // until the last notification has run
    kernel_reference_result r;
    r.cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.notifications = n.done();
    r.delta_cycles = sc_core::sc_delta_count() - delta0;
    return r;
}

} // namespace tte::cosim
