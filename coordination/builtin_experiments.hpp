#pragma once

namespace icosa::coordination {

// Registers every experiment kind icosa ships (`icosa learn coordinate` calls it once at
// start-up; calling it again is harmless).
void register_coordination_experiments();

}  // namespace icosa::coordination
