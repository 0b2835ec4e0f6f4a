// The serve loop of the serial devices' emulators (URG-04LX, BH8): bytes from the line to
// receive(), the device's own output from advance(), both written back; a pty master that reads
// "closed" while no driver has the slave open waits for one.
#pragma once

#include "phri/drivers/serial_port.hpp"

#include <atomic>
#include <ctime>
#include <functional>
#include <string>
#include <string_view>

namespace phri::drivers {

// Emu: receive(std::string_view, double now, std::string& out) and advance(double now, std::string& out).
template <class Emu>
void serveSerial(Emu& emu, SerialPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop,
                 const std::string& banner = {}) {
  char buf[512];
  std::string out;
  if (!banner.empty()) port.write(banner);
  while (!stop.load(std::memory_order_relaxed)) {
    std::size_t n = 0;
    const SerialResult r = port.read(buf, sizeof buf, n, 2000);
    const double now = clock();
    out.clear();
    if (r == SerialResult::Ok) emu.receive(std::string_view(buf, n), now, out);
    if (r == SerialResult::Closed) {
      if (!port.open()) return;
      struct timespec ts {0, 5000000};
      nanosleep(&ts, nullptr);
    }
    emu.advance(now, out);
    if (!out.empty()) port.write(out);
  }
}

// One tick of a serial emulator's process: the bytes waiting on the line to receive(), the device's
// own output from advance(), written back while a driver holds the slave (`out`: the caller's).
template <class Emu>
void serveSerialTick(Emu& emu, SerialPort& port, double now_s, std::string& out) {
  char buf[512];
  std::size_t n = 0;
  const SerialResult r = port.read(buf, sizeof buf, n, 0);
  out.clear();
  if (r == SerialResult::Ok) emu.receive(std::string_view(buf, n), now_s, out);
  // Closed: no driver holds the slave (yet, or any more); the device goes on for the next one.
  emu.advance(now_s, out);
  if (!out.empty() && r != SerialResult::Closed) port.write(out);
}

}  // namespace phri::drivers
