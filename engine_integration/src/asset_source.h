// asset_source.h — what lodkit_asset_write (asset_write.cpp) needs of a loaded lodkit_asset (asset.cpp).
#pragma once

#include "lodkit.h"
#include "lodkit/asset.h"

namespace lodkit::capi {

// The reader's model of the file the asset was loaded from.
const Asset& sourceOf(const lodkit_asset& asset);

// The context the asset was loaded with (its allocator, its messages).
lodkit_context* contextOf(const lodkit_asset& asset);

}  // namespace lodkit::capi
