#pragma once
// The built-in components, one function per family (each in its own folder); the catalogue
// (component.h) collects them.
#include <vector>

#include "cosim/components/component.h"

namespace tte::components {

std::vector<component_spec> signal_components();   // signal/: gain, limit (generic glue)
std::vector<component_spec> acc_components();      // acc/: the adaptive cruise control

inline std::vector<component_spec> builtin_components() {
    std::vector<component_spec> v = signal_components();
    for (component_spec& c : acc_components()) v.push_back(std::move(c));
    return v;
}

} // namespace tte::components
