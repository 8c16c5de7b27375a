#pragma once
// Software-layer components (paper §3.2: the role of the C code generated from the Simulink
// model): the body of a time-triggered task, as a plain C++ object with named input and
// output signals and named parameters. No SystemC here: the elaboration (cosim/elab/nodes)
// binds the signals to the PE's shared memory, runs step() when a job starts and publishes
// the outputs when the job finishes.
//
// A component is looked up by its kind ("acc.upper") in the catalogue; the scenario loader
// checks a task's `component:` and `params:` against the spec (unknown kind or parameter,
// wrong unit) before anything is built.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/scenario/physical_units.h"

namespace tte::components {

struct param_spec {
    std::string name;
    cosim::physical kind = cosim::physical::dimensionless;
    double value = 0;                 // default, SI
    std::string help;
};

using param_values = std::map<std::string, double>;   // every param of the spec, SI

class component {
  public:
    virtual ~component() = default;
    // `in`: the current values of spec.inputs, in order; `out`: spec.outputs, in order, holding
    // the values of the previous step (0 before the first). Deterministic; no allocation.
    virtual void step(const double* in, double* out) = 0;
};

struct component_spec {
    std::string kind;
    std::string summary;
    std::vector<param_spec> params;
    std::vector<std::string> inputs, outputs;   // signal names in the PE's shared memory
    // Checks a complete parameter set (e.g. a limit that must be negative); empty = fine.
    std::function<std::vector<std::string>(const param_values&)> check;
    std::function<std::unique_ptr<component>(const param_values&)> make;
};

// Every built-in component, sorted by kind.
const std::vector<component_spec>& catalogue();
const component_spec* find_component(std::string_view kind);
// The spec's defaults with `given` applied (names must be params of the spec).
param_values with_defaults(const component_spec& spec, const param_values& given);

} // namespace tte::components
