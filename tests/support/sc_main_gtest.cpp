// Test entry point: libsystemc owns main(), so GoogleTest runs from sc_main. SystemC
// warnings and errors become test failures.
#include <gtest/gtest.h>

#include <systemc>

namespace {
void report_to_gtest(const sc_core::sc_report& r, const sc_core::sc_actions& actions) {
    if (r.get_severity() >= sc_core::SC_WARNING)
        ADD_FAILURE() << "SystemC " << (r.get_severity() == sc_core::SC_WARNING ? "warning" : "error") << ": "
                      << r.get_msg_type() << ": " << r.get_msg();
    sc_core::sc_report_handler::default_handler(r, actions & ~sc_core::SC_STOP & ~sc_core::SC_ABORT);
}
} // namespace

int sc_main(int argc, char** argv) {
    sc_core::sc_set_time_resolution(1, sc_core::SC_PS);
    sc_core::sc_report_handler::set_handler(report_to_gtest);
    sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
