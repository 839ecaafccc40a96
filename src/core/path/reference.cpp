#include "core/path/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mm {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxStopLength = 0.1;  // [m]

// Gerono's lemniscate in its own frame, and d/dt of it.
Vec2 gerono(double a, double t) { return {a * std::sin(t), a * std::sin(t) * std::cos(t)}; }
Vec2 gerono_dt(double a, double t) { return {a * std::cos(t), a * std::cos(2.0 * t)}; }
double gerono_speed(double a, double t) { return gerono_dt(a, t).norm(); }

// Simpson's rule of |p'(t)| over [t0, t1].
double gerono_arc(double a, double t0, double t1) {
  return (t1 - t0) / 6.0 * (gerono_speed(a, t0) + 4.0 * gerono_speed(a, 0.5 * (t0 + t1)) + gerono_speed(a, t1));
}

// The parameter t at arc length u in [0, lap) from the table: linear in the
// table interval, then one Newton step on the arc length (|p'| >= a sqrt(7)/4
// > 0 everywhere, the curve is regular), which leaves an error far below
// 1e-9 m with 1024 intervals.
double gerono_param(const Path& path, double u) {
  const std::vector<double>& c = path.cumulative;
  const auto it = std::upper_bound(c.begin(), c.end(), u);
  const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(c.size()) - 2;
  const std::ptrdiff_t k = std::clamp<std::ptrdiff_t>(it - c.begin() - 1, 0, last);
  const double h = kTwoPi / kLemniscateTable;
  const double tk = h * static_cast<double>(k);
  const double len = c[k + 1] - c[k];
  double t = tk + h * (u - c[k]) / len;
  t += (u - c[k] - gerono_arc(path.size, tk, t)) / gerono_speed(path.size, t);
  return t;
}

// Where the reference is on the geometry for the parameter s of an open
// path of length total: sigma = s, rate 1 until total - L; then over s in
// [total - L, total + L] sigma = start + u - u^2 / (4 L) (u = s - start), so
// d sigma / d s falls linearly from 1 to 0 and sigma reaches total exactly.
struct Progress {
  double sigma;
  double rate;  // d sigma / d s
  bool finished;
};

Progress progress(const Path& path, double s) {
  if (!path.open()) return {s, 1.0, false};
  const double total = path.open_length();
  const double L = path.stop_length();
  const double start = total - L;
  if (s <= start) return {std::max(s, 0.0), 1.0, false};
  const double u = s - start;
  if (u >= 2.0 * L) return {total, 0.0, true};
  return {start + u - u * u / (4.0 * L), 1.0 - u / (2.0 * L), false};
}

// Half-length [m] of the stretch over which a polyline's tangent turns
// from one segment's direction to the next, at most; a quarter of either
// segment if that is shorter, so two blends never overlap.
constexpr double kCornerBlend = 0.05;

// Polyline segment j: its unit direction and length.
Vec2 segment_dir(const Path& path, size_t j) {
  const size_t m = path.points.size();
  const Vec2 d = path.points[(j + 1) % m] - path.points[j];
  const double len = d.norm();
  return len > 0 ? Vec2(d / len) : Vec2::Zero();
}
double segment_len(const Path& path, size_t j) { return path.cumulative[j + 1] - path.cumulative[j]; }

// The tangent at arc length u on segment k of a polyline, turned linearly
// from one segment's direction to the next over [c - b, c + b] about each
// inner vertex c (and vertex 0 of a loop). The point stays on the
// polyline; only the feed-forward direction eases through the corner, so
// it is Lipschitz in s (at most |t_in - t_out| / 2b per metre).
Vec2 polyline_tangent(const Path& path, size_t k, double u) {
  const size_t segs = path.cumulative.size() - 1;
  const Vec2 here = segment_dir(path, k);
  const double start = path.cumulative[k], end = path.cumulative[k + 1];
  // The vertex at the end of segment k, joining it to the next one.
  if (k + 1 < segs || path.loop) {
    const size_t next = (k + 1) % segs;
    const double b = std::min({kCornerBlend, 0.25 * segment_len(path, k), 0.25 * segment_len(path, next)});
    if (b > 0 && u > end - b) {
      const double lambda = (u - (end - b)) / (2 * b);
      return (1 - lambda) * here + lambda * segment_dir(path, next);
    }
  }
  // The vertex at its start.
  if (k > 0 || path.loop) {
    const size_t prev = (k + segs - 1) % segs;
    const double b = std::min({kCornerBlend, 0.25 * segment_len(path, k), 0.25 * segment_len(path, prev)});
    if (b > 0 && u < start + b) {
      const double lambda = (u - (start - b)) / (2 * b);
      return (1 - lambda) * segment_dir(path, prev) + lambda * here;
    }
  }
  return here;
}

// Point and unit tangent at arc length sigma along one lap (wrapped).
void on_lap(const Path& path, double sigma, Vec2& p, Vec2& tangent) {
  const double lap = path.total_length();
  double u = std::fmod(sigma, lap);
  if (u < 0) u += lap;
  switch (path.kind) {
    case PathKind::Circle: {
      const double a = path.start_angle + u / path.radius;
      const Vec2 radial(std::cos(a), std::sin(a));
      p = path.center + path.radius * radial;
      tangent = perp(radial);
      return;
    }
    case PathKind::Lemniscate: {
      const double t = gerono_param(path, u);
      const double c = std::cos(path.angle), s = std::sin(path.angle);
      const Vec2 local = gerono(path.size, t);
      const Vec2 d = gerono_dt(path.size, t).normalized();
      p = path.center + Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y());
      tangent = Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
      return;
    }
    case PathKind::Polyline: {
      // At the very end of an open polyline u wraps to 0: use the last point.
      if (!path.loop && sigma >= lap) u = lap;
      const std::vector<double>& cum = path.cumulative;
      const size_t m = path.points.size();
      const auto it = std::upper_bound(cum.begin(), cum.end(), u);
      size_t k = static_cast<size_t>(std::max<std::ptrdiff_t>(0, it - cum.begin() - 1));
      k = std::min(k, cum.size() - 2);
      const Vec2 a = path.points[k], b = path.points[(k + 1) % m];
      const double len = cum[k + 1] - cum[k];
      const double w = len > 0 ? (u - cum[k]) / len : 0.0;
      p = a + w * (b - a);
      tangent = len > 0 ? polyline_tangent(path, k, u) : Vec2::Zero();
      return;
    }
    case PathKind::SetPoint:
      p = path.target;
      tangent = Vec2::Zero();
      return;
  }
}

}  // namespace

std::string_view path_kind_name(PathKind kind) {
  switch (kind) {
    case PathKind::SetPoint:
      return "target";
    case PathKind::Circle:
      return "circle";
    case PathKind::Polyline:
      return "polyline";
    case PathKind::Lemniscate:
      return "lemniscate";
  }
  return "?";
}

void Path::prepare() {
  cumulative.assign(1, 0.0);
  if (kind == PathKind::Lemniscate) {
    const double h = kTwoPi / kLemniscateTable;
    for (int k = 0; k < kLemniscateTable; ++k) {
      cumulative.push_back(cumulative.back() + gerono_arc(size, h * k, h * (k + 1)));
    }
    return;
  }
  const size_t m = points.size();
  const size_t segs = loop ? m : (m > 0 ? m - 1 : 0);
  for (size_t i = 0; i < segs; ++i) {
    cumulative.push_back(cumulative.back() + (points[(i + 1) % m] - points[i]).norm());
  }
}

double Path::total_length() const {
  switch (kind) {
    case PathKind::SetPoint:
      return 0.0;
    case PathKind::Circle:
      return kTwoPi * radius;
    case PathKind::Polyline:
    case PathKind::Lemniscate:
      return cumulative.empty() ? 0.0 : cumulative.back();
  }
  return 0.0;
}

bool Path::open() const {
  switch (kind) {
    case PathKind::SetPoint:
      return false;
    case PathKind::Polyline:
      return !loop;
    case PathKind::Circle:
    case PathKind::Lemniscate:
      return laps > 0.0;
  }
  return false;
}

double Path::open_length() const {
  if (kind == PathKind::SetPoint) return 0.0;
  if (!open()) return std::numeric_limits<double>::infinity();
  return kind == PathKind::Polyline ? total_length() : laps * total_length();
}

double Path::stop_length() const { return open() ? std::min(kMaxStopLength, 0.25 * open_length()) : 0.0; }

double Path::end_s() const {
  if (kind == PathKind::SetPoint) return 0.0;
  return open() ? open_length() + stop_length() : std::numeric_limits<double>::infinity();
}

Vec2 point_on_lap(const Path& path, double u) {
  if (path.kind != PathKind::SetPoint && path.total_length() <= 0.0) {
    return path.points.empty() ? Vec2::Zero() : path.points.front();
  }
  Vec2 p, tangent;
  on_lap(path, u, p, tangent);
  return p;
}

RefSample sample_path(const Path& path, double s) {
  RefSample r;
  if (path.kind == PathKind::SetPoint) {
    r.p = path.target;
    return r;
  }
  if (path.total_length() <= 0.0) {  // a degenerate polyline (the loader refuses these)
    r.p = path.points.empty() ? Vec2::Zero() : path.points.front();
    return r;
  }
  const Progress g = progress(path, s);
  Vec2 unit;
  on_lap(path, g.sigma, r.p, unit);
  r.tangent = g.rate * unit;
  r.finished = g.finished;
  return r;
}

}  // namespace mm
