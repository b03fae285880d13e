// Non-manifold vertices split into manifold fans (a stage of prepareSimplification, run when connectivity
// finds a complex vertex; issue 14, item 2).
//
// The collapse engine never collapses an edge at a complex vertex — one where several fans of faces meet
// at a point (a "bow-tie"), or one on an edge of three or more faces — so each such vertex froze its whole
// neighbourhood at full resolution (pirate.obj stopped at ~200 faces at 1/100). Here the faces around each
// complex vertex are grouped into fans, joined only across edges of exactly two faces; the first fan keeps
// the vertex and every other fan gets a vertex of its own at the same position, its corners' wedges copied
// (same attributes, same source). The copies and the original are locked (WedgeMesh::vertexLocked): they
// never move, so the output keeps them at one position — the junction stays welded where it was — while
// their neighbours collapse onto them like onto any locked vertex. An edge of three or more faces becomes
// a boundary edge of each of its sheets, its endpoints split per sheet the same way.
// A vertex whose sheets meet along such an edge but join again elsewhere around it (one fan) cannot be
// split into fans; it stays complex. Frozen vertices (a region's border) are never split.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lodkit/wedge_mesh.h"

namespace lodkit::detail {

// Splits every non-frozen vertex of *mesh with two or more fans; `partner` is edgePartners(*mesh)
// (connectivity.h), `frozen` per vertex or null. Returns the vertices added (0 leaves *mesh untouched).
// O(corners), deterministic: new vertices and wedges are appended in vertex order, then fan order.
size_t splitNonManifoldVertices(WedgeMesh* mesh, const std::vector<uint32_t>& partner, const uint8_t* frozen);

// The copies of split vertices, from this run or an earlier one (a chain's previous level, a region's
// whole mesh): locked vertices at bitwise the same position. Per vertex, the next vertex of its copies in
// a cycle (itself when it has none); empty when no two locked vertices share a position. O(L log L) for
// L locked vertices.
std::vector<uint32_t> weldedCopies(const WedgeMesh& mesh);

}  // namespace lodkit::detail
