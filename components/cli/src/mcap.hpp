// MCAP files (https://mcap.dev/spec), written to the published specification: no Debian package
// carries an MCAP C++ library. Unchunked, no summary section (readers stream it from the start;
// the MCAP reference reader's stream reader does). Little-endian records: opcode, u64 length, content.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace phri::mcap {

class Writer {
 public:
  // Throws std::runtime_error("cannot write 'path'") when the file cannot be created.
  explicit Writer(const std::string& path, const std::string& profile = "ros2", const std::string& library = "phri");
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  std::uint16_t addSchema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns, const std::uint8_t* data,
             std::size_t size);
  // DataEnd, Footer and the closing magic; the destructor closes a file not closed yet.
  void close();
  std::uint64_t messages() const { return messages_; }

 private:
  void record(std::uint8_t op, const std::string& content);
  std::ofstream out_;
  std::string path_;
  std::uint16_t next_schema_ = 1, next_channel_ = 0;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t messages_ = 0;
  bool closed_ = false;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};
struct Channel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
};
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0, publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

// Everything an unchunked file holds, in order. Throws std::invalid_argument naming the file and the
// byte offset for a bad magic, a truncated record, a record that runs past its length, or chunks.
struct File {
  std::string profile, library;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Message> messages;
};
File read(const std::string& path);

}  // namespace phri::mcap
