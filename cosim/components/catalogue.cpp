#include <algorithm>

#include "cosim/components/component.h"
#include "cosim/components/builtin.h"

namespace tte::components {

const std::vector<component_spec>& catalogue() {
    static const std::vector<component_spec> all = [] {
        std::vector<component_spec> v = builtin_components();
        std::sort(v.begin(), v.end(), [](const component_spec& a, const component_spec& b) { return a.kind < b.kind; });
        return v;
    }();
    return all;
}

const component_spec* find_component(std::string_view kind) {
    for (const component_spec& c : catalogue())
        if (c.kind == kind) return &c;
    return nullptr;
}

param_values with_defaults(const component_spec& spec, const param_values& given) {
    param_values out;
    for (const param_spec& p : spec.params) {
        const auto it = given.find(p.name);
        out[p.name] = it != given.end() ? it->second : p.value;
    }
    return out;
}

} // namespace tte::components
