#pragma once
// Where the control cycle writes its records: the run log on the robot, a memory buffer in a
// test. One call per complete line.

#include <cstddef>

#include "firmware/run_record.hpp"

namespace fidseek::firmware {

class RecordSink {
 public:
  virtual ~RecordSink() = default;
  // `line` ends in '\n'; `durable`: on the medium before returning (events, faults). False when
  // the line could not be written. Must not allocate.
  [[nodiscard]] virtual bool write(const char* line, std::size_t length, bool durable) = 0;

 protected:
  RecordSink() = default;
  RecordSink(const RecordSink&) = default;
  RecordSink& operator=(const RecordSink&) = default;
};

}  // namespace fidseek::firmware
