// Consistent orientation (a stage of prepareSimplification, run when connectivity finds an edge two faces
// run the same way): faces wound against their neighbours made to agree, so that the collapse engine sees
// manifold edges where the surface is manifold.
//
// An edge whose two faces run it the same way (a face flipped by an exporter, a mirrored part joined
// badly) is non-manifold to the engine: its vertices never collapse, and their whole neighbourhood stays
// at full resolution (pirate.obj: 60 such edges froze ~200 faces at 1/100). Orientation is propagated
// across every edge with exactly two faces, from the lowest-numbered face of each connected part; the
// part's faces that disagree with the majority are flipped, so a consistently wound part — inside-out or
// not — is never touched. A part that cannot be oriented (a Möbius strip) keeps the edges where the
// propagation met itself non-manifold. Flipping a face swaps its last two corners and toggles
// WedgeMesh::faceFlipped; toIndexedMesh writes the input's own winding back. The region path orients
// each region, then its last whole-mesh pass whatever the regions left disagreeing across their borders.
#pragma once

#include <cstddef>

#include "lodkit/wedge_mesh.h"

namespace lodkit::detail {

// Flips the minority-wound faces of every connected part of *mesh, toggling their faceFlipped; returns
// how many it flipped (faceFlipped stays empty when none ever was). O(corners), deterministic.
size_t orientConsistently(WedgeMesh* mesh);

}  // namespace lodkit::detail
