#include "simulation/emulators/dynamixel/protocol2_bus.hpp"

#include "drivers/cyton/dynamixel_instruction.hpp"
#include "drivers/cyton/mx2_control_table.hpp"

namespace fidseek::sim::dynamixel {

namespace dxl = drivers::dynamixel;
namespace p2 = drivers::dynamixel::protocol2;
namespace mx2 = drivers::dynamixel::mx2;
namespace inst = drivers::dynamixel::instruction;
namespace err = drivers::dynamixel::protocol2::status_error;

namespace {

bool answers(const Mx2Registers& servo, ReplyKind kind) {
  return answers_at_level(servo.status_return_level(), kind);
}

std::uint16_t u16_at(const p2::Parameters& params, std::size_t i) {
  return static_cast<std::uint16_t>(params[i] | (params[i + 1] << 8U));
}

}  // namespace

bool Protocol2Bus::attach(BusDevice& device) {
  if (count_ == kMaxDevices) {
    return false;
  }
  servos_[count_] = Mx2Registers(device);
  registered_[count_] = Registered{};
  ++count_;
  return true;
}

std::size_t Protocol2Bus::find(std::uint8_t id) const {
  for (std::size_t i = 0; i < count_; ++i) {
    if (servos_[i].id() == id) {
      return i;
    }
  }
  return kMaxDevices;
}

void Protocol2Bus::reply(std::size_t index, std::uint8_t error, const std::uint8_t* params,
                         std::size_t count, ReplyBytes& replies) {
  const Mx2Registers& servo = servos_[index];
  const auto bits = static_cast<std::uint8_t>(error | (servo.alert() ? err::kAlertBit : 0U));
  if (p2::encode_status(servo.id(), bits, params, count, encoded_) != p2::EncodeResult::kOk ||
      replies.size() + encoded_.size() > replies.capacity()) {
    ++statistics_.dropped_replies;
    return;
  }
  for (const std::uint8_t byte : encoded_) {
    (void)replies.push_back(byte);  // room checked above
  }
  ++statistics_.replies;
}

void Protocol2Bus::receive(const std::uint8_t* data, std::size_t n, ReplyBytes& replies) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!decoder_.push(data[i])) {
      decoder_.reset();
    }
    for (;;) {
      const p2::Decoder::Event event = decoder_.poll();
      if (event == p2::Decoder::Event::kNeedMore) {
        break;
      }
      if (event == p2::Decoder::Event::kPacket) {
        ++statistics_.requests;
        handle(decoder_.packet(), replies);
      } else if (event == p2::Decoder::Event::kBadCrc) {
        ++statistics_.bad_checksums;
      }
    }
  }
}

std::uint8_t Protocol2Bus::apply_registered(std::size_t index) {
  Registered& r = registered_[index];
  if (!r.held) {
    return err::kInstruction;  // e-manual: ACTION without a REG_WRITE
  }
  r.held = false;
  servos_[index].set_registered(false);
  return servos_[index].write(r.address, r.data.data(), r.count);
}

void Protocol2Bus::handle(const Packet& request, ReplyBytes& replies) {
  if (request.instruction == inst::kStatus) {
    return;  // another servo's status (or our own echo): not a request
  }
  const bool broadcast = request.id == dxl::kBroadcastId;
  switch (request.instruction) {
    case inst::kPing: {
      for (std::uint8_t id = 0; id <= dxl::kMaxServoId; ++id) {
        const std::size_t index = find(id);
        if (index == kMaxDevices || (!broadcast && id != request.id)) {
          continue;
        }
        const std::uint16_t model = servos_[index].model_number();
        const std::uint8_t identity[3] = {static_cast<std::uint8_t>(model & 0xFFU),
                                          static_cast<std::uint8_t>(model >> 8U),
                                          Mx2Registers::kFirmwareVersion};
        reply(index, 0, identity, 3, replies);
      }
      return;
    }
    case inst::kRead:
      handle_read(request, replies);
      return;
    case inst::kWrite:
    case inst::kRegWrite:
      handle_write(request, replies);
      return;
    case inst::kAction:
      handle_action(request, replies);
      return;
    case inst::kFactoryReset:
      handle_factory_reset(request, replies);
      return;
    case inst::kReboot: {
      for (std::size_t i = 0; i < count_; ++i) {
        if (!broadcast && servos_[i].id() != request.id) {
          continue;
        }
        if (!broadcast && answers(servos_[i], ReplyKind::kOther)) {
          reply(i, request.params.empty() ? 0 : err::kInstruction, nullptr, 0, replies);
        }
        if (request.params.empty()) {
          registered_[i].held = false;
          servos_[i].reboot();
        }
      }
      return;
    }
    case inst::kSyncWrite:
      handle_sync_write(request);
      return;
    case inst::kSyncRead:
    case inst::kBulkRead:
      handle_group_read(request, replies);
      return;
    default: {
      const std::size_t index = broadcast ? kMaxDevices : find(request.id);
      if (index != kMaxDevices && answers(servos_[index], ReplyKind::kOther)) {
        reply(index, err::kInstruction, nullptr, 0, replies);
      }
      return;
    }
  }
}

void Protocol2Bus::handle_read(const Packet& request, ReplyBytes& replies) {
  const std::size_t index = request.id == dxl::kBroadcastId ? kMaxDevices : find(request.id);
  if (index == kMaxDevices || !answers(servos_[index], ReplyKind::kRead)) {
    return;
  }
  if (request.params.size() != 4) {
    reply(index, err::kInstruction, nullptr, 0, replies);
    return;
  }
  const std::uint16_t address = u16_at(request.params, 0);
  const std::uint16_t length = u16_at(request.params, 2);
  std::array<std::uint8_t, p2::kMaxParameters> data{};
  const std::uint8_t error =
      length < data.size() ? servos_[index].read(address, length, data.data()) : err::kDataLength;
  reply(index, error, data.data(), error == 0 ? length : 0, replies);
}

void Protocol2Bus::handle_write(const Packet& request, ReplyBytes& replies) {
  const bool broadcast = request.id == dxl::kBroadcastId;
  const bool well_formed = request.params.size() >= 3;
  const bool registering = request.instruction == inst::kRegWrite;
  for (std::size_t i = 0; i < count_; ++i) {
    if (!broadcast && servos_[i].id() != request.id) {
      continue;
    }
    std::uint8_t error = well_formed ? 0 : err::kInstruction;
    if (well_formed) {
      const std::uint16_t address = u16_at(request.params, 0);
      const std::size_t count = request.params.size() - 2;
      if (registering) {
        Registered& r = registered_[i];
        r.address = address;
        r.count = count;
        for (std::size_t k = 0; k < count; ++k) {
          r.data[k] = request.params[k + 2];
        }
        r.held = true;
        servos_[i].set_registered(true);
      } else {
        error = servos_[i].write(address, request.params.data() + 2, count);
      }
    }
    if (!broadcast && answers(servos_[i], ReplyKind::kOther)) {
      reply(i, error, nullptr, 0, replies);
    }
    if (!broadcast) {
      return;  // ids are unique on a working bus: the first match is the one addressed
    }
  }
}

void Protocol2Bus::handle_action(const Packet& request, ReplyBytes& replies) {
  if (request.id == dxl::kBroadcastId) {
    for (std::size_t i = 0; i < count_; ++i) {
      if (registered_[i].held) {
        (void)apply_registered(i);
      }
    }
    return;
  }
  const std::size_t index = find(request.id);
  if (index == kMaxDevices) {
    return;
  }
  const std::uint8_t error = apply_registered(index);
  if (answers(servos_[index], ReplyKind::kOther)) {
    reply(index, error, nullptr, 0, replies);
  }
}

void Protocol2Bus::handle_factory_reset(const Packet& request, ReplyBytes& replies) {
  const bool well_formed = request.params.size() == 1;
  const std::uint8_t mode = well_formed ? request.params[0] : 0;
  if (request.id == dxl::kBroadcastId) {
    if (!well_formed || mode == mx2::factory_reset::kAll) {
      return;  // firmware v42 on ignores a broadcast reset of every setting
    }
    for (std::size_t i = 0; i < count_; ++i) {
      registered_[i].held = false;
      (void)servos_[i].factory_reset(mode);
    }
    return;
  }
  const std::size_t index = find(request.id);
  if (index == kMaxDevices) {
    return;
  }
  const bool known = mode == mx2::factory_reset::kAll || mode == mx2::factory_reset::kAllButId ||
                     mode == mx2::factory_reset::kAllButIdAndBaud;
  const std::uint8_t error = !well_formed ? err::kInstruction : (known ? 0 : err::kDataRange);
  // The status leaves with the id and return level the servo had before the reset.
  if (answers(servos_[index], ReplyKind::kOther)) {
    reply(index, error, nullptr, 0, replies);
  }
  if (error == 0) {
    registered_[index].held = false;
    (void)servos_[index].factory_reset(mode);
  }
}

void Protocol2Bus::handle_sync_write(const Packet& request) {
  // address u16, length L u16, then [id, L bytes] per servo.
  if (request.id != dxl::kBroadcastId || request.params.size() < 4) {
    return;
  }
  const std::uint16_t address = u16_at(request.params, 0);
  const std::uint16_t length = u16_at(request.params, 2);
  const std::size_t body = request.params.size() - 4;
  if (length == 0 || body % (length + 1U) != 0) {
    return;  // malformed broadcast: no one answers it
  }
  for (std::size_t at = 4; at < request.params.size(); at += length + 1U) {
    const std::size_t index = find(request.params[at]);
    if (index != kMaxDevices) {
      (void)servos_[index].write(address, request.params.data() + at + 1, length);
    }
  }
}

void Protocol2Bus::handle_group_read(const Packet& request, ReplyBytes& replies) {
  // SYNC_READ: address u16, length u16, then the ids. BULK_READ: [id, address u16, length u16].
  const bool sync = request.instruction == inst::kSyncRead;
  const std::size_t head = sync ? 4 : 0;
  const std::size_t stride = sync ? 1 : 5;
  if (request.id != dxl::kBroadcastId || request.params.size() <= head ||
      (request.params.size() - head) % stride != 0) {
    return;
  }
  for (std::size_t at = head; at < request.params.size(); at += stride) {
    const std::size_t index = find(request.params[at]);
    if (index == kMaxDevices || !answers(servos_[index], ReplyKind::kRead)) {
      return;  // the servos after it wait for its status forever
    }
    const std::uint16_t address = sync ? u16_at(request.params, 0) : u16_at(request.params, at + 1);
    const std::uint16_t length = sync ? u16_at(request.params, 2) : u16_at(request.params, at + 3);
    std::array<std::uint8_t, p2::kMaxParameters> data{};
    const std::uint8_t error =
        length < data.size() ? servos_[index].read(address, length, data.data()) : err::kDataLength;
    reply(index, error, data.data(), error == 0 ? length : 0, replies);
  }
}

}  // namespace fidseek::sim::dynamixel
