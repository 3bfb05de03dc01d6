#include "simulation/emulators/dynamixel/servo_bus.hpp"

#include <stdexcept>
#include <string>

namespace fidseek::sim::dynamixel {

ServoBus::ServoBus(int protocol) : protocol_(protocol) {
  if (protocol != 1 && protocol != 2) {
    throw std::invalid_argument("dynamixel protocol must be 1 or 2, not " +
                                std::to_string(protocol));
  }
}

bool ServoBus::attach(BusDevice& device) {
  return protocol_ == 1 ? protocol1_.attach(device) : protocol2_.attach(device);
}

void ServoBus::receive(const std::uint8_t* data, std::size_t n, ReplyBytes& replies) {
  if (protocol_ == 1) {
    protocol1_.receive(data, n, replies);
  } else {
    protocol2_.receive(data, n, replies);
  }
}

const ServoBus::Statistics& ServoBus::statistics() const {
  return protocol_ == 1 ? protocol1_.statistics() : protocol2_.statistics();
}

}  // namespace fidseek::sim::dynamixel
