// Emulated CiA 402 wheel drives on a CAN port: NMT with the boot-up and the heartbeat, an expedited
// SDO server over the objects the wheel driver uses, the drive state machine on the controlword,
// profile velocity mode ramping at the profile acceleration / deceleration (quick stop at its own),
// synchronous RPDOs applied at the SYNC (transmission type 0..240), TPDOs on SYNC, the RPDO deadline (a silent master: quick stop and EMCY 0x8250), and faults
// injected by the tests (EMCY with its code, the drive in fault; a drive that stops answering).
#pragma once

#include "phri/drivers/can_port.hpp"
#include "phri/drivers/canopen.hpp"

#include <atomic>
#include <functional>
#include <map>
#include <vector>

namespace phri::drivers::canopen {

class Ds402Emulator {
 public:
  explicit Ds402Emulator(std::vector<int> nodes);
  void handle(const CanFrame& f, double now_s, std::vector<CanFrame>& out);
  void advance(double now_s, std::vector<CanFrame>& out);
  void injectFault(int node, std::uint16_t emcy_code);
  void setSilent(int node, bool silent);

  struct Drive {
    int node = 0;
    NmtState nmt = NmtState::BootUp;
    DriveState state = DriveState::SwitchOnDisabled;
    std::uint16_t last_controlword = 0;
    double velocity = 0, position = 0, target = 0;  // counts/s, counts
    std::map<std::uint32_t, std::uint32_t> od;      // (index << 8 | sub) -> value
    double last_rpdo_s = -1, next_heartbeat_s = 0;
    bool silent = false, boot_pending = false;
    bool rpdo_pending = false;  // a synchronous RPDO waiting for the SYNC
    std::uint16_t pending_controlword = 0;
    std::int32_t pending_target = 0;
  };
  const Drive& drive(int node) const;

 private:
  Drive* find(int node);
  std::uint16_t statusword(const Drive& d) const;
  void onControlword(Drive& d, std::uint16_t cw);
  std::vector<Drive> drives_;
  double now_ = 0;
};

void serve(Ds402Emulator& emu, CanPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop);

}  // namespace phri::drivers::canopen
