// Compiles lodkit_meshopt's declarations (engine_integration/meshopt/meshopt_simplifier.h, 0.18 set)
// after Debian's meshoptimizer.h 0.18: a C function declared twice with different parameters is an
// error, so a signature that drifts from meshoptimizer's fails the build. Nothing runs.
#include <meshoptimizer.h>

#define LODKIT_MESHOPT_ABI 180
#include "meshopt_simplifier.h"

static_assert(MESHOPTIMIZER_VERSION == 180, "the check is against meshoptimizer 0.18's header");
static_assert(meshopt_SimplifyLockBorder == 1, "option bits as lodkit.h's lodkit_Simplify*");
