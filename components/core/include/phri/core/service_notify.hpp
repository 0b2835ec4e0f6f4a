// The systemd service-manager protocol (sd_notify(3)), written out: datagrams of KEY=VALUE lines to
// the socket in $NOTIFY_SOCKET. READY=1 once the component is active, STATUS= its state, WATCHDOG=1
// from the control loop at half of $WATCHDOG_USEC (a hung loop stops feeding it and the manager
// kills and restarts the unit: WatchdogSec=), STOPPING=1 on shutdown. Without $NOTIFY_SOCKET (not
// under systemd, Type=simple) every call does nothing. The protocol is a few lines; no library.
#pragma once

#include <chrono>
#include <string>

namespace phri {

class ServiceNotifier {
 public:
  // Reads the environment once: NOTIFY_SOCKET (a path, or @name for the abstract namespace),
  // WATCHDOG_USEC and WATCHDOG_PID (the watchdog is ours only when the pid is this process).
  ServiceNotifier();
  ~ServiceNotifier();
  ServiceNotifier(const ServiceNotifier&) = delete;
  ServiceNotifier& operator=(const ServiceNotifier&) = delete;

  bool enabled() const { return fd_ >= 0; }
  // The watchdog's interval from WATCHDOG_USEC (zero: none asked for).
  std::chrono::microseconds watchdogInterval() const { return watchdog_; }

  void ready(const std::string& status);
  void status(const std::string& status);
  void stopping(const std::string& status);
  // From the control loop, every tick: sends WATCHDOG=1 when half the interval has passed since the
  // last one (one clock read and a compare otherwise).
  void watchdog(std::chrono::steady_clock::time_point now);

  // Sends `message` as one datagram; false when not enabled or the send failed (never throws).
  bool send(const std::string& message);

 private:
  int fd_ = -1;
  std::string address_;  // sockaddr_un's sun_path, a leading '\0' for the abstract namespace
  std::chrono::microseconds watchdog_{0};
  std::chrono::steady_clock::time_point last_ping_{};
};

}  // namespace phri
