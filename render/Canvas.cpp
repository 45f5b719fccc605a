#include "render/Canvas.h"

#include <cmath>

namespace rotorsim {

namespace {
ColorVertex vertex(Point2 p, Rgba8 c) { return {p.x, p.y, c.r, c.g, c.b, c.a}; }
Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
Point2 operator*(float s, Point2 a) { return {s * a.x, s * a.y}; }
Point2 unitNormal(Point2 a, Point2 b) {
  const float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
  return len > 0 ? Point2{-dy / len, dx / len} : Point2{0, 0};
}
}  // namespace

void Canvas::fillTriangle(Point2 a, Point2 b, Point2 c, Rgba8 ca, Rgba8 cb, Rgba8 cc) {
  vertices.push_back(vertex(a, ca));
  vertices.push_back(vertex(b, cb));
  vertices.push_back(vertex(c, cc));
}

void Canvas::fillRect(float x0, float y0, float x1, float y1, Rgba8 color) {
  fillTriangle({x0, y0}, {x1, y0}, {x1, y1}, color);
  fillTriangle({x0, y0}, {x1, y1}, {x0, y1}, color);
}

void Canvas::strokeRect(float x0, float y0, float x1, float y1, float width, Rgba8 color) {
  const float h = width / 2;
  fillRect(x0 - h, y0 - h, x1 + h, y0 + h, color);
  fillRect(x0 - h, y1 - h, x1 + h, y1 + h, color);
  fillRect(x0 - h, y0 + h, x0 + h, y1 - h, color);
  fillRect(x1 - h, y0 + h, x1 + h, y1 - h, color);
}

void Canvas::fillConvex(const std::vector<Point2>& points, Rgba8 color) {
  for (std::size_t k = 1; k + 1 < points.size(); ++k) fillTriangle(points[0], points[k], points[k + 1], color);
}

void Canvas::fillCircle(Point2 centre, float radius, Rgba8 color) {
  const int n = std::max(12, int(radius * 2));
  std::vector<Point2> p(n);
  for (int k = 0; k < n; ++k) {
    const float a = float(2 * M_PI * k / n);
    p[k] = {centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
  }
  fillConvex(p, color);
}

void Canvas::line(Point2 a, Point2 b, float width, Rgba8 color) { polyline({a, b}, width, color); }

void Canvas::polyline(const std::vector<Point2>& points, float width, Rgba8 color, bool closed) {
  polyline(points, std::vector<Rgba8>(points.size(), color), width);
  if (closed && points.size() > 2) polyline({points.back(), points.front(), points[1]}, std::vector<Rgba8>(3, color), width);
}

void Canvas::polyline(const std::vector<Point2>& pts, const std::vector<Rgba8>& colors, float width) {
  const std::size_t n = pts.size();
  if (n < 2) return;
  const float h = width / 2;
  // Offset of each point: the mitre of the two segment normals, limited to 2 widths.
  std::vector<Point2> left(n), right(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 nPrev = k > 0 ? unitNormal(pts[k - 1], pts[k]) : unitNormal(pts[k], pts[k + 1]);
    const Point2 nNext = k + 1 < n ? unitNormal(pts[k], pts[k + 1]) : nPrev;
    Point2 m = nPrev + nNext;
    const float len = std::sqrt(m.x * m.x + m.y * m.y);
    if (len < 1e-3f) m = nNext;
    else m = (1.0f / len) * m;
    float cosHalf = m.x * nNext.x + m.y * nNext.y;
    float scale = cosHalf > 0.25f ? h / cosHalf : h;  // beyond the limit: no mitre
    if (scale > 2 * width) scale = 2 * width;
    left[k] = pts[k] + scale * m;
    right[k] = pts[k] - scale * m;
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (pts[k].x == pts[k + 1].x && pts[k].y == pts[k + 1].y) continue;
    fillTriangle(left[k], left[k + 1], right[k + 1], colors[k], colors[k + 1], colors[k + 1]);
    fillTriangle(left[k], right[k + 1], right[k], colors[k], colors[k + 1], colors[k]);
  }
}

void Canvas::dashedPolyline(const std::vector<Point2>& pts, float width, Rgba8 color, float dash, float gap) {
  float phase = 0;  // distance into the current dash+gap period
  bool on = true;
  std::vector<Point2> piece;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    Point2 a = pts[k];
    const Point2 b = pts[k + 1];
    float remaining = std::hypot(b.x - a.x, b.y - a.y);
    const Point2 dir = remaining > 0 ? (1.0f / remaining) * (b - a) : Point2{0, 0};
    if (on && piece.empty()) piece.push_back(a);
    while (remaining > 0) {
      const float left = (on ? dash : gap) - phase;
      if (left > remaining) {
        phase += remaining;
        a = b;
        remaining = 0;
      } else {
        a = a + left * dir;
        remaining -= left;
        phase = 0;
        if (on) {
          piece.push_back(a);
          polyline(piece, width, color);
          piece.clear();
        } else {
          piece.push_back(a);
        }
        on = !on;
      }
    }
    if (on) piece.push_back(b);
  }
  if (on && piece.size() > 1) polyline(piece, width, color);
}

void Canvas::circle(Point2 centre, float radius, float width, Rgba8 color) {
  const int n = std::max(24, int(radius));
  std::vector<Point2> p(n);
  for (int k = 0; k < n; ++k) {
    const float a = float(2 * M_PI * k / n);
    p[k] = {centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
  }
  polyline(p, width, color, true);
}

}  // namespace rotorsim
