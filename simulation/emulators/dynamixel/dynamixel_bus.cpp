#include "simulation/emulators/dynamixel/dynamixel_bus.hpp"

#include <array>

#include "drivers/cyton/dynamixel_instruction.hpp"
#include "drivers/cyton/status_error.hpp"

namespace fidseek::sim::dynamixel {

namespace dxl = drivers::dynamixel;
namespace p1 = drivers::dynamixel::protocol1;
namespace inst = drivers::dynamixel::instruction;

namespace {

bool answers(const BusDevice& device, ReplyKind kind) {
  return answers_at_level(device.status_return_level(), kind);
}

}  // namespace

bool DynamixelBus::attach(BusDevice& device) { return devices_.push_back(&device); }

BusDevice* DynamixelBus::find(std::uint8_t id) {
  for (BusDevice* device : devices_) {
    if (device->id() == id) {
      return device;
    }
  }
  return nullptr;
}

void DynamixelBus::reply(const BusDevice& device, std::uint8_t error, const std::uint8_t* params,
                         std::size_t count, ReplyBytes& replies) {
  const std::uint8_t bits = static_cast<std::uint8_t>(error | device.alarm_bits());
  if (p1::encode_status(device.id(), bits, params, count, encoded_) != p1::EncodeResult::kOk) {
    ++statistics_.dropped_replies;
    return;
  }
  if (replies.size() + encoded_.size() > replies.capacity()) {
    ++statistics_.dropped_replies;
    return;
  }
  for (const std::uint8_t byte : encoded_) {
    (void)replies.push_back(byte);  // room checked above
  }
  ++statistics_.replies;
}

void DynamixelBus::register_write(BusDevice& device, const p1::WriteRequest& w) {
  Registered entry;
  entry.device = &device;
  entry.address = w.address;
  entry.count = w.count;
  for (std::size_t i = 0; i < w.count && i < entry.data.size(); ++i) {
    entry.data[i] = w.data[i];
  }
  for (Registered& r : registered_) {
    if (r.device == &device) {
      r = entry;  // one registered instruction per servo
      return;
    }
  }
  (void)registered_.push_back(entry);  // at most one per attached device: fits
}

std::uint8_t DynamixelBus::apply_registered(const BusDevice* only) {
  std::uint8_t error = 0;
  FixedVector<Registered, kMaxDevices> kept;
  for (const Registered& r : registered_) {
    if (only == nullptr || r.device == only) {
      error = r.device->write(r.address, r.data.data(), r.count);
    } else {
      (void)kept.push_back(r);
    }
  }
  registered_ = kept;
  return error;
}

void DynamixelBus::receive(const std::uint8_t* data, std::size_t n, ReplyBytes& replies) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!decoder_.push(data[i])) {
      decoder_.reset();
    }
    for (;;) {
      const p1::Decoder::Event event = decoder_.poll();
      if (event == p1::Decoder::Event::kNeedMore) {
        break;
      }
      if (event == p1::Decoder::Event::kPacket) {
        ++statistics_.requests;
        handle(decoder_.packet(), replies);
      } else if (event == p1::Decoder::Event::kBadChecksum) {
        ++statistics_.bad_checksums;
        BusDevice* device = find(decoder_.rejected_id());
        if (device != nullptr && answers(*device, ReplyKind::kOther)) {
          reply(*device, dxl::status_error::kChecksum, nullptr, 0, replies);
        }
      }
    }
  }
}

void DynamixelBus::handle(const p1::Packet& request, ReplyBytes& replies) {
  const bool broadcast = request.id == dxl::kBroadcastId;
  switch (request.instruction()) {
    case inst::kPing: {
      BusDevice* device = broadcast ? nullptr : find(request.id);
      if (device != nullptr) {
        reply(*device, 0, nullptr, 0, replies);
      }
      return;
    }
    case inst::kRead: {
      BusDevice* device = broadcast ? nullptr : find(request.id);
      if (device == nullptr || !answers(*device, ReplyKind::kRead)) {
        return;
      }
      p1::ReadRequest read;
      if (!p1::parse_read(request, read)) {
        reply(*device, dxl::status_error::kInstruction, nullptr, 0, replies);
        return;
      }
      std::array<std::uint8_t, p1::kMaxParameters> data{};
      const std::uint8_t error = device->read(read.address, read.length, data.data());
      reply(*device, error, data.data(), error == 0 ? read.length : 0, replies);
      return;
    }
    case inst::kWrite: {
      p1::WriteRequest write;
      const bool well_formed = p1::parse_write(request, write);
      if (broadcast) {
        for (BusDevice* device : devices_) {
          if (well_formed) {
            (void)device->write(write.address, write.data, write.count);
          }
        }
        return;
      }
      BusDevice* device = find(request.id);
      if (device == nullptr) {
        return;
      }
      const std::uint8_t error = well_formed ? device->write(write.address, write.data, write.count)
                                             : dxl::status_error::kInstruction;
      if (answers(*device, ReplyKind::kOther)) {
        reply(*device, error, nullptr, 0, replies);
      }
      return;
    }
    case inst::kRegWrite: {
      p1::WriteRequest write;
      const bool well_formed = p1::parse_reg_write(request, write);
      if (broadcast) {
        for (BusDevice* device : devices_) {
          if (well_formed) {
            register_write(*device, write);
          }
        }
        return;
      }
      BusDevice* device = find(request.id);
      if (device == nullptr) {
        return;
      }
      if (well_formed) {
        register_write(*device, write);
      }
      if (answers(*device, ReplyKind::kOther)) {
        reply(*device, well_formed ? 0 : dxl::status_error::kInstruction, nullptr, 0, replies);
      }
      return;
    }
    case inst::kAction: {
      if (broadcast) {
        (void)apply_registered(nullptr);
        return;
      }
      BusDevice* device = find(request.id);
      if (device == nullptr) {
        return;
      }
      const std::uint8_t error = apply_registered(device);
      if (answers(*device, ReplyKind::kOther)) {
        reply(*device, error, nullptr, 0, replies);
      }
      return;
    }
    case inst::kFactoryReset: {
      const bool well_formed = request.params.empty();
      if (broadcast) {
        for (BusDevice* device : devices_) {
          if (well_formed) {
            device->factory_reset(false, false);
          }
        }
        return;
      }
      BusDevice* device = find(request.id);
      if (device == nullptr) {
        return;
      }
      if (!well_formed) {
        if (answers(*device, ReplyKind::kOther)) {
          reply(*device, dxl::status_error::kInstruction, nullptr, 0, replies);
        }
        return;
      }
      // The status leaves before the reset takes effect, with the old id and return level.
      if (answers(*device, ReplyKind::kOther)) {
        reply(*device, 0, nullptr, 0, replies);
      }
      device->factory_reset(false, false);
      return;
    }
    case inst::kSyncWrite: {
      p1::SyncWriteRequest sync;
      if (!broadcast || !p1::parse_sync_write(request, sync)) {
        return;  // no one to answer a malformed broadcast
      }
      for (std::size_t i = 0; i < sync.count; ++i) {
        BusDevice* device = find(sync.id(i));
        if (device != nullptr) {
          (void)device->write(sync.address, sync.data(i), sync.data_length);
        }
      }
      return;
    }
    case inst::kBulkRead: {
      p1::BulkReadRequest bulk;
      if (!broadcast || !p1::parse_bulk_read(request, bulk)) {
        return;
      }
      for (const p1::BulkReadItem& item : bulk.items) {
        BusDevice* device = find(item.id);
        if (device == nullptr || !answers(*device, ReplyKind::kRead)) {
          return;  // the servos after it wait for its status forever
        }
        std::array<std::uint8_t, p1::kMaxParameters> data{};
        const std::uint8_t error = device->read(item.address, item.length, data.data());
        reply(*device, error, data.data(), error == 0 ? item.length : 0, replies);
      }
      return;
    }
    default: {
      BusDevice* device = broadcast ? nullptr : find(request.id);
      if (device != nullptr && answers(*device, ReplyKind::kOther)) {
        reply(*device, dxl::status_error::kInstruction, nullptr, 0, replies);
      }
      return;
    }
  }
}

}  // namespace fidseek::sim::dynamixel
