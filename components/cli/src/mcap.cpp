#include "mcap.hpp"

#include <cstring>
#include <iterator>
#include <stdexcept>

namespace phri::mcap {
namespace {
const char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum Op : std::uint8_t { kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06, kDataEnd = 0x0F };

template <class T>
void put(std::string& s, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) s.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xff));
}
void putString(std::string& s, const std::string& v) {
  put<std::uint32_t>(s, static_cast<std::uint32_t>(v.size()));
  s += v;
}

// A bounded cursor over one record's content.
struct Cursor {
  const std::uint8_t* p;
  std::size_t left;
  const std::string& file;
  std::size_t offset;  // of the record, for errors
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(file + ": byte " + std::to_string(offset) + ": " + what);
  }
  template <class T>
  T get() {
    if (left < sizeof(T)) fail("record shorter than its fields");
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
    p += sizeof(T), left -= sizeof(T);
    return static_cast<T>(v);
  }
  std::string bytes(std::size_t n) {
    if (left < n) fail("record shorter than its fields");
    std::string s(reinterpret_cast<const char*>(p), n);
    p += n, left -= n;
    return s;
  }
  std::string string() { return bytes(get<std::uint32_t>()); }
};
}  // namespace

Writer::Writer(const std::string& path, const std::string& profile, const std::string& library)
    : out_(path, std::ios::binary | std::ios::trunc), path_(path) {
  if (!out_) throw std::runtime_error("cannot write '" + path + "'");
  out_.write(kMagic, sizeof kMagic);
  std::string h;
  putString(h, profile);
  putString(h, library);
  record(kHeader, h);
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {
  }
}

void Writer::record(std::uint8_t op, const std::string& content) {
  std::string r;
  r.push_back(static_cast<char>(op));
  put<std::uint64_t>(r, content.size());
  out_.write(r.data(), static_cast<std::streamsize>(r.size()));
  out_.write(content.data(), static_cast<std::streamsize>(content.size()));
}

std::uint16_t Writer::addSchema(const std::string& name, const std::string& encoding, const std::string& data) {
  const std::uint16_t id = next_schema_++;
  std::string s;
  put<std::uint16_t>(s, id);
  putString(s, name);
  putString(s, encoding);
  putString(s, data);  // u32 length + bytes, as a string
  record(kSchema, s);
  return id;
}

std::uint16_t Writer::addChannel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  const std::uint16_t id = next_channel_++;
  std::string c;
  put<std::uint16_t>(c, id);
  put<std::uint16_t>(c, schema_id);
  putString(c, topic);
  putString(c, message_encoding);
  std::string map;
  for (const auto& [k, v] : metadata) putString(map, k), putString(map, v);
  putString(c, map);  // a map: its byte length, then the pairs
  record(kChannel, c);
  return id;
}

void Writer::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                   const std::uint8_t* data, std::size_t size) {
  std::string m;
  put<std::uint16_t>(m, channel_id);
  put<std::uint32_t>(m, sequence_[channel_id]++);
  put<std::uint64_t>(m, log_time_ns);
  put<std::uint64_t>(m, publish_time_ns);
  m.append(reinterpret_cast<const char*>(data), size);
  record(kMessage, m);
  ++messages_;
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  std::string d;
  put<std::uint32_t>(d, 0);  // data section CRC: 0, not computed
  record(kDataEnd, d);
  std::string f;
  put<std::uint64_t>(f, 0);  // no summary section
  put<std::uint64_t>(f, 0);
  put<std::uint32_t>(f, 0);
  record(kFooter, f);
  out_.write(kMagic, sizeof kMagic);
  out_.close();
  if (!out_) throw std::runtime_error("cannot write '" + path_ + "'");
}

File read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 2 * sizeof kMagic || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0)
    throw std::invalid_argument(path + ": byte 0: not an MCAP file (bad magic)");
  File f;
  std::size_t at = sizeof kMagic;
  bool footer = false;
  while (!footer) {
    if (b.size() - at < 9) throw std::invalid_argument(path + ": byte " + std::to_string(at) + ": truncated record");
    const std::uint8_t op = b[at];
    std::uint64_t len = 0;
    for (int i = 0; i < 8; ++i) len |= static_cast<std::uint64_t>(b[at + 1 + i]) << (8 * i);
    if (len > b.size() - at - 9)
      throw std::invalid_argument(path + ": byte " + std::to_string(at) + ": record of " + std::to_string(len) +
                               " bytes runs past the end of the file");
    Cursor c{b.data() + at + 9, static_cast<std::size_t>(len), path, at};
    switch (op) {
      case kHeader: f.profile = c.string(), f.library = c.string(); break;
      case kSchema: {
        Schema s;
        s.id = c.get<std::uint16_t>(), s.name = c.string(), s.encoding = c.string(), s.data = c.string();
        f.schemas[s.id] = s;
        break;
      }
      case kChannel: {
        Channel ch;
        ch.id = c.get<std::uint16_t>(), ch.schema_id = c.get<std::uint16_t>(), ch.topic = c.string();
        ch.message_encoding = c.string();
        c.string();  // metadata
        f.channels[ch.id] = ch;
        break;
      }
      case kMessage: {
        Message m;
        m.channel_id = c.get<std::uint16_t>(), m.sequence = c.get<std::uint32_t>();
        m.log_time_ns = c.get<std::uint64_t>(), m.publish_time_ns = c.get<std::uint64_t>();
        if (!f.channels.count(m.channel_id))
          c.fail("message on channel " + std::to_string(m.channel_id) + " before its channel record");
        m.data.assign(c.p, c.p + c.left);
        f.messages.push_back(std::move(m));
        break;
      }
      case kChunk: c.fail("chunked MCAP files are not read here (phri writes unchunked ones)");
      case kFooter: footer = true; break;
      default: break;  // DataEnd, indexes, statistics, metadata, attachments: not needed to replay
    }
    at += 9 + len;
  }
  return f;
}

}  // namespace phri::mcap
