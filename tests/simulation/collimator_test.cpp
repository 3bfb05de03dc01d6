// Collimator optics against hand-derived geometry (collimator.hpp for the model).
#include "simulation/world/collimator.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::Vec2;
using fidseek::Vec3;
using fidseek::sim::Beam;
using fidseek::sim::BeamModel;
using fidseek::sim::BeamVerdict;
using fidseek::sim::Collimator;
using fidseek::sim::CollimatorGeometry;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Paper tube: R = 6.35 mm, H = 66.7 mm.
Collimator paper_tube(double beam_radius) {
  BeamModel beam;
  beam.radius = beam_radius;
  beam.max_range = 1.0;
  return Collimator(CollimatorGeometry{0.0127, 0.0667}, beam);
}

// A beam through the point `pivot`, tilted from straight down by `tilt` toward +x.
Beam tilted_beam_through(const Vec3& pivot, double tilt, double origin_height) {
  const Vec3 direction(std::sin(tilt), 0.0, -std::cos(tilt));
  const double back = (origin_height - pivot.z()) / std::cos(tilt);
  return Beam{pivot - back * direction, direction};
}

}  // namespace

SCENARIO("a vertical beam fires only inside the aperture less the beam radius") {
  const Collimator tube = paper_tube(0.001);
  const Vec2 fiducial(1.0, 0.3);
  GIVEN("a beam straight down on the tube axis from 10 cm") {
    const Beam beam{Vec3(1.0, 0.3, 0.10), Vec3(0.0, 0.0, -1.0)};
    THEN("the reflector is seen") { REQUIRE(tube.evaluate(fiducial, beam) == BeamVerdict::kSeen); }
  }
  GIVEN("vertical beams offset from the axis (R - r_b = 6.35 - 1 = 5.35 mm)") {
    const Beam inside{Vec3(1.0 + 0.0053, 0.3, 0.10), Vec3(0.0, 0.0, -1.0)};
    const Beam inside_diagonal{Vec3(1.0 + 0.0037, 0.3 - 0.0037, 0.10), Vec3(0.0, 0.0, -1.0)};
    const Beam outside{Vec3(1.0, 0.3 + 0.0054, 0.10), Vec3(0.0, 0.0, -1.0)};
    const Beam outside_diagonal{Vec3(1.0 - 0.0038, 0.3 + 0.0038, 0.10), Vec3(0.0, 0.0, -1.0)};
    THEN("5.3 mm and |(3.7, 3.7)| = 5.23 mm fire, 5.4 mm and |(3.8, 3.8)| = 5.37 mm do not") {
      REQUIRE(tube.evaluate(fiducial, inside) == BeamVerdict::kSeen);
      REQUIRE(tube.evaluate(fiducial, inside_diagonal) == BeamVerdict::kSeen);
      REQUIRE(tube.evaluate(fiducial, outside) == BeamVerdict::kMissesOpening);
      REQUIRE(tube.evaluate(fiducial, outside_diagonal) == BeamVerdict::kMissesOpening);
    }
  }
  GIVEN("a thin beam (r_b = 0) at 6.3 mm and 6.4 mm from the axis") {
    const Collimator thin = paper_tube(0.0);
    const Beam inside{Vec3(1.0063, 0.3, 0.10), Vec3(0.0, 0.0, -1.0)};
    const Beam outside{Vec3(1.0064, 0.3, 0.10), Vec3(0.0, 0.0, -1.0)};
    THEN("the whole 6.35 mm radius counts") {
      REQUIRE(thin.sees(fiducial, inside));
      REQUIRE_FALSE(thin.sees(fiducial, outside));
    }
  }
  GIVEN("a beam wider than the tube") {
    const Collimator wide = paper_tube(0.007);
    const Beam beam{Vec3(1.0, 0.3, 0.10), Vec3(0.0, 0.0, -1.0)};
    THEN("nothing is ever seen") {
      REQUIRE_FALSE(wide.sees(fiducial, beam));
      REQUIRE(wide.acceptance_half_angle() == 0.0);
    }
  }
}

SCENARIO("a tilted beam is cut off at the tube's acceptance angle") {
  // A line through the axis at mid-height z = H / 2, tilted by alpha, crosses z = H and z = 0 at
  // (H / 2) tan(alpha) from the axis, so it passes iff tan(alpha) <= 2 (R - r_b) / H.
  // Thin beam: atan(12.7 / 66.7) = 10.7804 deg; r_b = 1 mm: atan(10.7 / 66.7) = 9.1137 deg.
  const Vec2 fiducial(0.0, 0.0);
  const Vec3 mid_height(0.0, 0.0, 0.0667 / 2.0);
  GIVEN("a thin beam") {
    const Collimator tube = paper_tube(0.0);
    THEN("the stated half-angle is 10.7804 deg") {
      REQUIRE(tube.acceptance_half_angle() / kDeg == Approx(10.7804).margin(1e-4));
    }
    THEN("10.77 deg passes, 10.79 deg does not") {
      REQUIRE(tube.sees(fiducial, tilted_beam_through(mid_height, 10.77 * kDeg, 0.1)));
      REQUIRE_FALSE(tube.sees(fiducial, tilted_beam_through(mid_height, 10.79 * kDeg, 0.1)));
      REQUIRE(tube.sees(fiducial, tilted_beam_through(mid_height, -10.77 * kDeg, 0.1)));
      REQUIRE_FALSE(tube.sees(fiducial, tilted_beam_through(mid_height, -10.79 * kDeg, 0.1)));
    }
  }
  GIVEN("a 1 mm beam") {
    const Collimator tube = paper_tube(0.001);
    THEN("the cut-off moves to 9.1137 deg") {
      REQUIRE(tube.acceptance_half_angle() / kDeg == Approx(9.1137).margin(1e-4));
      REQUIRE(tube.sees(fiducial, tilted_beam_through(mid_height, 9.10 * kDeg, 0.1)));
      REQUIRE_FALSE(tube.sees(fiducial, tilted_beam_through(mid_height, 9.13 * kDeg, 0.1)));
    }
  }
  GIVEN("a thin beam entering at the centre of the opening") {
    // Through (0, 0, H): it reaches the bottom at H tan(alpha) from the axis, so it hits the
    // wall beyond atan(R / H) = atan(6.35 / 66.7) = 5.4383 deg.
    const Collimator tube = paper_tube(0.0);
    const Vec3 opening_centre(0.0, 0.0, 0.0667);
    THEN("5.43 deg reaches the reflector and 5.45 deg hits the wall") {
      REQUIRE(tube.evaluate(fiducial, tilted_beam_through(opening_centre, 5.43 * kDeg, 0.1)) ==
              BeamVerdict::kSeen);
      REQUIRE(tube.evaluate(fiducial, tilted_beam_through(opening_centre, 5.45 * kDeg, 0.1)) ==
              BeamVerdict::kHitsWall);
    }
  }
}

SCENARIO("beams that cannot reach the reflector") {
  const Collimator tube = paper_tube(0.001);
  const Vec2 fiducial(0.0, 0.0);
  WHEN("the beam points up or sideways") {
    THEN("it never reaches the ground") {
      REQUIRE(tube.evaluate(fiducial, Beam{Vec3(0.0, 0.0, 0.1), Vec3(0.0, 0.0, 1.0)}) ==
              BeamVerdict::kNotPointingDown);
      REQUIRE(tube.evaluate(fiducial, Beam{Vec3(0.0, 0.0, 0.1), Vec3(1.0, 0.0, 0.0)}) ==
              BeamVerdict::kNotPointingDown);
    }
  }
  WHEN("the sensor is below the opening (60 mm < 66.7 mm)") {
    THEN("it is not counted as seeing the reflector") {
      REQUIRE(tube.evaluate(fiducial, Beam{Vec3(0.0, 0.0, 0.06), Vec3(0.0, 0.0, -1.0)}) ==
              BeamVerdict::kSensorBelowOpening);
    }
  }
  WHEN("the reflector is beyond the 1 m range") {
    THEN("0.99 m is seen and 1.01 m is out of range, along the beam for a tilted one") {
      REQUIRE(tube.evaluate(fiducial, Beam{Vec3(0.0, 0.0, 0.99), Vec3(0.0, 0.0, -1.0)}) ==
              BeamVerdict::kSeen);
      REQUIRE(tube.evaluate(fiducial, Beam{Vec3(0.0, 0.0, 1.01), Vec3(0.0, 0.0, -1.0)}) ==
              BeamVerdict::kOutOfRange);
      // 0.97 m high, 5 deg tilt: 0.97 / cos(5 deg) = 0.9737 m along the beam.
      const Beam tilted = tilted_beam_through(Vec3(0.0, 0.0, 0.0667 / 2.0), 5.0 * kDeg, 0.97);
      REQUIRE(tube.evaluate(fiducial, tilted) == BeamVerdict::kSeen);
      const Beam tilted_far = tilted_beam_through(Vec3(0.0, 0.0, 0.0667 / 2.0), 5.0 * kDeg, 0.998);
      REQUIRE(tube.evaluate(fiducial, tilted_far) == BeamVerdict::kOutOfRange);
    }
  }
  WHEN("the beam direction is not a unit vector") {
    THEN("the verdict depends only on the line") {
      REQUIRE(tube.evaluate(fiducial, Beam{Vec3(0.004, 0.0, 0.5), Vec3(0.0, 0.0, -7.0)}) ==
              BeamVerdict::kSeen);
      REQUIRE(tube.evaluate(fiducial, Beam{Vec3(0.0, 0.0, 0.99), Vec3(0.0, 0.0, -0.2)}) ==
              BeamVerdict::kSeen);
    }
  }
}

SCENARIO("a leaning tube is seen through a lens by a vertical beam, whole by a beam leaning with it") {
  // Tube at the origin leaning 0.1 (tan) toward +x: its opening's centre stands H 0.1 =
  // 6.67 mm to +x of the reflector's. c = R - r_b = 5.35 mm.
  const Collimator collimator(CollimatorGeometry{}, BeamModel{});
  const double h = 0.0667;
  const auto tube = fidseek::sim::TubePose::tilted(Vec3::Zero(), Vec3(0.1, 0.0, 1.0));
  const auto vertical_at = [](double x, double y) {
    Beam b;
    b.origin = Vec3(x, y, 0.1);
    b.direction = Vec3(0.0, 0.0, -1.0);
    return b;
  };
  GIVEN("a vertical beam") {
    THEN("it fires halfway between the two discs' centres, at x = 3.33 mm") {
      CHECK(collimator.sees(tube, vertical_at(0.5 * h * 0.1, 0.0)));
    }
    THEN("it misses over the reflector's centre's far side, x = -3.33 mm (10 mm from the top)") {
      CHECK_FALSE(collimator.sees(tube, vertical_at(-0.5 * h * 0.1, 0.0)));
    }
    THEN("the lens is 2c - H 0.1 = 4.0 mm wide along x: inside at +-1.9 mm about its centre") {
      // In the tube's frame the axis is tilted: the planes are H apart along it, so the lens
      // is a little narrower than the horizontal estimate; test well inside and outside.
      CHECK(collimator.sees(tube, vertical_at(0.5 * h * 0.1 + 1.5e-3, 0.0)));
      CHECK(collimator.sees(tube, vertical_at(0.5 * h * 0.1 - 1.5e-3, 0.0)));
      CHECK_FALSE(collimator.sees(tube, vertical_at(0.5 * h * 0.1 + 2.6e-3, 0.0)));
      CHECK_FALSE(collimator.sees(tube, vertical_at(0.5 * h * 0.1 - 2.6e-3, 0.0)));
    }
  }
  GIVEN("a beam leaning with the tube, aimed at the reflector's centre") {
    // Tool 0.1 m up, 0.1 * 0.1 m to +x, pointing along -(0.1, 0, 1).
    Beam b;
    b.origin = Vec3(0.01, 0.0, 0.1);
    b.direction = Vec3(-0.1, 0.0, -1.0);
    THEN("it fires, and 5 mm off across the lean it still does (the whole disc)") {
      CHECK(collimator.sees(tube, b));
      b.origin.y() = 0.005;
      CHECK(collimator.sees(tube, b));
    }
  }
  GIVEN("a tube leaning 0.2 (11.3 deg), past the 9.1 deg acceptance") {
    const auto steep = fidseek::sim::TubePose::tilted(Vec3::Zero(), Vec3(0.2, 0.0, 1.0));
    THEN("no vertical beam sees it") {
      bool any = false;
      for (double x = -0.01; x <= 0.02; x += 1e-4) {
        any = any || collimator.sees(steep, vertical_at(x, 0.0));
      }
      CHECK_FALSE(any);
    }
  }
  GIVEN("an upright pose") {
    const auto upright = fidseek::sim::TubePose::tilted(Vec3::Zero(), Vec3(0.0, 0.0, 2.0));
    THEN("it takes the plain test") {
      CHECK(upright.upright);
      CHECK(collimator.sees(upright, vertical_at(0.005, 0.0)) ==
            collimator.sees(Vec2::Zero(), vertical_at(0.005, 0.0)));
    }
  }
}
