#include "firmware/run_summary.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace fidseek::firmware {

namespace {

class JsonBuffer {
 public:
  JsonBuffer(char* buffer, std::size_t size) : buffer_(buffer), size_(size) {}

  [[gnu::format(printf, 2, 3)]] void raw(const char* format, ...) {
    if (!ok_) {
      return;
    }
    va_list args;
    va_start(args, format);
    const int n = std::vsnprintf(buffer_ + used_, size_ - used_, format, args);
    va_end(args);
    if (n < 0 || static_cast<std::size_t>(n) >= size_ - used_) {
      ok_ = false;
      return;
    }
    used_ += static_cast<std::size_t>(n);
  }
  // A JSON string with the escapes RFC 8259 requires.
  void string(const char* text) {
    raw("\"");
    for (const char* p = text; *p != '\0' && ok_; ++p) {
      const auto c = static_cast<unsigned char>(*p);
      if (c == '"' || c == '\\') {
        raw("\\%c", *p);
      } else if (c < 0x20) {
        raw("\\u%04x", c);
      } else {
        raw("%c", *p);
      }
    }
    raw("\"");
  }
  // JSON has no NaN or infinity: null.
  void number(double value) {
    if (std::isfinite(value)) {
      raw("%.9g", value);
    } else {
      raw("null");
    }
  }
  [[nodiscard]] std::size_t finish() {
    raw("\n");
    return ok_ ? used_ : 0;
  }

 private:
  char* buffer_;
  std::size_t size_;
  std::size_t used_ = 0;
  bool ok_ = true;
};

// "devices": the identity taken at bring-up (device_identity.hpp).
void devices_json(JsonBuffer& j, const DeviceIdentity& d) {
  const BaseIdentity& b = d.base;
  j.raw(", \"devices\": {\"base\": {\"name\": ");
  j.string(b.name.data());
  j.raw(", \"class\": ");
  j.string(b.robot_class.data());
  j.raw(", \"subclass\": ");
  j.string(b.subclass.data());
  j.raw(", \"config_received\": %s", b.has_config ? "true" : "false");
  if (b.has_config) {
    j.raw(", \"serial_number\": ");
    j.string(b.serial_number.data());
    j.raw(", \"firmware\": ");
    j.string(b.firmware.data());
    j.raw(", \"limits\": {\"max_speed_m_s\": ");
    j.number(b.limits.max_v_m_s);
    j.raw(", \"max_turn_rate_rad_s\": ");
    j.number(b.limits.max_w_rad_s);
    j.raw(", \"accel_m_s2\": ");
    j.number(b.limits.accel_m_s2);
    j.raw(", \"decel_m_s2\": ");
    j.number(b.limits.decel_m_s2);
    j.raw(", \"rot_accel_rad_s2\": ");
    j.number(b.limits.rot_accel_rad_s2);
    j.raw(", \"rot_decel_rad_s2\": ");
    j.number(b.limits.rot_decel_rad_s2);
    j.raw("}, \"limits_as_configured\": %s", b.limits_as_configured ? "true" : "false");
  }
  j.raw(", \"dist_conv_factor\": ");
  j.number(b.distance_mm_per_unit);
  j.raw(", \"angle_conv_factor\": ");
  j.number(b.angle_rad_per_unit);
  j.raw(", \"vel_conv_factor\": ");
  j.number(b.velocity_mm_s_per_unit);
  j.raw("}, \"servos\": [");
  bool first = true;
  for (const ServoIdentity& s : d.servos) {
    char model[24];
    servo_model_name(s.model, model, sizeof model);
    j.raw("%s{\"id\": %u, \"model\": %u, \"model_name\": ", first ? "" : ", ",
          static_cast<unsigned>(s.id), static_cast<unsigned>(s.model));
    j.string(model);
    j.raw(", \"firmware\": %u}", static_cast<unsigned>(s.firmware));
    first = false;
  }
  j.raw("], \"sensor\": ");
  j.string(d.sensor.data());
  j.raw("}");
}

}  // namespace

std::size_t format_summary_json(const RunSummary& s, char* buffer, std::size_t size) {
  JsonBuffer j(buffer, size);
  j.raw("{\"outcome\": ");
  j.string(to_string(s.outcome));
  j.raw(", \"completed\": %s", s.outcome == RunOutcome::kFinished ? "true" : "false");
  if (s.mission != nullptr) {
    j.raw(", \"method\": ");
    j.string(mission::to_string(s.mission->config().method));
    j.raw(", \"speed_m_s\": ");
    j.number(s.mission->config().base_speed);
  } else if (s.method != nullptr) {
    j.raw(", \"method\": ");
    j.string(s.method);
    j.raw(", \"speed_m_s\": ");
    j.number(s.speed_m_s);
  }
  j.raw(", \"reason\": ");
  j.string(s.reason);
  j.raw(", \"run_folder\": ");
  j.string(s.run_folder);
  j.raw(", \"duration_s\": ");
  j.number(s.duration_s);
  j.raw(", \"cycles\": %llu", static_cast<unsigned long long>(s.cycles));
  if (s.mission != nullptr) {
    j.raw(", \"intercepted\": %zu, \"fiducials\": [", s.mission->intercepted_count());
    const auto& records = s.mission->records();
    for (std::size_t i = 0; i < records.size(); ++i) {
      const mission::FiducialRecord& r = records[i];
      // 1-based, as on the console, in events.log and in fidseek-sim's JSON (paper table 1).
      j.raw("%s{\"index\": %zu, \"state\": ", i == 0 ? "" : ", ", i + 1);
      j.string(mission::to_string(r.state));
      j.raw(", \"search_time_s\": ");
      j.number(r.search_time);
      j.raw(", \"position_error_m\": ");
      j.number(r.position_error);
      j.raw(", \"points_tried\": %d, \"plans\": %d}", r.points_tried, r.plans);
    }
    j.raw("]");
  } else {
    j.raw(", \"intercepted\": 0, \"fiducials\": []");  // nothing ran
  }
  if (s.statistics != nullptr) {
    const CycleStatistics& c = *s.statistics;
    j.raw(", \"loop\": {\"rate_hz\": ");
    j.number(1.0 / c.nominal_period());
    j.raw(", \"period_mean_s\": ");
    j.number(c.period().mean());
    j.raw(", \"period_min_s\": ");
    j.number(c.period().min());
    j.raw(", \"period_max_s\": ");
    j.number(c.period().max());
    j.raw(", \"jitter_rms_s\": ");
    j.number(c.jitter_rms());
    j.raw(", \"jitter_p50_s\": ");
    j.number(c.jitter_quantile(0.5));
    j.raw(", \"jitter_p99_s\": ");
    j.number(c.jitter_quantile(0.99));
    j.raw(", \"jitter_max_s\": ");
    j.number(c.jitter_max());
    j.raw(", \"latency_max_s\": ");
    j.number(c.latency().max());
    j.raw(", \"work_mean_s\": ");
    j.number(c.work().mean());
    j.raw(", \"work_max_s\": ");
    j.number(c.work().max());
    j.raw(", \"overruns\": %llu", static_cast<unsigned long long>(c.overruns()));
    if (s.scheduling != nullptr) {
      j.raw(", \"scheduling\": ");
      j.string(s.scheduling);
    }
    j.raw("}");
  }
  j.raw(", \"lost_records\": %llu, \"lost_sensor_edges\": %llu",
        static_cast<unsigned long long>(s.lost_records),
        static_cast<unsigned long long>(s.lost_sensor_edges));
  if (s.devices != nullptr) {
    devices_json(j, *s.devices);
  }
  j.raw("}");
  return j.finish();
}

}  // namespace fidseek::firmware
