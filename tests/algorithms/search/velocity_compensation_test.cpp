// Compensation against the geometry it stands for: a fiducial fixed in W seen from a base that
// translates at v_b.

#include "algorithms/search/velocity_compensation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::Vec2;

SCENARIO("the compensated point is the fixed fiducial seen from the moved base") {
  GIVEN("a fiducial at p in W and a base at b0 with heading theta, moving at v_b in B") {
    const Vec2 p(1.14, 0.32);
    const Vec2 b0(0.80, 0.05);
    const Vec2 v_b(0.025, 0.004);  // m/s in B(t0)
    for (const double theta : {0.0, 0.3, -2.0}) {
      const double c = std::cos(theta);
      const double s = std::sin(theta);
      // Offsets in B are R(-theta) (w - b): rotate a world offset by -theta by hand.
      auto to_base = [c, s](const Vec2& w) {
        return Vec2(c * w.x() + s * w.y(), -s * w.x() + c * w.y());
      };
      const Vec2 s_k = to_base(p - b0);
      const double elapsed = 3.7;
      // In W the base moved by R(theta) v_b elapsed; the heading did not change.
      const Vec2 moved = Vec2(c * v_b.x() - s * v_b.y(), s * v_b.x() + c * v_b.y()) * elapsed;
      const Vec2 seen_at_arrival = to_base(p - (b0 + moved));
      const Vec2 s_hat = fidseek::search::compensate_base_motion(s_k, v_b, elapsed);
      CHECK(s_hat.x() == Approx(seen_at_arrival.x()));
      CHECK(s_hat.y() == Approx(seen_at_arrival.y()));
    }
  }
  GIVEN("a base moving forward at 2 cm/s and a point 5 cm ahead") {
    const Vec2 s_hat =
        fidseek::search::compensate_base_motion(Vec2(0.05, 0.0), Vec2(0.02, 0.0), 1.0);
    THEN("after 1 s the point is 3 cm ahead: the base closed 2 cm") {
      CHECK(s_hat.x() == Approx(0.03));
      CHECK(s_hat.y() == 0.0);
    }
  }
}
