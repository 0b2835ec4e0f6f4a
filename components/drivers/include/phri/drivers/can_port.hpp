// A CAN port: classic CAN 2.0 frames (struct can_frame, 8 data bytes), sent and received with a
// timeout, with the controller's error frames and bus-off reported as results, never thrown in the
// loop. Two implementations: SocketCAN (a kernel CAN interface: can0, vcan0) and a socketpair
// carrying struct can_frame (the test bus: the emulators and the drivers in one or two processes).
#pragma once

#include <linux/can.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace phri::drivers {

struct CanFrame {
  std::uint32_t id = 0;     // 11-bit standard or 29-bit extended identifier
  bool extended = false;
  bool rtr = false;
  std::uint8_t dlc = 0;     // 0..8
  std::array<std::uint8_t, 8> data{};
  std::int64_t stamp_ns = 0;  // reception time (SO_TIMESTAMP on SocketCAN; CLOCK_REALTIME), 0 when sent
};

// What an error frame (CAN_ERR_FLAG) says, decoded from linux/can/error.h.
struct CanErrorFrame {
  bool bus_off = false;
  bool error_passive = false;   // rx or tx error counter >= 128
  bool warning = false;         // rx or tx error counter >= 96
  bool tx_timeout = false;
  bool lost_arbitration = false;
  bool no_ack = false;          // nobody acknowledged: no other node on the bus
  bool bus_error = false;
  bool restarted = false;       // the controller came back from bus-off
  std::uint32_t class_mask = 0; // the CAN_ERR_* class bits of can_id
};

enum class CanResult {
  Ok,
  Timeout,     // nothing within the timeout
  ErrorFrame,  // an error frame arrived: see error (bus_off among them)
  BusOff,      // the interface is down (write failed with ENETDOWN) or the controller went bus-off
  Closed,      // the other end of the test bus closed, or the socket failed
  Again,       // the transmit queue is full (ENOBUFS): the frame was not sent
  Invalid,     // a frame phri cannot represent (dlc > 8) or a malformed datagram on the test bus
};
const char* toString(CanResult r);

// Raw struct can_frame <-> CanFrame. fromRaw returns false for a dlc above 8.
bool fromRaw(const struct can_frame& raw, CanFrame& out);
struct can_frame toRaw(const CanFrame& f);
// The error frame's content (call when raw.can_id has CAN_ERR_FLAG).
CanErrorFrame decodeErrorFrame(const struct can_frame& raw);
std::string describe(const CanErrorFrame& e);
std::string describe(const CanFrame& f);  // "0x0E4 [6] 0B 11 00 00 80 3F"

// A receive filter with SocketCAN's meaning: a frame passes when (id & mask) == (filter_id & mask).
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};

class CanPort {
 public:
  virtual ~CanPort() = default;
  virtual CanResult send(const CanFrame& f) = 0;
  // Waits up to timeout_us (0: poll) for a data frame or an error frame. On ErrorFrame, error holds it.
  virtual CanResult receive(CanFrame& f, CanErrorFrame& error, int timeout_us) = 0;
  // Replaces the receive filters (empty: every frame). Error frames always pass.
  virtual void setFilters(const std::vector<CanFilter>& filters) = 0;
  virtual std::string name() const = 0;
};

// SocketCAN raw socket on a kernel interface. Throws std::runtime_error with the interface name
// and errno text when the interface does not exist or the socket cannot be set up.
class SocketCanPort final : public CanPort {
 public:
  explicit SocketCanPort(const std::string& interface);
  ~SocketCanPort() override;
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;
  CanResult send(const CanFrame& f) override;
  CanResult receive(CanFrame& f, CanErrorFrame& error, int timeout_us) override;
  void setFilters(const std::vector<CanFilter>& filters) override;
  std::string name() const override { return interface_; }

 private:
  std::string interface_;
  int fd_ = -1;
};

// One end of the test bus: an AF_UNIX SOCK_SEQPACKET socket carrying one struct can_frame per
// datagram. Filters act in user space with SocketCAN's rule; error frames always pass.
class SocketPairCanPort final : public CanPort {
 public:
  // Takes ownership of fd.
  SocketPairCanPort(int fd, std::string name);
  ~SocketPairCanPort() override;
  SocketPairCanPort(const SocketPairCanPort&) = delete;
  SocketPairCanPort& operator=(const SocketPairCanPort&) = delete;
  CanResult send(const CanFrame& f) override;
  CanResult receive(CanFrame& f, CanErrorFrame& error, int timeout_us) override;
  void setFilters(const std::vector<CanFilter>& filters) override { filters_ = filters; }
  std::string name() const override { return name_; }
  // Sends an error frame to the other end, as a CAN controller reports one (fault injection).
  CanResult sendErrorFrame(const CanErrorFrame& e);
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  std::string name_;
  std::vector<CanFilter> filters_;
};

// Both ends of a fresh test bus.
struct SocketPairBus {
  SocketPairCanPort a;
  SocketPairCanPort b;
};
SocketPairBus makeSocketPairBus();

// The test bus between two processes: an abstract AF_UNIX SOCK_SEQPACKET socket "phri-can/NAME"
// (no file; per network namespace). The emulator listens, the driver connects. Throws
// std::runtime_error naming the bus.
class UnixBusListener {
 public:
  explicit UnixBusListener(const std::string& name);
  ~UnixBusListener();
  UnixBusListener(const UnixBusListener&) = delete;
  UnixBusListener& operator=(const UnixBusListener&) = delete;
  // A connected driver's end, or null when none connected within timeout_us.
  std::unique_ptr<SocketPairCanPort> accept(int timeout_us);
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  int fd_ = -1;
};
// Connects to a listening bus, retrying until timeout_s (the emulator may start after the driver).
std::unique_ptr<SocketPairCanPort> connectUnixBus(const std::string& name, double timeout_s);
// "unix:NAME" (the test bus, connecting) or a kernel interface name (SocketCAN).
std::unique_ptr<CanPort> openCanPort(const std::string& spec, double timeout_s);
// A bus spec as the process files give it: a kernel interface stays; "unix:NAME" becomes
// "unix:NAME-<domain>" (parallel systems on one host keep their test buses apart).
std::string busForDomain(const std::string& spec, int domain);

// The drivers' and emulators' clock: steady seconds (what their `clock` arguments take).
double steadySeconds();

// True when a data frame passes the filters (empty filters pass everything).
bool passes(const std::vector<CanFilter>& filters, const CanFrame& f);

}  // namespace phri::drivers
