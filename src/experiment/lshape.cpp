// The L's interior share and stroke coverage (lshape.hpp). Each step is written in the order the
// measure was first defined in (a Python script of the L study, from the runs' summary.json), with
// std::hypot for its math.hypot and math.dist and std::nearbyint for its round (half to even),
// so the figures first published from that script keep their meaning.
#include "experiment/lshape.hpp"

#include <algorithm>
#include <cmath>

namespace zt::exp {
namespace {

Vec2 at(const desc::ShapePoint& a, const desc::ShapePoint& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// Within `reach` of the piece and beside it: the foot of the perpendicular from p lies on it.
bool besidePiece(const Vec2& p, const Piece& s, double reach) {
  const double dx = s.to.x() - s.from.x(), dy = s.to.y() - s.from.y();
  const double t = ((p.x() - s.from.x()) * dx + (p.y() - s.from.y()) * dy) / (dx * dx + dy * dy);
  if (t < 0.0 || t > 1.0) return false;
  return std::hypot(p.x() - (s.from.x() + t * dx), p.y() - (s.from.y() + t * dy)) <= reach;
}

// Beside a piece, or within reach of a piece's end: the stroke's outline with round joints, so a
// puck at the outer side of the corner (beside neither arm) is still on the stroke.
bool onStroke(const Vec2& p, const std::vector<Piece>& pieces, double reach) {
  for (const Piece& s : pieces)
    if (besidePiece(p, s, reach)) return true;
  for (const Piece& s : pieces)
    if (std::hypot(p.x() - s.from.x(), p.y() - s.from.y()) <= reach ||
        std::hypot(p.x() - s.to.x(), p.y() - s.to.y()) <= reach)
      return true;
  return false;
}

// Inside or on the edge of the triangle abc, whichever way it turns.
bool inTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double s1 = cross(a, b, p), s2 = cross(b, c, p), s3 = cross(c, a, p);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

// How far from the centreline a puck's centre may lie for the puck to touch the stroke.
double strokeReach(const desc::ShapePrimitive& polyline) {
  return polyline.width / 2 + kPuckHalfSide;
}

const desc::ShapePrimitive* onlyPolyline(const desc::ShapeDescription& shape) {
  const desc::ShapePrimitive* found = nullptr;
  for (const desc::ShapePrimitive& p : shape.primitives) {
    if (p.type != desc::ShapeType::Polyline) continue;
    if (found != nullptr) return nullptr;
    found = &p;
  }
  return found;
}

}  // namespace

std::vector<Piece> centrelinePieces(const std::vector<desc::ShapePoint>& points) {
  std::vector<Piece> out;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const desc::ShapePoint &a = points[i], &b = points[i + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (!(length > 0.0)) continue;  // a repeated point adds no stroke (and no direction)
    const int n = std::max(1, static_cast<int>(std::nearbyint(length / kPieceLength)));
    for (int k = 0; k < n; ++k)
      out.push_back(
          {at(a, b, static_cast<double>(k) / n), at(a, b, static_cast<double>(k + 1) / n)});
  }
  return out;
}

std::optional<double> interiorShare(const std::vector<Vec2>& pucks,
                                    const desc::ShapePrimitive& polyline) {
  if (polyline.points.size() != 3 || pucks.empty()) return std::nullopt;
  const std::vector<Piece> pieces = centrelinePieces(polyline.points);
  const auto corner = [&](std::size_t i) {
    return Vec2{polyline.points[i].x, polyline.points[i].y};
  };
  const double reach = strokeReach(polyline);
  int inside = 0;
  for (const Vec2& p : pucks)
    if (inTriangle(p, corner(0), corner(1), corner(2)) && !onStroke(p, pieces, reach)) ++inside;
  return static_cast<double>(inside) / static_cast<double>(pucks.size());
}

std::optional<double> strokeCoverage(const std::vector<Vec2>& pucks,
                                     const desc::ShapePrimitive& polyline) {
  const std::vector<Piece> pieces = centrelinePieces(polyline.points);
  if (pieces.empty()) return std::nullopt;
  const double reach = strokeReach(polyline);
  const auto built = std::count_if(pieces.begin(), pieces.end(), [&](const Piece& s) {
    return std::any_of(pucks.begin(), pucks.end(),
                       [&](const Vec2& p) { return besidePiece(p, s, reach); });
  });
  return static_cast<double>(built) / static_cast<double>(pieces.size());
}

LShapeMeasures measureLShape(const std::optional<desc::ShapeDescription>& shape,
                             const std::vector<Vec2>& pucks) {
  const desc::ShapePrimitive* line = shape ? onlyPolyline(*shape) : nullptr;
  if (line == nullptr) return {};
  return {interiorShare(pucks, *line), strokeCoverage(pucks, *line)};
}

}  // namespace zt::exp
