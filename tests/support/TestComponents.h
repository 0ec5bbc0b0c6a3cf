#pragma once
// Components compiled into the test suite and registered as built-ins, so that tests of the
// framework (scenes, reflection) run without loading any plugin.

#include <weft/Registry.h>

namespace weft::test {

// One component of each kind, each declaring a parameter of every type:
//   test_force, test_integrator, test_collider, test_constraint
// with the parameters (name: type, default, range, unit)
//   flag: bool, false
//   count: int, 3, [0, 10]
//   strength: real, 1.5, [0, 100], "N"
//   direction: vec3, (0, 0, 1)
//   mode: enum {calm, gusty, wild}, calm
//   label: string, "none"
//   data_file: file, ""
//   indices: int_list, {}, each element >= 0
// (test_integrator also has the Integrator's dt = 0.001 s in [1e-7, 0.1] and substeps = 1)
// and the action `kick` with one argument, amount: real, 1.0, [0, 10], which adds the amount
// to the parameter `strength`.
void addTestComponents(Registry& registry);

// Minimal stand-ins under the standard components' names, with the parameters the scene
// format's example uses, so that the example loads as written without the standard plugins:
//   semi_implicit_euler (integrator): dt, substeps, viscosity (real, 1, [0, 1])
//   springs (force): no parameters
//   gravity (force): g (vec3, (0, -9.81, 0))
//   wind (force): force (vec3, (0, 0, 0), N on each particle)
//   plane (collider): point (vec3, (0, -10, 0)), normal (vec3, (0, 1, 0))
//   sphere (collider): center (vec3, (0, 0, 0)), radius (real, 1, > 0)
//   pins (constraint): vertices (int_list, {}), action release (no arguments)
void addStandardStandIns(Registry& registry);

}  // namespace weft::test
