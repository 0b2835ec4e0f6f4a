// One tick of a CAN device emulator's process: every frame waiting on the driver's connection
// answered at once (at most `max_frames`), in the emulator's own handle(frame, now, out).
#pragma once

#include "phri/drivers/can_port.hpp"

#include <memory>
#include <vector>

namespace phri::drivers {

enum class ServeTick { Answered, Disconnected };

// Emu: handle(const CanFrame&, double now_s, std::vector<CanFrame>& out). `out` is the caller's
// (reused: no allocation per tick once it has grown).
template <class Emu, class Clock>
ServeTick answerWaitingFrames(Emu& emu, CanPort& port, Clock&& clock, std::vector<CanFrame>& out, int max_frames = 64) {
  for (int k = 0; k < max_frames; ++k) {
    CanFrame f;
    CanErrorFrame e;
    const CanResult r = port.receive(f, e, 0);
    if (r == CanResult::Closed) return ServeTick::Disconnected;
    if (r != CanResult::Ok) break;
    out.clear();
    emu.handle(f, clock(), out);
    for (const auto& o : out) port.send(o);
  }
  return ServeTick::Answered;
}

enum class Link { Waiting, JustConnected, Connected, JustDisconnected };

// One tick of the emulator's end of the test bus: a driver accepted while none is connected, else
// every frame waiting answered. Says what happened to the connection, for the emulator to log.
template <class Emu, class Clock>
Link serveTick(UnixBusListener& listener, std::unique_ptr<SocketPairCanPort>& port, Emu& emu, Clock&& clock,
               std::vector<CanFrame>& out) {
  if (!port) {
    port = listener.accept(0);
    return port ? Link::JustConnected : Link::Waiting;
  }
  if (answerWaitingFrames(emu, *port, clock, out) == ServeTick::Disconnected) {
    port.reset();
    return Link::JustDisconnected;
  }
  return Link::Connected;
}

}  // namespace phri::drivers
