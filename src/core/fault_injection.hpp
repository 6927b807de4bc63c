// Fault injection for the robustness tests. The environment variable
//   HVISIM_FAULT_INJECT=<fault>@<step>
// asks for one fault at one step; the code that can fail that way asks
// fault_requested(). Faults: "interrupt" (raise SIGINT after the step),
// "checkpoint-write" (die half-way through writing that step's checkpoint),
// "rank-error" (an exception on the last MPI rank alone, before that step).
// Without the variable nothing changes.
#pragma once

#include <cstdint>
#include <string_view>

namespace hvisim {

bool fault_requested(std::string_view fault, std::int64_t step);

}  // namespace hvisim
