#include "phri/drivers/can_port.hpp"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace phri::drivers {

const char* toString(CanResult r) {
  switch (r) {
    case CanResult::Ok: return "ok";
    case CanResult::Timeout: return "timeout";
    case CanResult::ErrorFrame: return "error frame";
    case CanResult::BusOff: return "bus off";
    case CanResult::Closed: return "closed";
    case CanResult::Again: return "transmit queue full";
    case CanResult::Invalid: return "invalid frame";
  }
  return "?";
}

bool fromRaw(const struct can_frame& raw, CanFrame& out) {
  if (raw.can_dlc > 8) return false;
  out.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
  out.rtr = (raw.can_id & CAN_RTR_FLAG) != 0;
  out.id = raw.can_id & (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  out.dlc = raw.can_dlc;
  out.data = {};
  std::memcpy(out.data.data(), raw.data, raw.can_dlc);
  return true;
}

struct can_frame toRaw(const CanFrame& f) {
  struct can_frame raw {};
  raw.can_id = f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (f.id & CAN_SFF_MASK);
  if (f.rtr) raw.can_id |= CAN_RTR_FLAG;
  raw.can_dlc = f.dlc > 8 ? 8 : f.dlc;
  std::memcpy(raw.data, f.data.data(), raw.can_dlc);
  return raw;
}

CanErrorFrame decodeErrorFrame(const struct can_frame& raw) {
  CanErrorFrame e;
  e.class_mask = raw.can_id & CAN_ERR_MASK;
  e.bus_off = (raw.can_id & CAN_ERR_BUSOFF) != 0;
  e.tx_timeout = (raw.can_id & CAN_ERR_TX_TIMEOUT) != 0;
  e.lost_arbitration = (raw.can_id & CAN_ERR_LOSTARB) != 0;
  e.no_ack = (raw.can_id & CAN_ERR_ACK) != 0;
  e.bus_error = (raw.can_id & CAN_ERR_BUSERROR) != 0;
  e.restarted = (raw.can_id & CAN_ERR_RESTARTED) != 0;
  if ((raw.can_id & CAN_ERR_CRTL) && raw.can_dlc >= 2) {
    const std::uint8_t c = raw.data[1];
    e.error_passive = (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0;
    e.warning = (c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0;
  }
  return e;
}

std::string describe(const CanErrorFrame& e) {
  std::string s;
  auto add = [&](bool on, const char* what) {
    if (!on) return;
    if (!s.empty()) s += ", ";
    s += what;
  };
  add(e.bus_off, "bus off");
  add(e.error_passive, "error passive");
  add(e.warning, "error warning");
  add(e.tx_timeout, "transmit timeout");
  add(e.lost_arbitration, "lost arbitration");
  add(e.no_ack, "no acknowledge");
  add(e.bus_error, "bus error");
  add(e.restarted, "controller restarted");
  if (s.empty()) {
    char b[48];
    std::snprintf(b, sizeof b, "error class 0x%X", e.class_mask);
    s = b;
  }
  return s;
}

std::string describe(const CanFrame& f) {
  char b[64];
  int n = std::snprintf(b, sizeof b, f.extended ? "0x%08X [%u]" : "0x%03X [%u]", f.id, f.dlc);
  for (int i = 0; i < f.dlc && i < 8 && n < 60; ++i) n += std::snprintf(b + n, sizeof b - n, " %02X", f.data[i]);
  return b;
}

bool passes(const std::vector<CanFilter>& filters, const CanFrame& f) {
  if (filters.empty()) return true;
  const std::uint32_t id = f.id | (f.extended ? CAN_EFF_FLAG : 0u) | (f.rtr ? CAN_RTR_FLAG : 0u);
  for (const auto& flt : filters)
    if ((id & flt.mask) == (flt.id & flt.mask)) return true;
  return false;
}

namespace {

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

// Waits for readability; returns >0 ready, 0 timeout, <0 error (not EINTR).
int waitReadable(int fd, int timeout_us) {
  struct pollfd p {fd, POLLIN, 0};
  const int ms = timeout_us <= 0 ? 0 : (timeout_us + 999) / 1000;
  for (;;) {
    const int r = ::poll(&p, 1, ms);
    if (r < 0 && errno == EINTR) continue;
    if (r > 0 && (p.revents & (POLLERR | POLLNVAL))) return -1;
    if (r > 0 && !(p.revents & POLLIN) && (p.revents & POLLHUP)) return -1;
    return r;
  }
}

CanResult sendRaw(int fd, const CanFrame& f) {
  if (f.dlc > 8) return CanResult::Invalid;
  const struct can_frame raw = toRaw(f);
  for (;;) {
    const ssize_t n = ::send(fd, &raw, sizeof raw, MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(sizeof raw)) return CanResult::Ok;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == ENOBUFS || errno == EAGAIN)) return CanResult::Again;
    if (n < 0 && (errno == ENETDOWN || errno == ENXIO)) return CanResult::BusOff;
    return CanResult::Closed;
  }
}

// A received raw frame to a result: error frames decoded, data frames filtered by the caller.
CanResult classify(const struct can_frame& raw, CanFrame& f, CanErrorFrame& error) {
  if (raw.can_id & CAN_ERR_FLAG) {
    error = decodeErrorFrame(raw);
    return CanResult::ErrorFrame;
  }
  return fromRaw(raw, f) ? CanResult::Ok : CanResult::Invalid;
}

std::int64_t nowMonotonicNs() {
  struct timespec ts {};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

std::int64_t nowRealtimeNs() {
  struct timespec ts {};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace

SocketCanPort::SocketCanPort(const std::string& interface) : interface_(interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ)
    throw std::runtime_error("CAN interface '" + interface + "': expected a name of 1 to " +
                             std::to_string(IFNAMSIZ - 1) + " characters");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) throw std::runtime_error(errnoText("CAN interface '" + interface + "': socket(PF_CAN)"));
  struct ifreq ifr {};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
    const std::string msg = errnoText("CAN interface '" + interface + "': no such interface");
    ::close(fd_);
    throw std::runtime_error(msg);
  }
  // Every controller error is reported to us as an error frame: bus-off above all.
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  const int on = 1;
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0 ||
      ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) < 0) {
    const std::string msg = errnoText("CAN interface '" + interface + "': setsockopt");
    ::close(fd_);
    throw std::runtime_error(msg);
  }
  struct sockaddr_can addr {};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<struct sockaddr*>(&addr), sizeof addr) < 0) {
    const std::string msg = errnoText("CAN interface '" + interface + "': bind");
    ::close(fd_);
    throw std::runtime_error(msg);
  }
}

SocketCanPort::~SocketCanPort() {
  if (fd_ >= 0) ::close(fd_);
}

CanResult SocketCanPort::send(const CanFrame& f) { return sendRaw(fd_, f); }

CanResult SocketCanPort::receive(CanFrame& f, CanErrorFrame& error, int timeout_us) {
  const int w = waitReadable(fd_, timeout_us);
  if (w == 0) return CanResult::Timeout;
  if (w < 0) return CanResult::BusOff;
  struct can_frame raw {};
  struct iovec iov {&raw, sizeof raw};
  alignas(struct cmsghdr) char control[CMSG_SPACE(sizeof(struct timeval))];
  struct msghdr msg {};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  ssize_t n;
  do n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  while (n < 0 && errno == EINTR);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return CanResult::Timeout;
  if (n < 0 && errno == ENETDOWN) return CanResult::BusOff;
  if (n != static_cast<ssize_t>(sizeof raw)) return n < 0 ? CanResult::Closed : CanResult::Invalid;
  const CanResult r = classify(raw, f, error);
  if (r != CanResult::Ok) return r;
  f.stamp_ns = 0;
  for (struct cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
      struct timeval tv {};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      f.stamp_ns = static_cast<std::int64_t>(tv.tv_sec) * 1000000000LL + tv.tv_usec * 1000LL;
    }
  if (f.stamp_ns == 0) f.stamp_ns = nowRealtimeNs();
  return CanResult::Ok;
}

void SocketCanPort::setFilters(const std::vector<CanFilter>& filters) {
  std::vector<struct can_filter> raw;
  for (const auto& flt : filters) raw.push_back({flt.id, flt.mask});
  // Zero filters in the kernel would drop every data frame: no filters means all frames.
  if (raw.empty()) raw.push_back({0, 0});
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(),
                   static_cast<socklen_t>(raw.size() * sizeof(struct can_filter))) < 0)
    throw std::runtime_error(errnoText("CAN interface '" + interface_ + "': CAN_RAW_FILTER"));
}

SocketPairCanPort::SocketPairCanPort(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

SocketPairCanPort::~SocketPairCanPort() {
  if (fd_ >= 0) ::close(fd_);
}

CanResult SocketPairCanPort::send(const CanFrame& f) { return sendRaw(fd_, f); }

CanResult SocketPairCanPort::sendErrorFrame(const CanErrorFrame& e) {
  struct can_frame raw {};
  raw.can_id = CAN_ERR_FLAG;
  raw.can_dlc = CAN_ERR_DLC;
  if (e.bus_off) raw.can_id |= CAN_ERR_BUSOFF;
  if (e.tx_timeout) raw.can_id |= CAN_ERR_TX_TIMEOUT;
  if (e.lost_arbitration) raw.can_id |= CAN_ERR_LOSTARB;
  if (e.no_ack) raw.can_id |= CAN_ERR_ACK;
  if (e.bus_error) raw.can_id |= CAN_ERR_BUSERROR;
  if (e.restarted) raw.can_id |= CAN_ERR_RESTARTED;
  if (e.error_passive || e.warning) {
    raw.can_id |= CAN_ERR_CRTL;
    raw.data[1] = static_cast<std::uint8_t>((e.error_passive ? CAN_ERR_CRTL_TX_PASSIVE : 0) |
                                            (e.warning ? CAN_ERR_CRTL_TX_WARNING : 0));
  }
  const ssize_t n = ::send(fd_, &raw, sizeof raw, MSG_NOSIGNAL);
  return n == static_cast<ssize_t>(sizeof raw) ? CanResult::Ok : CanResult::Closed;
}

CanResult SocketPairCanPort::receive(CanFrame& f, CanErrorFrame& error, int timeout_us) {
  // Frames the filters drop are consumed within the same timeout, as the kernel would never deliver them.
  const std::int64_t until = nowMonotonicNs() + static_cast<std::int64_t>(timeout_us) * 1000;
  for (bool first = true;; first = false) {
    const int left_us = first ? timeout_us : static_cast<int>(std::max<std::int64_t>(0, (until - nowMonotonicNs()) / 1000));
    const int w = waitReadable(fd_, left_us);
    if (w == 0) return CanResult::Timeout;
    if (w < 0) return CanResult::Closed;
    struct can_frame raw {};
    ssize_t n;
    do n = ::recv(fd_, &raw, sizeof raw, MSG_DONTWAIT);
    while (n < 0 && errno == EINTR);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    if (n == 0) return CanResult::Closed;
    if (n != static_cast<ssize_t>(sizeof raw)) return n < 0 ? CanResult::Closed : CanResult::Invalid;
    const CanResult r = classify(raw, f, error);
    if (r != CanResult::Ok) return r;
    if (!passes(filters_, f)) continue;
    f.stamp_ns = nowRealtimeNs();
    return CanResult::Ok;
  }
}

namespace {
socklen_t unixAddress(const std::string& name, struct sockaddr_un& addr) {
  const std::string path = "phri-can/" + name;
  if (name.empty() || path.size() + 1 > sizeof addr.sun_path)
    throw std::runtime_error("test CAN bus '" + name + "': expected a name of 1 to " +
                             std::to_string(sizeof addr.sun_path - 10) + " characters");
  addr = {};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path + 1, path.data(), path.size());  // abstract: a leading NUL
  return static_cast<socklen_t>(offsetof(struct sockaddr_un, sun_path) + 1 + path.size());
}
}  // namespace

UnixBusListener::UnixBusListener(const std::string& name) : name_(name) {
  struct sockaddr_un addr;
  const socklen_t len = unixAddress(name, addr);
  fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(errnoText("test CAN bus '" + name + "': socket"));
  if (::bind(fd_, reinterpret_cast<struct sockaddr*>(&addr), len) < 0 || ::listen(fd_, 1) < 0) {
    const std::string msg = errnoText("test CAN bus '" + name + "': listen");
    ::close(fd_);
    throw std::runtime_error(msg);
  }
}

UnixBusListener::~UnixBusListener() {
  if (fd_ >= 0) ::close(fd_);
}

std::unique_ptr<SocketPairCanPort> UnixBusListener::accept(int timeout_us) {
  if (waitReadable(fd_, timeout_us) <= 0) return nullptr;
  const int c = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (c < 0) return nullptr;
  return std::make_unique<SocketPairCanPort>(c, "unix:" + name_);
}

std::unique_ptr<SocketPairCanPort> connectUnixBus(const std::string& name, double timeout_s) {
  struct sockaddr_un addr;
  const socklen_t len = unixAddress(name, addr);
  const std::int64_t until = nowMonotonicNs() + static_cast<std::int64_t>(timeout_s * 1e9);
  for (;;) {
    const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error(errnoText("test CAN bus '" + name + "': socket"));
    if (::connect(fd, reinterpret_cast<struct sockaddr*>(&addr), len) == 0)
      return std::make_unique<SocketPairCanPort>(fd, "unix:" + name);
    const std::string msg = errnoText("test CAN bus '" + name + "': connect");
    ::close(fd);
    if (nowMonotonicNs() >= until) throw std::runtime_error(msg + " (nobody listening within " + std::to_string(timeout_s) + " s)");
    struct timespec ts {0, 20000000};
    nanosleep(&ts, nullptr);
  }
}

std::unique_ptr<CanPort> openCanPort(const std::string& spec, double timeout_s) {
  if (spec.rfind("unix:", 0) == 0) return connectUnixBus(spec.substr(5), timeout_s);
  return std::make_unique<SocketCanPort>(spec);
}

double steadySeconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string busForDomain(const std::string& spec, int domain) {
  return spec.rfind("unix:", 0) == 0 ? spec + "-" + std::to_string(domain) : spec;
}

SocketPairBus makeSocketPairBus() {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, fds) < 0)
    throw std::runtime_error(errnoText("test CAN bus: socketpair"));
  return SocketPairBus{SocketPairCanPort(fds[0], "test-bus:a"), SocketPairCanPort(fds[1], "test-bus:b")};
}

}  // namespace phri::drivers
