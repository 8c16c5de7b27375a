#include "cosim/scenario/scenario.h"

namespace tte::cosim {

const device_config* scenario::find_device(const std::string& n) const {
    const int i = device_index(n);
    return i < 0 ? nullptr : &network.devices[static_cast<std::size_t>(i)];
}

int scenario::device_index(const std::string& n) const {
    for (std::size_t i = 0; i < network.devices.size(); ++i)
        if (network.devices[i].name == n) return static_cast<int>(i);
    return -1;
}

} // namespace tte::cosim
