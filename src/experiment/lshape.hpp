#pragma once
// How well the final pucks form an L, from its centreline (the one polyline of the field's shape
// file). The paper (§IV-A) says that at the default puck range "the interior of the shape is not
// well-formed"; the proportion in the goal does not see that (pucks piled on one arm count as much
// as pucks along the whole L). Two measures, in summary.json and runs.csv:
//   l_interior_share:  the share of the pucks inside the L's concavity (the triangle its three
//                      points span) and off the stroke: gathered across the inner corner instead
//                      of along the arms;
//   l_stroke_coverage: the centreline cut into kPieceLength pieces; a piece is built when a puck
//                      lies on the stroke beside it; built pieces / pieces.
// "On the stroke" is within half the stroke's width plus half a puck's side of the centreline.
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "description/shape_loader.hpp"

namespace zt::exp {

inline constexpr const char* kInteriorShareKey = "l_interior_share";    // summary.json, runs.csv
inline constexpr const char* kStrokeCoverageKey = "l_stroke_coverage";  // summary.json, runs.csv

inline constexpr double kPieceLength = 0.05;    // m of centreline per piece (about 1.5 pucks)
inline constexpr double kPuckHalfSide = 0.016;  // m, half a 4x4 brick's side (docs/hardware.md)

struct Piece {
  Vec2 from;  // m, arena frame
  Vec2 to;    // m
};

// Each segment of the centreline cut into round(length / kPieceLength) equal pieces (at least
// one), in order; a segment of no length has none.
std::vector<Piece> centrelinePieces(const std::vector<desc::ShapePoint>& points);

// The share of `pucks` (m, arena frame) inside the triangle of the polyline's three points and
// off its stroke; none for a polyline of other than three points or for no pucks.
std::optional<double> interiorShare(const std::vector<Vec2>& pucks,
                                    const desc::ShapePrimitive& polyline);

// Built pieces / pieces of the polyline's centreline; none when it has no length.
std::optional<double> strokeCoverage(const std::vector<Vec2>& pucks,
                                     const desc::ShapePrimitive& polyline);

struct LShapeMeasures {
  std::optional<double> interior_share;   // 0..1
  std::optional<double> stroke_coverage;  // 0..1
};

// Both measures of the field's shape when its primitives hold exactly one polyline; none without
// a shape file or with no polyline or several (which one would be the L?).
LShapeMeasures measureLShape(const std::optional<desc::ShapeDescription>& shape,
                             const std::vector<Vec2>& pucks);

}  // namespace zt::exp
