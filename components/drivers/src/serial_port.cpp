#include "phri/drivers/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <stdexcept>
#include <thread>

namespace phri::drivers {

const char* toString(SerialResult r) {
  switch (r) {
    case SerialResult::Ok: return "ok";
    case SerialResult::Timeout: return "timeout";
    case SerialResult::Closed: return "closed";
  }
  return "?";
}

namespace {
speed_t speedOf(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 500000: return B500000;
    case 750000: return B500000;  // not a termios constant; the URG over USB ignores the rate
    default: return 0;
  }
}
void makeRaw(int fd) {
  struct termios t {};
  if (tcgetattr(fd, &t) == 0) {
    cfmakeraw(&t);
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    tcsetattr(fd, TCSANOW, &t);
  }
}
}  // namespace

SerialPort::SerialPort(const std::string& path, int baud) : name_(path) {
  const speed_t sp = speedOf(baud);
  if (sp == 0) throw std::runtime_error("serial port " + path + ": baud " + std::to_string(baud) + " not supported");
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("serial port " + path + ": " + std::strerror(errno));
  struct termios t {};
  if (tcgetattr(fd_, &t) != 0) {
    const std::string e = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("serial port " + path + ": not a terminal: " + e);
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, sp);
  cfsetospeed(&t, sp);
  tcsetattr(fd_, TCSANOW, &t);
  tcflush(fd_, TCIOFLUSH);
}

SerialPort::SerialPort(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

SerialPort::~SerialPort() { close(); }

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

SerialResult SerialPort::write(std::string_view bytes) {
  if (fd_ < 0) return SerialResult::Closed;
  std::size_t done = 0;
  int waits = 0;  // EAGAIN waits since the last byte went out
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      waits = 0;
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) {
      // Wait for room, at most 100 ms. A line whose reader left answers poll() at once with a
      // hang-up, not room: retrying on any answer spun for ever (an emulator stuck in one tick).
      struct pollfd p {fd_, POLLOUT, 0};
      int r;
      do r = ::poll(&p, 1, 100);
      while (r < 0 && errno == EINTR);
      if (r == 0) return SerialResult::Timeout;
      if (r < 0 || (p.revents & (POLLERR | POLLNVAL))) return SerialResult::Closed;
      if (!(p.revents & POLLOUT)) return (p.revents & POLLHUP) ? SerialResult::Closed : SerialResult::Timeout;
      if (++waits > 10) return SerialResult::Timeout;  // room reported but none taken: give up, never spin
      continue;
    }
    return SerialResult::Closed;
  }
  return SerialResult::Ok;
}

SerialResult SerialPort::read(char* buf, std::size_t cap, std::size_t& n, int timeout_us) {
  n = 0;
  if (fd_ < 0) return SerialResult::Closed;
  struct pollfd p {fd_, POLLIN, 0};
  int r;
  do r = ::poll(&p, 1, timeout_us <= 0 ? 0 : (timeout_us + 999) / 1000);
  while (r < 0 && errno == EINTR);
  if (r == 0) return SerialResult::Timeout;
  if (r < 0 || (p.revents & (POLLERR | POLLNVAL))) return SerialResult::Closed;
  if (!(p.revents & POLLIN) && (p.revents & POLLHUP)) return SerialResult::Closed;  // the other end is gone
  const ssize_t got = ::read(fd_, buf, cap);
  if (got > 0) {
    n = static_cast<std::size_t>(got);
    return SerialResult::Ok;
  }
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return SerialResult::Timeout;
  return SerialResult::Closed;  // 0 bytes after readiness, or EIO: a pty whose master closed, a device unplugged
}

Pty openPty() {
  Pty p;
  p.master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (p.master < 0 || ::grantpt(p.master) != 0 || ::unlockpt(p.master) != 0)
    throw std::runtime_error(std::string("pseudo-terminal: ") + std::strerror(errno));
  char name[128];
  if (::ptsname_r(p.master, name, sizeof name) != 0) throw std::runtime_error(std::string("ptsname: ") + std::strerror(errno));
  p.slave_path = name;
  makeRaw(p.master);
  return p;
}

std::string ptyLinkPath(const std::string& name) {
  namespace fs = std::filesystem;
  const char* run = std::getenv("XDG_RUNTIME_DIR");
  const fs::path dir = run && *run ? fs::path(run) / "phri-serial" : fs::temp_directory_path() / ("phri-serial-" + std::to_string(::getuid()));
  return (dir / name).string();
}

std::string serialDevicePath(const std::string& spec, int domain) {
  return spec.rfind("pty:", 0) == 0 ? ptyLinkPath(spec.substr(4) + "-" + std::to_string(domain)) : spec;
}

PtyLink::PtyLink(const std::string& link_path, const std::string& slave_path) : path_(link_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(path_).parent_path(), ec);
  if (ec) throw std::runtime_error("pty link " + path_ + ": " + ec.message());
  const std::string tmp = path_ + ".new." + std::to_string(::getpid());
  fs::remove(tmp, ec);
  if (::symlink(slave_path.c_str(), tmp.c_str()) != 0 || ::rename(tmp.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("pty link " + path_ + ": " + std::strerror(errno));
}

PtyLink::~PtyLink() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

std::unique_ptr<SerialPort> openSerialWhenPresent(const std::string& path, int baud, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::error_code ec;
  while (!std::filesystem::exists(path, ec) && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return std::make_unique<SerialPort>(path, baud);
}

}  // namespace phri::drivers
