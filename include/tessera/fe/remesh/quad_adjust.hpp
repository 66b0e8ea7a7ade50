#pragma once
// Quad element adjustment (thesis §2.2.4): the dual mesh has rhombic quads, turned diagonally to
// their neighbours; their nodes have odd degree (3 and 5) where the regular grid's have 4. Such a
// quad goes by contracting its diagonal between the two lower-degree nodes into one node, which
// leaves four quads of one orientation.
#include <array>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/fe/remesh/dual_mesh.hpp"

namespace tessera::fe {

/// Collapses every rhombic quad of `mesh` (interior nodes of degrees low, high, low, high, all
/// odd); repeated until none is left. Returns how many went. Nodes left unused are removed.
int remove_rhombi(QuadMesh& mesh);

/// Merges pairs of triangles sharing an edge into quads where the quad's angles lie within
/// 30..150 degrees and it is no flatter than 20 degrees of warping (the rim trim leaves such pairs
/// where the rim crosses the grid), best quads first. Returns how many quads were made.
int pair_triangles(QuadMesh& mesh);

/// Removes triangles in pairs through the quads between them: two triangles joined by a path of
/// 1..`max_quads` quads (through shared edges) bound a polygon of 2k + 4 edges, split anew into
/// k + 1 quads (the triangle moved through the quad strip until it meets the other). Where the rim
/// runs across the grid the trim leaves one triangle per flat corner, rarely two side by side
/// (pair_triangles' case), and the grid's straight runs inside the rim give the polygon flat
/// corners: its nodes off the rim (where their elements lie flat) move in its plane to the best
/// shape of the elements at them. Only where every new quad and every element at a moved node
/// then lies within 30..150 degrees and 20 degrees of warping, orientation kept (one out of that
/// already gets no worse). Shorter paths first, then the best shapes; repeated until nothing
/// changes. Returns how many pairs of triangles went.
int pair_triangles_through_quads(QuadMesh& mesh, int max_quads = 4);

/// Makes each triangle a quad by splitting the strip of quads (1..`max_quads`, the shortest)
/// between one of its edges and the rim down the middle: the triangle gets a node in the middle
/// of that edge, each quad of the strip becomes two, and the rim edge at the end gets a node. A
/// mesh of quads has an even number of boundary edges, so a part whose rim has an odd number
/// keeps one triangle however the others pair; this adds the rim node it lacks. The new node of
/// the triangle lies on its old edge (a corner of 180 degrees) for the shape repair to move.
/// A strip that meets another triangle ends there, and that triangle gets the last node (two
/// triangles in regions a T-joint line or a crease keeps apart from any pairing). A strip crosses
/// a T-joint line where the elements standing on it are quads one element high (their opposite
/// edge on the rim): each is split in two, foot to top, and the strip goes on in the element most
/// nearly in its plane. Returns how many triangles became quads.
int pair_triangles_with_rim(QuadMesh& mesh, int max_quads = 12);

/// The same for triangle `t` (a face index) alone; false where it is no triangle or has no strip
/// to the rim.
bool pair_triangle_with_rim(QuadMesh& mesh, int t, int max_quads = 12);

/// The triangles (face indices) of `mesh` that pair_triangle_with_rim would make quads.
std::vector<int> triangles_with_strip_to_rim(const QuadMesh& mesh, int max_quads = 12);

/// Splits each quad whose diagonal runs along one of `lines` (within `tolerance`) into the two
/// triangles on either side of it: where a crease or T-joint line crosses the grid diagonally,
/// the nodes snapped onto it make such quads, folded along the line at a crease and leaving no
/// edge on it for the sheet standing there at a T-joint. Returns how many were split.
int split_on_feature_diagonals(QuadMesh& mesh, std::span<const std::array<glm::dvec3, 2>> lines, double tolerance);

/// Merges the two nodes of every edge shorter than `min_length` of an element with an angle
/// outside 30..150 degrees into the first of them:
/// a quad with such an edge becomes a triangle, a triangle goes, as does an element left on the
/// nodes of another. Returns how many edges went. Nodes left unused are removed.
int collapse_short_edges(QuadMesh& mesh, double min_length);

/// Splits each quad with a corner straighter than `flat_deg` (three corners in a row, along a
/// crease or the rim, where no node move opens it) into the two triangles on the diagonal from
/// that corner, where both keep every angle within `min_deg`..180 - `min_deg`, or where the
/// corner is beyond 175 degrees (a degenerate quad) and the triangles are nearer 30..150 with no
/// angle below 10. Returns how many were split.
int split_flat_quads(QuadMesh& mesh, double flat_deg = 165.0, double min_deg = 30.0);

/// Closes each boundary loop of 3..`max_nodes` nodes for which `is_hole` (given the loop's node
/// positions) says it is a hole of the new mesh, not the part's own rim: quads fanning from the
/// corner that gives the best worst angle, and a triangle where the loop is odd. Loops through a
/// node where two boundary edges leave are left. Returns how many loops were closed.
int close_small_holes(QuadMesh& mesh, int max_nodes, const std::function<bool(std::span<const glm::dvec3>)>& is_hole);

/// Fills each notch of the boundary, a boundary node b between boundary nodes a and c (a -> b ->
/// c along the rim) for which `is_notch(a, b, c)` says b sticks into the part (where the sheets of
/// a part are joined at the rim, one sheet's corner can be cut off), with the triangle b, a, c.
/// Nodes of a notch filled are not used for another. Returns how many were filled.
int fill_rim_notches(QuadMesh& mesh, const std::function<bool(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&)>& is_notch);

/// Bridges each slit of the boundary, where the new mesh is cut open through the part: two
/// boundary edges a -> b and c -> d (as the faces run) facing each other, b within `reach` of c
/// and a of d, get the quad b, a, d, c where `is_slit(b, a, d, c)` says the part lies between
/// them (the nearest pair for each edge). Nodes of a slit bridged are not used for another.
/// Returns how many were bridged.
int bridge_rim_slits(QuadMesh& mesh, double reach,
                     const std::function<bool(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&)>& is_slit);

/// Drops the nodes no face uses, renumbering the faces.
void drop_unused_nodes(QuadMesh& mesh);

/// Node degrees (edges at each node) and which nodes are on the boundary.
std::vector<int> node_degrees(const QuadMesh& mesh, std::vector<char>* boundary = nullptr);

}  // namespace tessera::fe
