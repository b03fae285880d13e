// chain_options.h — lodkit_chain_options as the C ABI's chain (chain.cpp) and asset writer
// (asset_write.cpp) read it.
#pragma once

#include "lodkit.h"
#include "lodkit/simplify.h"

namespace lodkit::capi {

// The levels without targets: 1/2, 1/4, 1/8, 1/16 of the input's triangles.
extern const double kDefaultRatios[4];

// Copies the caller's options (NULL: the defaults; an older struct_size: the defaults for what it lacks)
// into *options and checks every field; on failure records the message in the context.
lodkit_result readOptions(lodkit_context* context, const lodkit_chain_options* given,
                          lodkit_chain_options* options);

// The core's options for checked chain options: metric, placement, locks, vetoes, threads. Targets and
// attribute weights are the caller's to set.
SimplifyOptions coreOptions(const lodkit_chain_options& options);

}  // namespace lodkit::capi
