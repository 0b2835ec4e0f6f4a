// phri record: topics of the table to an MCAP file, each message as its CDR payload on the wire
// (encapsulation header included) with its ROS 2 message definition (ros2msg), so Foxglove,
// PlotJuggler and the ROS 2 bag tools open it. phri replay: an MCAP file back onto a domain, at the
// recorded pace or scaled. The ROS 2 standard types only for now (phri's own are refused by name).
#include "common_flags.hpp"
#include "exit_codes.hpp"
#include "list_option.hpp"
#include "mcap.hpp"
#include "ros2_schemas.hpp"

#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/core/topics.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace phri::record_cli {
namespace {
using Clock = std::chrono::steady_clock;

std::vector<std::string> rosTopics() {
  std::vector<std::string> out;
  for (const auto& t : dds::topicTable())
    if (rosTypes().count(std::string(t.type))) out.emplace_back(t.name);
  return out;
}

// One topic's reader that hands each sample on as its serialized payload.
struct AnyTap {
  virtual ~AnyTap() = default;
};
using Sink = std::function<void(const std::uint8_t*, std::size_t)>;

template <class PubSubT>
struct Tap : AnyTap {
  Tap(dds::Participant& p, const std::string& topic, Sink sink)
      : reader(p, topic, 0, [sink = std::move(sink)](const typename PubSubT::type& m) {
          const std::vector<std::uint8_t> cdr = cdrPayload<PubSubT>(m);
          if (!cdr.empty()) sink(cdr.data(), cdr.size());
        }) {}
  dds::Reader<PubSubT> reader;
};

// One topic's writer that publishes serialized payloads.
struct AnyPlayer {
  virtual ~AnyPlayer() = default;
  virtual bool play(const std::vector<std::uint8_t>& cdr) = 0;
  virtual int matched() const = 0;
};
template <class PubSubT>
struct Player : AnyPlayer {
  Player(dds::Participant& p, const std::string& topic) : writer(p, topic) {}
  bool play(const std::vector<std::uint8_t>& cdr) override {
    eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
    std::memcpy(payload.data, cdr.data(), cdr.size());
    payload.length = static_cast<std::uint32_t>(cdr.size());
    return type.deserialize(&payload, &msg) && writer.write(msg);
  }
  int matched() const override { return writer.counters().matched.load(); }
  PubSubT type;
  typename PubSubT::type msg;
  dds::Writer<PubSubT> writer;
};

template <class PubSubT>
struct Factories {
  static std::unique_ptr<AnyTap> tap(dds::Participant& p, const std::string& t, Sink s) {
    return std::make_unique<Tap<PubSubT>>(p, t, std::move(s));
  }
  static std::unique_ptr<AnyPlayer> player(dds::Participant& p, const std::string& t) {
    return std::make_unique<Player<PubSubT>>(p, t);
  }
};
struct TypeOps {
  std::function<std::unique_ptr<AnyTap>(dds::Participant&, const std::string&, Sink)> tap;
  std::function<std::unique_ptr<AnyPlayer>(dds::Participant&, const std::string&)> player;
};
template <class PubSubT>
TypeOps ops() {
  return {&Factories<PubSubT>::tap, &Factories<PubSubT>::player};
}
const std::map<std::string, TypeOps>& typeOps() {
  static const std::map<std::string, TypeOps> m = {
      {"sensor_msgs::msg::JointState", ops<sensor_msgs::msg::JointStatePubSubType>()},
      {"sensor_msgs::msg::LaserScan", ops<sensor_msgs::msg::LaserScanPubSubType>()},
      {"sensor_msgs::msg::Image", ops<sensor_msgs::msg::ImagePubSubType>()},
      {"sensor_msgs::msg::CameraInfo", ops<sensor_msgs::msg::CameraInfoPubSubType>()},
      {"geometry_msgs::msg::Twist", ops<geometry_msgs::msg::TwistPubSubType>()},
      {"geometry_msgs::msg::TwistStamped", ops<geometry_msgs::msg::TwistStampedPubSubType>()},
      {"geometry_msgs::msg::WrenchStamped", ops<geometry_msgs::msg::WrenchStampedPubSubType>()},
      {"geometry_msgs::msg::PoseStamped", ops<geometry_msgs::msg::PoseStampedPubSubType>()},
  };
  return m;
}

const dds::TopicSpec& recordableSpec(const std::string& topic) {
  const auto& spec = dds::topicSpec(topic);  // throws "unknown topic 'x'"
  if (!typeOps().count(std::string(spec.type))) {
    std::string ok;
    for (const auto& t : rosTopics()) ok += (ok.empty() ? "" : ", ") + t;
    throw std::invalid_argument("topic '" + topic + "' has phri's own type " + std::string(spec.type) +
                                "; recorded for now are the topics of ROS 2 standard types: " + ok);
  }
  return spec;
}

struct RecordArgs {
  cli::DdsFlags dds;
  std::string out;
  std::vector<std::string> topics;
  double duration_s = 0;
};

int record(const RecordArgs& a) {
  const std::vector<std::string> topics = a.topics.empty() ? rosTopics() : a.topics;
  for (const auto& t : topics) recordableSpec(t);
  mcap::Writer file(a.out);
  std::mutex mutex;
  std::map<std::string, std::uint16_t> channel;
  for (const auto& t : topics) {
    const auto& spec = dds::topicSpec(t);
    const RosType& rt = rosTypes().at(std::string(spec.type));
    const auto schema = file.addSchema(rt.schema_name, "ros2msg", rt.definition);
    channel[t] = file.addChannel(schema, "/" + t, "cdr");
  }
  auto logger = makeLogger("record", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-record"), logger);
  std::vector<std::unique_ptr<AnyTap>> taps;
  for (const auto& t : topics) {
    const auto id = channel.at(t);
    taps.push_back(typeOps().at(std::string(dds::topicSpec(t).type)).tap(participant, t, [&, id](const std::uint8_t* d, std::size_t n) {
      const auto now = static_cast<std::uint64_t>(wallNs());
      std::lock_guard<std::mutex> lock(mutex);
      file.write(id, now, now, d, n);
    }));
  }
  std::printf("[record] %zu topic(s) on domain %d to %s\n", topics.size(), participant.domainId(), a.out.c_str());
  std::fflush(stdout);
  installStopHandlers();
  const auto start = Clock::now();
  while (!stopRequested() && (a.duration_s <= 0 || Clock::now() - start < std::chrono::duration<double>(a.duration_s)))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  taps.clear();  // no callback after this
  std::lock_guard<std::mutex> lock(mutex);
  file.close();
  std::printf("[record] %llu message(s)\n", static_cast<unsigned long long>(file.messages()));
  return 0;
}

struct ReplayArgs {
  cli::DdsFlags dds;
  std::string in;
  double rate = 1.0;
  double wait_s = 5.0;
};

int replay(const ReplayArgs& a) {
  const mcap::File f = mcap::read(a.in);
  auto logger = makeLogger("replay", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-replay"), logger);
  std::map<std::uint16_t, std::unique_ptr<AnyPlayer>> players;
  for (const auto& [id, ch] : f.channels) {
    if (ch.message_encoding != "cdr")
      throw std::invalid_argument("phri replay: " + a.in + ": channel '" + ch.topic + "': expected message encoding cdr, got " +
                                  ch.message_encoding);
    const std::string topic = !ch.topic.empty() && ch.topic[0] == '/' ? ch.topic.substr(1) : ch.topic;
    const auto& spec = recordableSpec(topic);
    const auto& schema = f.schemas.count(ch.schema_id) ? f.schemas.at(ch.schema_id).name : "";
    if (schema != rosTypes().at(std::string(spec.type)).schema_name)
      throw std::invalid_argument("phri replay: " + a.in + ": channel '" + ch.topic + "': expected schema " +
                                  rosTypes().at(std::string(spec.type)).schema_name + ", got '" + schema + "'");
    players[id] = typeOps().at(std::string(spec.type)).player(participant, topic);
  }
  // Readers first: a replay into nothing is lost (best-effort streams).
  installStopHandlers();
  const auto wait_until = Clock::now() + std::chrono::duration<double>(a.wait_s);
  while (!stopRequested() && Clock::now() < wait_until) {
    bool all = true;
    for (const auto& [id, p] : players) all = all && p->matched() > 0;
    if (all) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("[replay] %zu message(s) on %zu channel(s) to domain %d at %.2fx\n", f.messages.size(), players.size(),
              participant.domainId(), a.rate);
  std::fflush(stdout);
  if (f.messages.empty()) return 0;
  const std::uint64_t t0 = f.messages.front().log_time_ns;
  const auto start = Clock::now();
  std::uint64_t sent = 0, failed = 0;
  for (const auto& m : f.messages) {
    if (stopRequested()) break;
    const double at_s = static_cast<double>(m.log_time_ns - std::min(m.log_time_ns, t0)) * 1e-9 / a.rate;
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at_s)));
    if (players.at(m.channel_id)->play(m.data)) ++sent; else ++failed;
  }
  std::printf("[replay] %llu sent, %llu not decodable\n", static_cast<unsigned long long>(sent),
              static_cast<unsigned long long>(failed));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last samples leave
  return failed == 0 ? 0 : 1;
}
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static RecordArgs ra;
  auto* r = app.add_subcommand("record", "record topics to an MCAP file (CDR payloads, ROS 2 message definitions)");
  ra.dds.add(r);
  r->add_option("--out", ra.out, "MCAP file to write")->required();
  r->add_option("--topics", ra.topics, "topics (default: every topic of a ROS 2 standard type)")->delimiter(',');
  r->add_option("--duration", ra.duration_s, "seconds to record (0: until Ctrl-C)")->check(CLI::NonNegativeNumber);
  r->callback([&rc] { rc = cli::guarded("phri record", [] { return record(ra); }); });

  static ReplayArgs pa;
  auto* p = app.add_subcommand("replay", "publish an MCAP file's messages onto a domain at their recorded pace");
  pa.dds.add(p);
  p->add_option("file", pa.in, "MCAP file")->required()->check(CLI::ExistingFile);
  p->add_option("--rate", pa.rate, "speed factor (2: twice as fast)")->check(CLI::PositiveNumber);
  p->add_option("--wait-for-readers", pa.wait_s, "seconds to wait for a reader of every topic first")
      ->check(CLI::NonNegativeNumber);
  p->callback([&rc] { rc = cli::guarded("phri replay", [] { return replay(pa); }); });
}

}  // namespace phri::record_cli
