// Checks between sections: the projectile must fit on the plates, and the particle spacing must
// resolve both the plates and the projectile.
#pragma once

#include <toml++/toml.h>

#include "scenario/diagnostics.hpp"
#include "scenario/scenario.hpp"

namespace hvisim {

// root is the parsed file, for the positions of the values in messages. Values left at 0 because they
// were missing or invalid (and already reported) are not compared.
void check_consistency(const Scenario& scenario, const toml::table& root, Diagnostics& diagnostics);

}  // namespace hvisim
