// observer_hub calls each observer only for the hooks it was added with, in the order of
// adding; hooks_of<T>() finds the hooks a final class overrides and gives every hook for a
// class that is not final.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ttethernet/core/observer.h"

namespace tte {
namespace {

// Not final: hooks_of gives every hook.
struct logger : network_observer {
    std::string name;
    std::vector<std::string>* log;
    logger(std::string n, std::vector<std::string>* l) : name(std::move(n)), log(l) {}
    void note(const char* hook) { log->push_back(name + "." + hook); }
    void on_transmit(port_id, const frame&, ps_t, ps_t) override { note("transmit"); }
    void on_abort(port_id, const frame&, ps_t, ps_t) override { note("abort"); }
    void on_receive(port_id, const frame&, ps_t, ps_t) override { note("receive"); }
    void on_drop(port_id, const frame&, drop_reason, ps_t) override { note("drop"); }
    void on_corrupt(port_id, const frame&, ps_t, ps_t) override { note("corrupt"); }
    void on_deliver(std::uint16_t, const frame&, ps_t) override { note("deliver"); }
    void on_sync_state(std::uint16_t, sync_state, sync_state, const char*, ps_t) override { note("sync_state"); }
    void on_clock_step(std::uint16_t, ps_t, const char*, ps_t) override { note("clock_step"); }
};

void every_hook(network_observer& o) {
    const frame f{};
    o.on_transmit({}, f, 0, 1);
    o.on_abort({}, f, 0, 1);
    o.on_receive({}, f, 0, 1);
    o.on_drop({}, f, drop_reason::queue_full, 1);
    o.on_corrupt({}, f, 0, 1);
    o.on_deliver(0, f, 1);
    o.on_sync_state(0, sync_state::integrate, sync_state::sync, "", 1);
    o.on_clock_step(0, 5, "", 1);
}

TEST(observer_hub, calls_each_observer_for_its_hooks_only_in_the_order_added) {
    std::vector<std::string> log;
    logger a("a", &log), b("b", &log), c("c", &log);
    observer_hub hub;
    hub.add(&a, hook::receive | hook::deliver);
    hub.add(&b);   // every hook
    hub.add(&c, hook::clock_step | hook::transmit);
    every_hook(hub);
    const std::vector<std::string> expected = {
        "b.transmit", "c.transmit", "b.abort", "a.receive", "b.receive", "b.drop",
        "b.corrupt",  "a.deliver",  "b.deliver", "b.sync_state", "b.clock_step", "c.clock_step",
    };
    EXPECT_EQ(log, expected);
}

TEST(observer_hub, an_observer_added_for_no_hook_is_never_called) {
    std::vector<std::string> log;
    logger a("a", &log);
    observer_hub hub;
    hub.add(&a, 0);
    every_hook(hub);
    EXPECT_TRUE(log.empty());
}

// A final class that overrides two hooks, one of them through an intermediate base.
struct receive_base : network_observer {
    void on_receive(port_id, const frame&, ps_t, ps_t) override {}
};
struct receive_and_drop final : receive_base {
    void on_drop(port_id, const frame&, drop_reason, ps_t) override {}
};

TEST(hooks_of, a_final_class_gets_the_hooks_it_or_a_base_overrides) {
    static_assert(hooks_of<receive_and_drop>() == (hook::receive | hook::drop));
    static_assert(hooks_of<receive_base>() == hook::all);   // not final: a subclass may override more
    static_assert(hooks_of<logger>() == hook::all);
    static_assert(hooks_of<network_observer>() == hook::all);
    static_assert(hooks_of<observer_hub>() == hook::all);
    SUCCEED();
}

} // namespace
} // namespace tte
