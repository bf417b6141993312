// The string rig's complete evolving state (ves::StringRigState: every node, point, reel,
// command, the thermal, electric and Coulomb state and the spacecraft attitude) in a checkpoint
// file, under variables named "rig.*". Doubles round-trip bitwise, so a rig restored from the
// file continues exactly as the one that wrote it (StringRig::restore_state).
#pragma once

#include "io/state_file.hpp"
#include "physics/string/string_rig.hpp"

namespace ves::app {

void put_rig_state(io::StateFileWriter& w, const StringRigState& s);
// Reads into `s`, which must come from a rig of the same topology (its array sizes are the
// expected shapes): a file of another rig is a StateFileError of kind kShapeMismatch naming
// the variable.
void get_rig_state(const io::StateFileReader& r, StringRigState& s);

}  // namespace ves::app
