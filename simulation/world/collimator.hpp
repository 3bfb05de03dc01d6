#pragma once
// Collimator optics: when does a photoelectric beam reach the retroreflector at the bottom of a
// collimator tube (paper fig. 1a)?
//
// Geometry (W frame, z up, metres). A fiducial i is a straight tube of inner radius
// R = inner_diameter / 2 and height H standing on the ground with its axis vertical through
// p_i = (x_i, y_i); the retroreflector fills the bottom disc z = 0. The sensor's beam is a
// cylinder of radius r_b around the line o + t d (t >= 0, |d| = 1), emitted at the tool point o
// along the tool axis d.
//
// The beam reaches the reflector without touching the wall exactly when its centre line crosses
// the opening plane z = H and the reflector plane z = 0 both within (R - r_b) of the axis:
//
//   t_top = (H - o_z) / d_z,   t_bot = -o_z / d_z,   (d_z < 0, o_z > H)
//   |(o + t_top d)_xy - p_i| <= R - r_b   and   |(o + t_bot d)_xy - p_i| <= R - r_b.
//
// Sufficiency: both points lie in the disc of radius R - r_b, the disc is convex, so the whole
// segment between them (the beam inside the tube) stays within R - r_b of the axis, and the beam
// of radius r_b around it clears the wall. Necessity: a centre line outside R - r_b at either
// plane puts beam light on the rim or the wall. The clearance is measured horizontally; a beam
// tilted by alpha has a horizontal half-width of r_b / cos(alpha), which this model takes as
// r_b: the difference is under 1.8 % of r_b (0.02 mm at r_b = 1 mm) inside the acceptance angle.
//
// Acceptance half-angle: the steepest admissible line enters at one edge of the opening and
// leaves at the opposite edge of the reflector, a horizontal run of 2 (R - r_b) over the height H:
//
//   alpha_max = atan(2 (R - r_b) / H)   (10.78 deg for 12.7 x 66.7 mm and r_b = 0).
//
// The sensor also has a maximum range: the reflector is seen only if t_bot <= max_range.
//
// A tilted tube (an artifact not level on the floor, a tube not glued upright: tilted.toml) is
// the same test in the tube's own frame T: origin at the reflector's centre, z along the tube's
// axis. The beam is carried into T (o_T = R (o - c), d_T = R d, R the rotation W -> T) and the
// two planes are z_T = H and z_T = 0, so a vertical beam into a tube tilted by theta must
// enter two discs H tan(theta) apart (the lens of issue 12), and a beam tilted with the tube
// sees the whole disc again.

#include "algorithms/common/geometry.hpp"

namespace fidseek::sim {

struct CollimatorGeometry {
  double inner_diameter = 0.0127;  // m, paper sec. 3 (1/2 inch tube)
  double height = 0.0667;          // m, paper sec. 3
};

struct BeamModel {
  // m. A focused laser spot of a retroreflective laser sensor is about 1 to 2 mm across at
  // working distance; 1 mm radius is a stated default, not a measurement.
  double radius = 0.001;
  double max_range = 1.0;  // m, beyond any tool height of the Cyton on the Pioneer
};

// The sensor's beam in W: centre-line origin (tool point) and direction (tool axis; any
// positive length, the tests above do not depend on it).
struct Beam {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3(0.0, 0.0, -1.0);
};

// Where a tube stands: its reflector's centre and its axis, W. An upright tube on the ground
// (reflector at z = 0, axis +z) is the paper's.
struct TubePose {
  Vec3 reflector = Vec3::Zero();
  Mat3 world_to_tube = Mat3::Identity();  // R: rows are the tube frame's axes in W
  bool upright = true;                    // R = I and reflector z = 0: the fast path

  // The tube whose axis is `axis` (W, any positive length, pointing up out of the opening),
  // reflector at `reflector`. The frame's x axis is W's x projected off the axis.
  [[nodiscard]] static TubePose tilted(const Vec3& reflector, const Vec3& axis);
  // The axis's lean per W axis as tangents, (a_x / a_z, a_y / a_z): tool_aim.hpp's convention,
  // the opening H tan above the reflector's offset.
  [[nodiscard]] Vec2 lean() const {
    const Vec3 axis = world_to_tube.row(2).transpose();
    return Vec2(axis.x(), axis.y()) / axis.z();
  }
};

enum class BeamVerdict {
  kSeen,                // reaches the reflector without touching the tube
  kNotPointingDown,     // d_z >= 0: the beam never reaches the ground
  kSensorBelowOpening,  // o_z <= H: the sensor head would be inside or beside the tube
  kMissesOpening,       // centre line crosses z = H outside R - r_b
  kHitsWall,            // enters the opening but crosses z = 0 outside R - r_b
  kOutOfRange,          // geometry fine, reflector farther than the sensor's range
};

class Collimator {
 public:
  Collimator(const CollimatorGeometry& geometry, const BeamModel& beam);

  // Where the beam goes relative to the tube standing at `fiducial` (ground plane, W).
  [[nodiscard]] BeamVerdict evaluate(const Vec2& fiducial, const Beam& beam) const;
  [[nodiscard]] bool sees(const Vec2& fiducial, const Beam& beam) const {
    return evaluate(fiducial, beam) == BeamVerdict::kSeen;
  }
  // The same for a tube standing anywhere, tilted or not (upright poses take the test above).
  [[nodiscard]] BeamVerdict evaluate(const TubePose& tube, const Beam& beam) const;
  [[nodiscard]] bool sees(const TubePose& tube, const Beam& beam) const {
    return evaluate(tube, beam) == BeamVerdict::kSeen;
  }

  // alpha_max = atan(2 (R - r_b) / H); 0 when the beam is as wide as the tube.
  [[nodiscard]] double acceptance_half_angle() const;
  // R - r_b: how far the beam centre may stray from the axis at either plane.
  [[nodiscard]] double clearance() const { return clearance_; }
  [[nodiscard]] const CollimatorGeometry& geometry() const { return geometry_; }
  [[nodiscard]] const BeamModel& beam_model() const { return beam_; }

 private:
  CollimatorGeometry geometry_;
  BeamModel beam_;
  double clearance_;     // R - r_b (negative: the beam never fits)
  double clearance_sq_;  // (R - r_b)^2
};

}  // namespace fidseek::sim
