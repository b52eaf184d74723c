#include "port/host/namosim_import.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/dmath.hpp"
#include "core/geometry/hull.hpp"
#include "core/planner/scene_check.hpp"
#include "port/host/scene_io.hpp"

namespace namo::port::host {

using geometry::Vec2;

namespace {

class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// 2D affine transform [a c e; b d f; 0 0 1] (SVG's matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  Affine operator*(const Affine& o) const {
    return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d, a * o.e + c * o.f + e,
            b * o.e + d * o.f + f};
  }
};

using common::kPi;

std::string localName(const char* name) {
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

// --- number lists ------------------------------------------------------------

class Scanner {
 public:
  explicit Scanner(const char* s) : m_s(s ? s : "") {}
  void skip() {
    while (m_s[m_i] && (std::isspace(static_cast<unsigned char>(m_s[m_i])) || m_s[m_i] == ',')) ++m_i;
  }
  bool atEnd() {
    skip();
    return m_s[m_i] == '\0';
  }
  bool atNumber() {
    skip();
    const char ch = m_s[m_i];
    return ch == '-' || ch == '+' || ch == '.' || std::isdigit(static_cast<unsigned char>(ch));
  }
  char peek() {
    skip();
    return m_s[m_i];
  }
  char take() {
    skip();
    return m_s[m_i] ? m_s[m_i++] : '\0';
  }
  double number() {
    skip();
    // strtod would accept "0.5.5" as 0.5 and leave ".5": exactly SVG's rule.
    char* end = nullptr;
    const double v = std::strtod(m_s + m_i, &end);
    if (end == m_s + m_i) throw ImportError(std::string("expected a number at '") + (m_s + m_i) + "'");
    if (!std::isfinite(v)) throw ImportError("number out of range in path data");
    m_i = static_cast<std::size_t>(end - m_s);
    return v;
  }
  // Arc flags may be written without separators ("a1,1 0 01 ...").
  bool flag() {
    skip();
    const char ch = m_s[m_i];
    if (ch != '0' && ch != '1') throw ImportError("expected an arc flag 0 or 1");
    ++m_i;
    return ch == '1';
  }

 private:
  const char* m_s;
  std::size_t m_i = 0;
};

// --- path data -------------------------------------------------------------------

using Ring = std::vector<Vec2>;

struct PathResult {
  std::vector<Ring> rings;
  bool curved = false;
};

constexpr int kCurveSamples = 8;  // points per curve segment

void arcTo(Ring& ring, Vec2 p0, double rx, double ry, double phiDeg, bool large, bool sweep, Vec2 p1) {
  // SVG 1.1 implementation notes F.6.5: endpoint to centre parameterisation.
  if (rx == 0 || ry == 0 || (p0.x == p1.x && p0.y == p1.y)) {
    ring.push_back(p1);
    return;
  }
  rx = std::fabs(rx);
  ry = std::fabs(ry);
  const double phi = phiDeg * kPi / 180.0;
  const double cp = std::cos(phi), sp = std::sin(phi);
  const double dx = (p0.x - p1.x) / 2, dy = (p0.y - p1.y) / 2;
  const double x1 = cp * dx + sp * dy, y1 = -sp * dx + cp * dy;
  const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
  const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
  if (num < 0) num = 0;
  double k = den > 0 ? std::sqrt(num / den) : 0.0;
  if (large == sweep) k = -k;
  const double cxp = k * rx * y1 / ry, cyp = -k * ry * x1 / rx;
  const double cx = cp * cxp - sp * cyp + (p0.x + p1.x) / 2;
  const double cy = sp * cxp + cp * cyp + (p0.y + p1.y) / 2;
  auto angle = [](double ux, double uy, double vx, double vy) {
    return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  };
  const double t1 = angle(1, 0, (x1 - cxp) / rx, (y1 - cyp) / ry);
  double dt = angle((x1 - cxp) / rx, (y1 - cyp) / ry, (-x1 - cxp) / rx, (-y1 - cyp) / ry);
  if (!sweep && dt > 0) dt -= 2 * kPi;
  if (sweep && dt < 0) dt += 2 * kPi;
  // Radii whose squares overflow (1e200) make the centre NaN: a straight
  // segment then, as for a zero radius (the fuzzer found the int cast of NaN).
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(t1) || !std::isfinite(dt) ||
      !std::isfinite(rx * ry)) {
    ring.push_back(p1);
    return;
  }
  const int n = std::max(2, static_cast<int>(std::ceil(std::fabs(dt) / (kPi / 16))));
  for (int i = 1; i <= n; ++i) {
    const double t = t1 + dt * i / n;
    const double ex = rx * std::cos(t), ey = ry * std::sin(t);
    ring.push_back(i == n ? p1 : Vec2{cp * ex - sp * ey + cx, sp * ex + cp * ey + cy});
  }
}

PathResult parsePath(const char* d) {
  PathResult out;
  Scanner sc(d);
  Ring ring;
  Vec2 cur{}, start{}, lastCtrl{};
  char cmd = 0;
  char prevCmd = 0;
  auto flush = [&] {
    if (ring.size() >= 2) out.rings.push_back(ring);
    ring.clear();
  };
  while (!sc.atEnd()) {
    if (!sc.atNumber()) {
      cmd = sc.take();
      if (!std::strchr("MmLlHhVvZzCcSsQqTtAa", cmd)) throw ImportError(std::string("unsupported path command '") + cmd + "'");
    } else if (cmd == 0) {
      throw ImportError("path data must start with a command");
    }
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vec2 base = rel ? cur : Vec2{};
    switch (std::toupper(static_cast<unsigned char>(cmd))) {
      case 'M': {
        const double x = sc.number(), y = sc.number();
        flush();
        cur = {base.x + x, base.y + y};
        start = cur;
        ring.push_back(cur);
        cmd = rel ? 'l' : 'L';  // further pairs are line-tos
        break;
      }
      case 'L': {
        const double x = sc.number(), y = sc.number();
        cur = {base.x + x, base.y + y};
        ring.push_back(cur);
        break;
      }
      case 'H': {
        const double x = sc.number();
        cur = {rel ? cur.x + x : x, cur.y};
        ring.push_back(cur);
        break;
      }
      case 'V': {
        const double y = sc.number();
        cur = {cur.x, rel ? cur.y + y : y};
        ring.push_back(cur);
        break;
      }
      case 'Z':
        // Z takes no numbers: one after it would never be consumed.
        if (sc.atNumber()) throw ImportError("a number after the path command 'Z'");
        flush();
        cur = start;
        ring.push_back(cur);  // a following command continues from the start
        break;
      case 'C':
      case 'S': {
        Vec2 c1;
        if (std::toupper(static_cast<unsigned char>(cmd)) == 'C') {
          const double x1 = sc.number(), y1 = sc.number();
          c1 = {base.x + x1, base.y + y1};
        } else {
          const bool smooth = std::strchr("CcSs", prevCmd) != nullptr;
          c1 = smooth ? Vec2{2 * cur.x - lastCtrl.x, 2 * cur.y - lastCtrl.y} : cur;
        }
        const double x2 = sc.number(), y2 = sc.number(), x = sc.number(), y = sc.number();
        const Vec2 c2{base.x + x2, base.y + y2}, p{base.x + x, base.y + y};
        for (int i = 1; i <= kCurveSamples; ++i) {
          const double t = static_cast<double>(i) / kCurveSamples, u = 1 - t;
          ring.push_back({u * u * u * cur.x + 3 * u * u * t * c1.x + 3 * u * t * t * c2.x + t * t * t * p.x,
                          u * u * u * cur.y + 3 * u * u * t * c1.y + 3 * u * t * t * c2.y + t * t * t * p.y});
        }
        lastCtrl = c2;
        cur = p;
        out.curved = true;
        break;
      }
      case 'Q':
      case 'T': {
        Vec2 c1;
        if (std::toupper(static_cast<unsigned char>(cmd)) == 'Q') {
          const double x1 = sc.number(), y1 = sc.number();
          c1 = {base.x + x1, base.y + y1};
        } else {
          const bool smooth = std::strchr("QqTt", prevCmd) != nullptr;
          c1 = smooth ? Vec2{2 * cur.x - lastCtrl.x, 2 * cur.y - lastCtrl.y} : cur;
        }
        const double x = sc.number(), y = sc.number();
        const Vec2 p{base.x + x, base.y + y};
        for (int i = 1; i <= kCurveSamples; ++i) {
          const double t = static_cast<double>(i) / kCurveSamples, u = 1 - t;
          ring.push_back({u * u * cur.x + 2 * u * t * c1.x + t * t * p.x, u * u * cur.y + 2 * u * t * c1.y + t * t * p.y});
        }
        lastCtrl = c1;
        cur = p;
        out.curved = true;
        break;
      }
      case 'A': {
        const double rx = sc.number(), ry = sc.number(), phi = sc.number();
        const bool large = sc.flag(), sweep = sc.flag();
        const double x = sc.number(), y = sc.number();
        const Vec2 p{base.x + x, base.y + y};
        arcTo(ring, cur, rx, ry, phi, large, sweep, p);
        cur = p;
        out.curved = true;
        break;
      }
      default: break;
    }
    prevCmd = cmd;
    if (ring.size() > 100000) throw ImportError("path data too long");
  }
  flush();
  return out;
}

double attr(const tinyxml2::XMLElement* e, const char* name, double fallback) {
  const char* v = e->Attribute(name);
  if (!v) return fallback;
  Scanner sc(v);
  return sc.atNumber() ? sc.number() : fallback;
}

// Rings of an element in its own coordinates; empty when it is no shape.
PathResult shapeOf(const tinyxml2::XMLElement* e, const std::string& tag) {
  PathResult r;
  if (tag == "path") return parsePath(e->Attribute("d"));
  if (tag == "rect") {
    const double x = attr(e, "x", 0), y = attr(e, "y", 0), w = attr(e, "width", 0), h = attr(e, "height", 0);
    r.rings.push_back({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}});
  } else if (tag == "circle" || tag == "ellipse") {
    const double cx = attr(e, "cx", 0), cy = attr(e, "cy", 0);
    const double rx = tag == "circle" ? attr(e, "r", 0) : attr(e, "rx", 0);
    const double ry = tag == "circle" ? rx : attr(e, "ry", 0);
    Ring ring;
    for (int i = 0; i < 32; ++i) ring.push_back({cx + rx * std::cos(2 * kPi * i / 32), cy + ry * std::sin(2 * kPi * i / 32)});
    r.rings.push_back(ring);
    r.curved = true;
  } else if (tag == "polygon" || tag == "polyline") {
    Scanner sc(e->Attribute("points"));
    Ring ring;
    while (sc.atNumber()) {
      const double x = sc.number();
      ring.push_back({x, sc.number()});
    }
    r.rings.push_back(ring);
  }
  return r;
}

// --- polygons in metres ------------------------------------------------------------

double area(const Ring& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += geometry::cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

Ring cleaned(Ring p) {
  // Drop the closing duplicate, repeated and collinear points; make ccw.
  Ring q;
  for (const Vec2& v : p) {
    if (q.empty() || geometry::norm(v - q.back()) > 1e-9) q.push_back(v);
  }
  while (q.size() > 1 && geometry::norm(q.front() - q.back()) <= 1e-9) q.pop_back();
  bool changed = true;
  while (changed && q.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < q.size() && q.size() >= 3; ++i) {
      const Vec2 a = q[(i + q.size() - 1) % q.size()], b = q[i], c = q[(i + 1) % q.size()];
      if (std::fabs(geometry::cross(b - a, c - b)) <= 1e-12 * std::max(1.0, geometry::norm(c - a))) {
        q.erase(q.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
  if (area(q) < 0) std::reverse(q.begin(), q.end());
  return q;
}

// Ramer-Douglas-Peucker on the open chain p[first..last]: keeps the
// points farther than tol [m] from the chord.
void simplifyChain(const Ring& p, std::size_t first, std::size_t last, double tol, std::vector<bool>& keep) {
  if (last <= first + 1) return;
  double worst = -1.0;
  std::size_t at = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const Vec2 a = p[first], b = p[last], q = p[i];
    const Vec2 ab = b - a;
    const double len2 = geometry::dot(ab, ab);
    double t = len2 > 0 ? geometry::dot(q - a, ab) / len2 : 0.0;
    t = std::max(0.0, std::min(1.0, t));
    const double d = geometry::norm(q - (a + ab * t));
    if (d > worst) {
      worst = d;
      at = i;
    }
  }
  if (worst <= tol) return;
  keep[at] = true;
  simplifyChain(p, first, at, tol, keep);
  simplifyChain(p, at, last, tol, keep);
}

// A closed ring with the points within tol of their neighbours' chords
// dropped (split at its two farthest-apart points, each half simplified).
Ring simplified(const Ring& p, double tol) {
  if (p.size() < 8) return p;
  std::size_t far = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (geometry::norm(p[i] - p[0]) > geometry::norm(p[far] - p[0])) far = i;
  }
  Ring rot(p.begin() + static_cast<long>(far), p.end());
  rot.insert(rot.end(), p.begin(), p.begin() + static_cast<long>(far));
  std::size_t mid = 0;
  for (std::size_t i = 1; i < rot.size(); ++i) {
    if (geometry::norm(rot[i] - rot[0]) > geometry::norm(rot[mid] - rot[0])) mid = i;
  }
  std::vector<bool> keep(rot.size(), false);
  keep[0] = keep[mid] = true;
  Ring closed = rot;
  closed.push_back(rot[0]);
  std::vector<bool> keepClosed(closed.size(), false);
  simplifyChain(closed, 0, mid, tol, keepClosed);
  simplifyChain(closed, mid, closed.size() - 1, tol, keepClosed);
  Ring out;
  for (std::size_t i = 0; i < rot.size(); ++i) {
    if (keep[i] || keepClosed[i]) out.push_back(rot[i]);
  }
  return out.size() >= 3 ? out : p;
}

bool convex(const Ring& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()], c = p[(i + 2) % p.size()];
    if (geometry::cross(b - a, c - b) < -1e-12) return false;
  }
  return true;
}

bool inTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return geometry::cross(b - a, p - a) >= 0 && geometry::cross(c - b, p - b) >= 0 && geometry::cross(a - c, p - c) >= 0;
}

// Ear clipping, then Hertel-Mehlhorn: merge neighbours while convex.
std::vector<Ring> convexPieces(const Ring& poly) {
  if (convex(poly)) return {poly};
  const std::size_t n = poly.size();
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  std::vector<std::vector<std::size_t>> parts;
  std::size_t guard = 0;
  while (idx.size() > 3 && guard++ < 10 * n * n) {
    bool clipped = false;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const std::size_t ia = idx[(i + idx.size() - 1) % idx.size()], ib = idx[i], ic = idx[(i + 1) % idx.size()];
      const Vec2 a = poly[ia], b = poly[ib], c = poly[ic];
      if (geometry::cross(b - a, c - b) <= 0) continue;  // reflex
      bool empty = true;
      for (std::size_t k : idx) {
        if (k == ia || k == ib || k == ic) continue;
        if (inTriangle(poly[k], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      parts.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) throw ImportError("cannot triangulate a wall polygon (self-intersecting?)");
  }
  if (idx.size() == 3) parts.push_back(idx);
  auto isConvex = [&](const std::vector<std::size_t>& q) {
    Ring r;
    for (std::size_t k : q) r.push_back(poly[k]);
    return convex(r);
  };
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < parts.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < parts.size() && !merged; ++j) {
        const auto& p = parts[i];
        const auto& q = parts[j];
        // Shared edge p[a]->p[a+1] == q[b+1]->q[b].
        for (std::size_t a = 0; a < p.size() && !merged; ++a) {
          for (std::size_t b = 0; b < q.size() && !merged; ++b) {
            if (p[a] != q[(b + 1) % q.size()] || p[(a + 1) % p.size()] != q[b]) continue;
            std::vector<std::size_t> u;
            for (std::size_t k = 0; k <= a; ++k) u.push_back(p[k]);
            for (std::size_t k = 2; k < q.size(); ++k) u.push_back(q[(b + k) % q.size()]);
            for (std::size_t k = a + 1; k < p.size(); ++k) u.push_back(p[k]);
            if (isConvex(u)) {
              parts[i] = u;
              parts.erase(parts.begin() + static_cast<long>(j));
              merged = true;
            }
          }
        }
      }
    }
  }
  std::vector<Ring> out;
  for (const auto& q : parts) {
    Ring r;
    for (std::size_t k : q) r.push_back(poly[k]);
    out.push_back(cleaned(r));
  }
  return out;
}

// Part of convex p on the left of the directed line a->b (keepLeft) or right.
Ring clipHalf(const Ring& p, Vec2 a, Vec2 b, bool keepLeft) {
  Ring out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 s = p[i], t = p[(i + 1) % p.size()];
    double ds = geometry::cross(b - a, s - a), dt = geometry::cross(b - a, t - a);
    if (!keepLeft) {
      ds = -ds;
      dt = -dt;
    }
    if (ds >= 0) out.push_back(s);
    if ((ds >= 0) != (dt >= 0)) out.push_back(s + (t - s) * (ds / (ds - dt)));
  }
  return out;
}

// b minus convex a, as convex pieces (each edge of a cuts off one piece).
std::vector<Ring> subtract(const Ring& b, const Ring& a) {
  Ring rest = b;
  std::vector<Ring> out;
  for (std::size_t i = 0; i < a.size() && rest.size() >= 3; ++i) {
    const Vec2 p = a[i], q = a[(i + 1) % a.size()];
    Ring outside = clipHalf(rest, p, q, false);
    if (outside.size() >= 3 && area(outside) > 1e-6) out.push_back(cleaned(outside));
    rest = clipHalf(rest, p, q, true);
  }
  return out;
}

double overlapArea(const Ring& a, const Ring& b) {
  Ring r = a;
  for (std::size_t i = 0; i < b.size() && r.size() >= 3; ++i) r = clipHalf(r, b[i], b[(i + 1) % b.size()], true);
  return r.size() >= 3 ? area(r) : 0.0;
}

struct Shape {
  std::string id;           // as written (may hold any bytes: see safeId)
  std::string type;
  std::string group;        // id of the nearest enclosing <g>, if any
  std::string tag;          // element name
  std::vector<Ring> rings;  // metres, world frame
  bool curved = false;
  bool transformed = false;  // it or a group around it has a transform (ignored, as namosim does)
};

// An id fit for a scene: printable ASCII (anything else becomes '_'), at
// most kMaxIdLength - 1 bytes.
std::string safeId(const std::string& raw) {
  std::string out;
  for (char ch : raw) {
    if (out.size() + 1 >= limits::kMaxIdLength) break;
    const auto u = static_cast<unsigned char>(ch);
    out += (u > 0x20 && u < 0x7f && ch != '"' && ch != '\\') ? ch : '_';
  }
  return out;
}

// An id for a message: printable, at most 40 bytes, quoted.
std::string quoted(const std::string& raw) {
  std::string out;
  for (char ch : raw) {
    if (out.size() >= 40) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(ch);
    out += (u >= 0x20 && u < 0x7f) ? ch : '?';
  }
  return "'" + out + "'";
}

// Shapes in document order. namosim reads each path's own coordinates and
// never applies a transform attribute (its SVG cleaner strips them), so
// neither does this: a shape lands where namosim puts it, and the ones with
// a transform are noted.
void collect(const tinyxml2::XMLElement* e, bool transformed, const std::string& group, const Affine& toWorld,
             std::vector<Shape>& shapes) {
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = localName(c->Name());
    if (tag == "defs" || tag == "metadata" || tag == "namedview" || tag == "namo_config" || tag == "clipPath" ||
        tag == "mask" || tag == "symbol") {
      continue;
    }
    const bool t = transformed || c->Attribute("transform") != nullptr;
    if (tag == "g" || tag == "svg" || tag == "a") {
      collect(c, t, c->Attribute("id") ? c->Attribute("id") : group, toWorld, shapes);
      continue;
    }
    PathResult pr = shapeOf(c, tag);
    Shape s;
    s.id = c->Attribute("id") ? c->Attribute("id") : "";
    s.type = c->Attribute("type") ? c->Attribute("type") : "";
    s.group = group;
    s.tag = tag;
    s.curved = pr.curved;
    s.transformed = t;
    for (Ring& ring : pr.rings) {
      for (Vec2& p : ring) p = toWorld.apply(p);
      s.rings.push_back(ring);
    }
    if (!s.rings.empty() || !s.type.empty()) shapes.push_back(s);
  }
}

const tinyxml2::XMLElement* findByName(const tinyxml2::XMLElement* e, const char* name) {
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (localName(c->Name()) == name) return c;
    if (const tinyxml2::XMLElement* r = findByName(c, name)) return r;
  }
  return nullptr;
}

void centreAndRadius(const Shape& s, Vec2* centre, double* radius) {
  Ring all;
  for (const Ring& r : s.rings) all.insert(all.end(), r.begin(), r.end());
  Ring c = cleaned(all);
  // Area centroid of the outline (uniform for any sampling of a circle).
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec2 p = c[i], q = c[(i + 1) % c.size()];
    const double k = geometry::cross(p, q);
    a += k;
    cx += (p.x + q.x) * k;
    cy += (p.y + q.y) * k;
  }
  if (std::fabs(a) < 1e-12) {
    Vec2 m{};
    for (const Vec2& p : all) m = m + p;
    *centre = m * (1.0 / static_cast<double>(all.size()));
  } else {
    *centre = {cx / (3 * a), cy / (3 * a)};
  }
  // The circumscribed radius: the disc around the centre that holds the
  // whole shape (the robot's cylinder must enclose it).
  double r = 0.0;
  for (const Vec2& p : all) r = std::max(r, geometry::norm(p - *centre));
  *radius = r;
}

// Heading [rad, world frame] of an orientation path: from its first point to
// its second, as namosim reads it.
bool orientationOf(const Shape& s, double* yaw) {
  for (const Ring& r : s.rings) {
    if (r.size() < 2) continue;
    const Vec2 d = r[1] - r[0];
    if (!(geometry::norm(d) > 1e-12)) continue;
    *yaw = std::atan2(d.y, d.x);
    return true;
  }
  return false;
}

void addObject(planner::Scene& scene, const std::string& id, bool movable, planner::ObjectClass cls, const Ring& ring) {
  planner::SceneObject o;
  (void)setName(o.id, safeId(id));
  o.movable = movable;
  o.objectClass = cls;
  o.zMax = movable ? 0.8 : 2.0;
  if (ring.size() > limits::kMaxFootprintVertices) {
    throw ImportError(quoted(id) + " has " + std::to_string(ring.size()) + " vertices, more than " +
                      std::to_string(limits::kMaxFootprintVertices) + " (limits::kMaxFootprintVertices)");
  }
  for (const Vec2& p : ring) {
    (void)o.footprint.pushBack({std::round(p.x * 1e6) / 1e6, std::round(p.y * 1e6) / 1e6});
  }
  if (scene.objects.pushBack(o) != common::Status::kOk) {
    throw ImportError("more than " + std::to_string(limits::kMaxObjects) + " objects (limits::kMaxObjects) at " +
                      quoted(id));
  }
}

std::string uniqueId(const planner::Scene& scene, std::string id) {
  id = safeId(id);
  if (id.empty()) id = "object";
  if (findObject(scene, id) < 0) return id;
  id = id.substr(0, limits::kMaxIdLength - 7);
  if (findObject(scene, id) < 0) return id;
  for (int k = 1;; ++k) {
    const std::string c = id + "_" + std::to_string(k);  // k < 100000: fits

    if (findObject(scene, c) < 0) return c;
  }
}

}  // namespace

namespace {

struct Agent {
  std::string id;
  std::string goal;
};

std::vector<Agent> agentsOf(const tinyxml2::XMLElement* root, std::vector<std::string>& notes) {
  std::vector<Agent> agents;
  const tinyxml2::XMLElement* cfg = findByName(root, "namo_config");
  if (cfg == nullptr) {
    notes.push_back("no namo_config: robot and goal taken from ids robot_0 and goal_0");
    return {{"robot_0", "goal_0"}};
  }
  for (const tinyxml2::XMLElement* a = cfg->FirstChildElement(); a; a = a->NextSiblingElement()) {
    if (localName(a->Name()) != "agent") continue;
    Agent ag{a->Attribute("agent_id") ? a->Attribute("agent_id") : "robot_0", "goal_0"};
    if (const tinyxml2::XMLElement* g = findByName(a, "goal")) {
      if (g->Attribute("goal_id")) ag.goal = g->Attribute("goal_id");
    }
    agents.push_back(ag);
  }
  if (agents.empty()) throw ImportError("namo_config has no <agent>");
  return agents;
}

// The shape and the orientation of an entity (robot or goal): a path with
// its id, or the paths typed "shape" and "orientation" in a group with it.
struct Entity {
  const Shape* shape = nullptr;
  bool hasYaw = false;
  double yaw = 0.0;
};

Entity entityOf(const std::vector<Shape>& shapes, const std::string& id) {
  Entity e;
  for (const Shape& s : shapes) {
    if (s.rings.empty()) continue;
    if (s.id == id || (s.group == id && s.type == "shape")) {
      if (e.shape == nullptr) e.shape = &s;
    } else if (s.group == id && s.type == "orientation" && !e.hasYaw) {
      e.hasYaw = orientationOf(s, &e.yaw);
    }
  }
  return e;
}

bool belongsTo(const Shape& s, const std::vector<Agent>& agents) {
  for (const Agent& a : agents) {
    if (s.id == a.id || s.id == a.goal || s.group == a.id || s.group == a.goal) return true;
  }
  return false;
}

double round6(double v) { return std::round(v * 1e6) / 1e6; }

struct Parts {
  std::vector<std::pair<std::string, Ring>> walls;
  std::vector<std::pair<std::string, Ring>> movables;
};

bool selfIntersecting(const Ring& r) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j + 1 == n) continue;  // neighbours through the closing edge
      const Vec2 a = r[i], b = r[(i + 1) % n], c = r[j], d = r[(j + 1) % n];
      const double d1 = geometry::cross(b - a, c - a), d2 = geometry::cross(b - a, d - a);
      const double d3 = geometry::cross(d - c, a - c), d4 = geometry::cross(d - c, b - c);
      if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0) return true;
    }
  }
  return false;
}

Ring hullOf(const Ring& r) {
  geometry::Polygon hull;
  std::vector<Vec2> pts(r.begin(), r.end());
  if (pts.size() > limits::kMaxSmallHullInput) pts.resize(limits::kMaxSmallHullInput);
  if (geometry::convexHull(pts.data(), pts.size(), hull) != common::Status::kOk) return {};
  return Ring(hull.begin(), hull.end());
}

// Walls and movables of the shapes (the agents' own excepted), every shape
// that is left out named with the reason.
void splitShapes(const std::vector<Shape>& shapes, const std::vector<Agent>& agents, const geometry::Box2& map,
                 Parts& parts, std::vector<std::string>& notes) {
  for (const Shape& s : shapes) {
    if (belongsTo(s, agents)) continue;
    const std::string name = quoted(s.id.empty() ? "<" + s.tag + ">" : s.id);
    if (s.type != "wall" && s.type != "movable") {
      if (!s.type.empty() || !s.rings.empty()) notes.push_back("left out " + name + ": type '" + safeId(s.type) + "' is neither wall nor movable");
      continue;
    }
    if (s.transformed) notes.push_back(name + ": transform ignored, as namosim does (the shape stays where its path data puts it)");
    if (s.tag != "path") notes.push_back(name + ": a <" + s.tag + ">, which namosim does not read (only <path>); imported anyway");
    if (s.curved) notes.push_back(name + ": curves sampled as a polyline");
    int piece = 0;
    bool any = false;
    for (const Ring& raw : s.rings) {
      Ring ring = cleaned(raw);
      const bool crossed = ring.size() >= 4 && selfIntersecting(ring);
      if (crossed && s.type == "movable") ring = hullOf(ring);
      if (ring.size() < 3 || area(ring) < 1e-6) continue;
      Vec2 lo = ring[0], hi = ring[0];
      for (const Vec2& p : ring) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
      if (!(lo.x < map.max.x && hi.x > map.min.x && lo.y < map.max.y && hi.y > map.min.y)) {
        notes.push_back("dropped " + name + ": wholly outside the map");
        any = true;
        continue;
      }
      any = true;
      const std::string id = s.rings.size() > 1 ? s.id + "_" + std::to_string(piece++) : s.id;
      if (s.type == "movable") {
        if (crossed) notes.push_back(name + ": self-intersecting outline, its convex hull is used");
        else if (!convex(ring)) notes.push_back(name + ": non-convex movable object, its convex hull is used");
        parts.movables.push_back({id, ring});
        continue;
      }
      if (selfIntersecting(ring)) throw ImportError("wall " + name + " has a self-intersecting outline");
      // Sampled curves leave many reflex corners: within 1 cm (a fifth of a
      // map cell) of the outline is as good and cuts into far fewer pieces.
      const Ring outline = cleaned(simplified(ring, 0.01));
      if (outline.size() < ring.size()) {
        notes.push_back(name + ": outline simplified within 1 cm (" + std::to_string(ring.size()) + " -> " +
                        std::to_string(outline.size()) + " corners)");
      }
      const std::vector<Ring> cut = convexPieces(selfIntersecting(outline) ? ring : outline);
      if (cut.size() > 1) notes.push_back(name + ": non-convex wall cut into " + std::to_string(cut.size()) + " convex pieces");
      for (std::size_t p = 0; p < cut.size(); ++p) parts.walls.push_back({cut.size() > 1 ? id + "_" + std::to_string(p) : id, cut[p]});
    }
    if (!any) notes.push_back("dropped " + name + ": its path encloses no area");
  }
}

// Walls trimmed against the ones kept before them, so none overlap.
std::vector<std::pair<std::string, Ring>> trimWalls(const std::vector<std::pair<std::string, Ring>>& walls,
                                                    std::vector<std::string>& notes) {
  std::vector<std::pair<std::string, Ring>> kept;
  for (const auto& [id, ring] : walls) {
    std::vector<Ring> pieces{ring};
    for (const auto& [otherId, other] : kept) {
      std::vector<Ring> next;
      for (const Ring& p : pieces) {
        if (overlapArea(p, other) > 1e-7) {
          notes.push_back(quoted(id) + " overlaps " + quoted(otherId) + ": trimmed");
          for (Ring& q : subtract(p, other)) next.push_back(q);
        } else {
          next.push_back(p);
        }
      }
      pieces = next;
    }
    for (std::size_t p = 0; p < pieces.size(); ++p) kept.push_back({pieces.size() > 1 ? id + "_" + std::to_string(p) : id, pieces[p]});
  }
  return kept;
}

void placeRobotAndGoal(const std::vector<Shape>& shapes, const Agent& agent, planner::Scene& scene,
                       std::vector<std::string>& notes) {
  const Entity robot = entityOf(shapes, agent.id);
  if (robot.shape == nullptr) throw ImportError("no robot shape with id " + quoted(agent.id));
  const Entity goal = entityOf(shapes, agent.goal);
  if (goal.shape == nullptr) throw ImportError("no goal shape with id " + quoted(agent.goal));
  Vec2 c;
  double r = 0;
  centreAndRadius(*robot.shape, &c, &r);
  scene.robot.start = {round6(c.x), round6(c.y), robot.hasYaw ? round6(robot.yaw) : 0.0};
  scene.robot.radius = std::ceil(r * 1e4) / 1e4;  // rounded up: it must still enclose the shape
  centreAndRadius(*goal.shape, &c, &r);
  scene.goal = {round6(c.x), round6(c.y)};
  // namosim's goal is a pose; without an orientation path its yaw is 0.
  scene.goalHasYaw = true;
  scene.goalYaw = goal.hasYaw ? round6(goal.yaw) : 0.0;
  if (!goal.hasYaw) notes.push_back("goal " + quoted(agent.goal) + " has no orientation path: heading 0, as namosim takes it");
  notes.push_back("robot radius " + std::to_string(scene.robot.radius) + " m: the circumscribed radius of " +
                  quoted(agent.id) + "'s shape (namosim adds a collision margin of one map cell on top)");
}

// The other agents stay in the scene as static obstacles.
void addOtherRobots(const std::vector<Shape>& shapes, const std::vector<Agent>& agents, const Agent& chosen,
                    planner::Scene& scene, std::vector<std::string>& notes) {
  for (const Agent& a : agents) {
    if (a.id == chosen.id) continue;
    const Entity e = entityOf(shapes, a.id);
    if (e.shape == nullptr) {
      notes.push_back("robot " + quoted(a.id) + " has no shape: left out");
      continue;
    }
    Ring all;
    for (const Ring& r : e.shape->rings) all.insert(all.end(), r.begin(), r.end());
    Ring ring = cleaned(all);
    if (ring.size() > limits::kMaxFootprintVertices) {
      Ring thin;
      for (std::size_t i = 0; i < ring.size(); i += (ring.size() + limits::kMaxFootprintVertices - 1) / limits::kMaxFootprintVertices) thin.push_back(ring[i]);
      ring = thin;
    }
    addObject(scene, uniqueId(scene, a.id), false, planner::ObjectClass::kSmall, ring);
    notes.push_back("robot " + quoted(a.id) + " kept as a static obstacle");
  }
}

void importInto(const std::string& svgPath, const NamosimImportOptions& options, planner::Scene& scene,
                std::vector<std::string>& notes) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(svgPath.c_str()) != tinyxml2::XML_SUCCESS) {
    throw ImportError(std::string("not readable as XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || localName(root->Name()) != "svg") throw ImportError("the root element is not <svg>");
  double vb[4] = {0, 0, attr(root, "width", 0), attr(root, "height", 0)};
  if (const char* v = root->Attribute("viewBox")) {
    Scanner sc(v);
    for (double& x : vb) x = sc.number();
  }
  if (!(vb[2] > 0 && vb[3] > 0) || !(vb[2] < 1e6 && vb[3] < 1e6)) throw ImportError("no usable viewBox or width/height");
  const double k = options.metresPerUnit;
  // SVG user units (y down) to world metres (y up, origin lower left).
  const Affine toWorld{k, 0, 0, -k, -vb[0] * k, (vb[1] + vb[3]) * k};
  const std::vector<Agent> agents = agentsOf(root, notes);
  const Agent* chosen = &agents.front();
  if (!options.robot.empty()) {
    chosen = nullptr;
    for (const Agent& a : agents) chosen = a.id == options.robot ? &a : chosen;
    if (chosen == nullptr) throw ImportError("no agent " + quoted(options.robot) + " in namo_config");
  } else if (agents.size() > 1) {
    notes.push_back(std::to_string(agents.size()) + " robots: importing the first, " + quoted(chosen->id) +
                    " (pick another with --robot ID)");
  }
  std::vector<Shape> shapes;
  collect(root, false, "", toWorld, shapes);
  std::string name = options.name;
  if (name.empty()) {
    name = std::filesystem::path(svgPath).filename().string();
    if (name.size() > 4 && name.substr(name.size() - 4) == ".svg") name = name.substr(0, name.size() - 4);
  }
  (void)setName(scene.name, safeId(name).empty() ? "namosim" : safeId(name));
  scene.bounds = {{0.0, 0.0}, {vb[2] * k, vb[3] * k}};
  scene.goalTolerance = options.goalTolerance;
  placeRobotAndGoal(shapes, *chosen, scene, notes);
  scene.robot.reach = options.reach > 0 ? options.reach : std::max(0.8, scene.robot.radius + 0.5);
  Parts parts;
  splitShapes(shapes, agents, scene.bounds, parts, notes);
  for (const auto& [id, ring] : trimWalls(parts.walls, notes)) addObject(scene, uniqueId(scene, id), false, planner::ObjectClass::kSmall, ring);
  addOtherRobots(shapes, agents, *chosen, scene, notes);
  for (const auto& [id, ring] : parts.movables) {
    double longest = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      for (std::size_t j = i + 1; j < ring.size(); ++j) longest = std::max(longest, geometry::norm(ring[i] - ring[j]));
    }
    const bool large = options.largeAbove > 0 && longest > options.largeAbove;
    addObject(scene, uniqueId(scene, id), true, large ? planner::ObjectClass::kLarge : planner::ObjectClass::kSmall, ring);
  }
}

}  // namespace

bool importNamosim(const std::string& svgPath, planner::Scene& scene, std::string& error,
                   const NamosimImportOptions& options, std::vector<std::string>* notesOut) {
  std::vector<std::string> localNotes;
  std::vector<std::string>& notes = notesOut ? *notesOut : localNotes;
  scene = planner::Scene{};
  try {
    importInto(svgPath, options, scene, notes);
  } catch (const ImportError& e) {
    error = std::string(e.what()) + " (" + svgPath + ")";
    return false;
  } catch (const std::exception& e) {
    error = std::string("unexpected error: ") + e.what() + " (" + svgPath + ")";
    return false;
  }
  auto ws = std::make_unique<planner::SceneCheckWorkspace>();
  const planner::SceneIssue issue = planner::checkScene(scene, *ws);
  if (!issue.ok()) {
    error = "imported scene is invalid: " + describeSceneIssue(scene, issue) + " (" + svgPath + ")";
    return false;
  }
  return true;
}

}  // namespace namo::port::host
