#include "core/sim/reference.hpp"

#include <algorithm>
#include <cmath>

namespace mm {

void Path::prepare() {
  cumulative.assign(1, 0.0);
  const size_t m = points.size();
  const size_t segs = loop ? m : (m > 0 ? m - 1 : 0);
  for (size_t i = 0; i < segs; ++i) {
    cumulative.push_back(cumulative.back() + (points[(i + 1) % m] - points[i]).norm());
  }
}

double Path::total_length() const { return cumulative.empty() ? 0.0 : cumulative.back(); }

RefSample sample_path(const Path& path, double s) {
  RefSample r;
  switch (path.kind) {
    case PathKind::SetPoint:
      r.p = path.target;
      return r;
    case PathKind::Circle: {
      const double a = path.start_angle + s / path.radius;
      const Vec2 radial(std::cos(a), std::sin(a));
      r.p = path.center + path.radius * radial;
      r.tangent = perp(radial);
      r.finished = false;
      return r;
    }
    case PathKind::Polyline: {
      const double total = path.total_length();
      const size_t m = path.points.size();
      if (total <= 0.0) {
        r.p = path.points.front();
        return r;
      }
      double u = s;
      if (path.loop) {
        u = std::fmod(s, total);
        if (u < 0) u += total;
      } else if (u >= total) {
        r.p = path.points.back();
        return r;
      }
      u = std::max(u, 0.0);
      // Segment k spans [cumulative[k], cumulative[k+1]).
      const auto it = std::upper_bound(path.cumulative.begin(), path.cumulative.end(), u);
      size_t k = static_cast<size_t>(std::max<std::ptrdiff_t>(0, it - path.cumulative.begin() - 1));
      k = std::min(k, path.cumulative.size() - 2);
      const Vec2 a = path.points[k], b = path.points[(k + 1) % m];
      const double len = path.cumulative[k + 1] - path.cumulative[k];
      const double w = len > 0 ? (u - path.cumulative[k]) / len : 0.0;
      r.p = a + w * (b - a);
      r.tangent = len > 0 ? Vec2((b - a) / len) : Vec2::Zero();
      r.finished = false;
      return r;
    }
  }
  return r;
}

}  // namespace mm
