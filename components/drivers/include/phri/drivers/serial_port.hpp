// A serial port for the drivers of serial devices (the URG-04LX, the BarrettHand): bytes in and out
// with a timeout, a closed or unplugged port reported as a result. The port is a file descriptor:
// a tty device (/dev/ttyACM0, set raw at a baud rate) or one end of a pseudo-terminal (the test
// line for the emulators: the emulator holds the master, the driver opens the slave by its path,
// as it opens a real device).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace phri::drivers {

enum class SerialResult { Ok, Timeout, Closed };
const char* toString(SerialResult r);

class SerialPort {
 public:
  // Opens a tty device raw (8N1, no flow control) at baud. Throws std::runtime_error naming the
  // path and the reason.
  SerialPort(const std::string& path, int baud);
  // Takes ownership of fd (a pty master or an already set-up tty).
  SerialPort(int fd, std::string name);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  SerialResult write(std::string_view bytes);
  // Up to cap bytes into buf (n of them) within timeout_us.
  SerialResult read(char* buf, std::size_t cap, std::size_t& n, int timeout_us);
  const std::string& name() const { return name_; }
  void close();
  bool open() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
  std::string name_;
};

// The device may appear later than its driver starts (an emulator starting, a USB device
// enumerating): waits for its path up to timeout_s, then opens it (throws naming the path and why).
std::unique_ptr<SerialPort> openSerialWhenPresent(const std::string& path, int baud, double timeout_s);

// A pseudo-terminal: the master's fd (raw) and the slave's path.
struct Pty {
  int master = -1;
  std::string slave_path;
};
Pty openPty();  // throws std::runtime_error

// Where an emulator links its pty's slave for a driver to open by name: pty:NAME in both
// processes' files. In $XDG_RUNTIME_DIR/phri-serial, else in the temp directory's phri-serial-<uid>.
std::string ptyLinkPath(const std::string& name);
// A serial spec as the process files give it: a device path stays; pty:NAME becomes the link of
// NAME-<domain> (parallel systems on one host keep their lines apart).
std::string serialDevicePath(const std::string& spec, int domain);

// The link to a pty's slave, made atomically (a stale link from a killed emulator is replaced)
// and removed when destroyed.
class PtyLink {
 public:
  PtyLink(const std::string& link_path, const std::string& slave_path);  // throws std::runtime_error
  ~PtyLink();
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace phri::drivers
