// The ACC components (paper Fig. 8/9): filled in when the control laws land.
#include "cosim/components/builtin.h"

namespace tte::components {

std::vector<component_spec> acc_components() { return {}; }

} // namespace tte::components
