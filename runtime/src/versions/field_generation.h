// Per-process change counters of the state fields, behind mssp::cached(): every load into a
// field and every local write bumps it.
#pragma once

namespace mssp {
void bump_field_generation(int field);
}  // namespace mssp
