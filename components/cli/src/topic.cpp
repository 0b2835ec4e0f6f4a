#include "exit_codes.hpp"
#include "list_option.hpp"
#include "topic.hpp"

#include "common_flags.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/core/rate_loop.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/forcePubSubTypes.h>
#include <phri_msgs/gripperPubSubTypes.h>
#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>
#include <phri_msgs/supervisorPubSubTypes.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cmath>
#include <limits>
#include <type_traits>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace phri::topic_cli {
namespace {
using Clock = std::chrono::steady_clock;

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

void emit(const nlohmann::json& j) {
  std::printf("%s\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  std::fflush(stdout);
}

// A reader of any table topic, seen through its counters only.
struct AnyReader {
  virtual ~AnyReader() = default;
  virtual const dds::EventCounters& counters() const = 0;
  std::atomic<std::uint64_t> non_finite{0};  // samples carrying a NaN or Inf (command topics)
};

// Counts samples with a non-finite number in the fields that reach actuators.
template <class Msg>
bool hasNonFinite(const Msg& m) {
  if constexpr (std::is_same_v<Msg, phri::msg::JointVelocityCommand>) {
    for (double v : m.velocity_rad_s())
      if (!std::isfinite(v)) return true;
  } else if constexpr (std::is_same_v<Msg, geometry_msgs::msg::Twist>) {
    for (double v : {m.linear().x(), m.linear().y(), m.linear().z(), m.angular().x(), m.angular().y(), m.angular().z()})
      if (!std::isfinite(v)) return true;
  } else if constexpr (std::is_same_v<Msg, geometry_msgs::msg::TwistStamped>) {
    const auto& t = m.twist();
    for (double v : {t.linear().x(), t.linear().y(), t.linear().z(), t.angular().x(), t.angular().y(), t.angular().z()})
      if (!std::isfinite(v)) return true;
  } else if constexpr (std::is_same_v<Msg, geometry_msgs::msg::WrenchStamped>) {
    const auto& w = m.wrench();
    for (double v : {w.force().x(), w.force().y(), w.force().z(), w.torque().x(), w.torque().y(), w.torque().z()})
      if (!std::isfinite(v)) return true;
  }
  return false;
}

template <class PubSubT>
struct TypedReader : AnyReader {
  TypedReader(dds::Participant& p, const std::string& topic, double rate)
      : reader(p, topic, rate, [this](const typename PubSubT::type& m) {
          if (hasNonFinite(m)) non_finite.fetch_add(1);
        }) {}
  const dds::EventCounters& counters() const override { return reader.counters(); }
  dds::Reader<PubSubT> reader;
};

using ReaderFactory = std::function<std::unique_ptr<AnyReader>(dds::Participant&, const std::string&, double)>;

template <class PubSubT>
std::pair<std::string, ReaderFactory> entry(const char* type) {
  return {type, [](dds::Participant& p, const std::string& t, double r) {
            return std::unique_ptr<AnyReader>(new TypedReader<PubSubT>(p, t, r));
          }};
}

const std::map<std::string, ReaderFactory>& readerFactories() {
  static const std::map<std::string, ReaderFactory> m = {
      entry<sensor_msgs::msg::JointStatePubSubType>("sensor_msgs::msg::JointState"),
      entry<sensor_msgs::msg::LaserScanPubSubType>("sensor_msgs::msg::LaserScan"),
      entry<sensor_msgs::msg::ImagePubSubType>("sensor_msgs::msg::Image"),
      entry<sensor_msgs::msg::CameraInfoPubSubType>("sensor_msgs::msg::CameraInfo"),
      entry<geometry_msgs::msg::TwistPubSubType>("geometry_msgs::msg::Twist"),
      entry<geometry_msgs::msg::TwistStampedPubSubType>("geometry_msgs::msg::TwistStamped"),
      entry<geometry_msgs::msg::WrenchStampedPubSubType>("geometry_msgs::msg::WrenchStamped"),
      entry<geometry_msgs::msg::PoseStampedPubSubType>("geometry_msgs::msg::PoseStamped"),
      entry<phri::msg::ComponentHealthPubSubType>("phri::msg::ComponentHealth"),
      entry<phri::msg::JointVelocityCommandPubSubType>("phri::msg::JointVelocityCommand"),
      entry<phri::msg::HandTwistCommandPubSubType>("phri::msg::HandTwistCommand"),
      entry<phri::msg::ArmModeRequestPubSubType>("phri::msg::ArmModeRequest"),
      entry<phri::msg::ArmStatusPubSubType>("phri::msg::ArmStatus"),
      entry<phri::msg::TargetCommandPubSubType>("phri::msg::TargetCommand"),
      entry<phri::msg::GripperCommandPubSubType>("phri::msg::GripperCommand"),
      entry<phri::msg::GripperStatePubSubType>("phri::msg::GripperState"),
      entry<phri::msg::HandObjectPubSubType>("phri::msg::HandObject"),
      entry<phri::msg::ObstacleArrayPubSubType>("phri::msg::ObstacleArray"),
      entry<phri::msg::TrackedObjectPubSubType>("phri::msg::TrackedObject"),
      entry<phri::msg::NeckJointsPubSubType>("phri::msg::NeckJoints"),
      entry<phri::msg::PerceptionStatusPubSubType>("phri::msg::PerceptionStatus"),
      entry<phri::msg::ForceSensingStatusPubSubType>("phri::msg::ForceSensingStatus"),
      entry<phri::msg::ZeroBiasRequestPubSubType>("phri::msg::ZeroBiasRequest"),
      entry<phri::msg::VesStatePubSubType>("phri::msg::VesState"),
      entry<phri::msg::SpeechRequestPubSubType>("phri::msg::SpeechRequest"),
      entry<phri::msg::TaskRequestPubSubType>("phri::msg::TaskRequest"),
      entry<phri::msg::TaskStatusPubSubType>("phri::msg::TaskStatus"),
      entry<phri::msg::GroundTruthPubSubType>("phri::msg::GroundTruth"),
      entry<phri::msg::SimFaultPubSubType>("phri::msg::SimFault"),
  };
  return m;
}

struct PubArgs {
  cli::DdsFlags dds;
  std::string topic;
  double rate_hz = 100;
  int joints = 7;
  long count = 0;
  int corrupt_every = 0;
  std::vector<double> twist{0, 0, 0, 0, 0, 0};   // hand_twist: mm/s, rad/s
  std::vector<double> wrench{0, 0, 5, 0, 0, 0};  // force/raw: N, N.m (sensor frame)
  int mask = 0x07;
  double timeout_s = 0.5;
  std::string mode = "hand_velocity";
  int points = 10;
  std::vector<double> target{400, -500, 0};  // phri/arm/target: mm, arm base frame
  bool no_velocity = false;                    // joint_states: positions only
  std::string gripper = "close";               // phri/gripper/command: stop, open, close, spread
  double spread_rad = 0;                       // phri/gripper/command with spread
  double wait_readers_s = 0;                   // cmd_vel: wait this long for a reader before the first sample
};

struct WatchArgs {
  cli::DdsFlags dds;
  std::string topic;
  double rate_hz = 0;
  double duration_s = 0;
};

std::string periods(double p, double rate) {
  if (p <= 0 || rate <= 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g periods (%g ms)", p, 1000.0 * p / rate);
  return buf;
}

// The table of docs/topics.md, generated from the code's table (a test keeps them in step).
int markdown() {
  std::printf("| topic | type | publishers | subscribers | rate | reliability | durability | history | deadline | liveliness | why |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& t : dds::topicTable()) {
    const std::string rate = t.rate_hz > 0 ? std::to_string(static_cast<int>(t.rate_hz)) + " Hz" : "event";
    const std::string history = t.history_depth > 0 ? "keep last " + std::to_string(t.history_depth) : "keep all";
    const std::string lease = t.lease_periods > 0 ? "automatic, lease " + periods(t.lease_periods, t.rate_hz) : "-";
    std::printf("| `%s` | `%s` | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", std::string(t.name).c_str(),
                std::string(t.type).c_str(), std::string(t.publishers).c_str(), std::string(t.subscribers).c_str(),
                rate.c_str(), dds::toString(t.reliability), dds::toString(t.durability), history.c_str(),
                periods(t.deadline_periods, t.rate_hz).c_str(), lease.c_str(), std::string(t.why).c_str());
  }
  return 0;
}

int list() {
  for (const auto& t : dds::topicTable())
    std::printf("%-34s %-36s %6.0f Hz  %s\n", std::string(t.name).c_str(), std::string(t.type).c_str(),
                t.rate_hz, dds::toString(t.reliability));
  return 0;
}

// Publishes a synthetic joint state (slow sinusoids), the stand-in a hardware driver would be.
int pubJointStates(const PubArgs& a) {
  auto logger = makeLogger("topic-pub", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-topic-pub"), logger);
  dds::Writer<sensor_msgs::msg::JointStatePubSubType> writer(participant, a.topic, a.rate_hz);
  sensor_msgs::msg::JointState msg;
  msg.name().resize(static_cast<std::size_t>(a.joints));
  for (int i = 0; i < a.joints; ++i) msg.name()[static_cast<std::size_t>(i)] = "joint" + std::to_string(i + 1);
  msg.position().assign(static_cast<std::size_t>(a.joints), 0.0);
  msg.velocity().assign(a.no_velocity ? 0 : static_cast<std::size_t>(a.joints), 0.0);
  installStopHandlers();
  FixedRateLoop loop(a.rate_hz);
  emit({{"event", "started"}, {"topic", a.topic}, {"pid", ::getpid()}, {"t_ns", steadyNs()}});
  for (long n = 0; !stopRequested() && (a.count == 0 || n < a.count); ++n) {
    const double t = static_cast<double>(n) / a.rate_hz;
    for (int i = 0; i < a.joints; ++i) {
      msg.position()[static_cast<std::size_t>(i)] = 0.1 * std::sin(0.5 * t + i);
      if (!a.no_velocity) msg.velocity()[static_cast<std::size_t>(i)] = 0.05 * std::cos(0.5 * t + i);
    }
    // Adversarial samples for robustness tests: NaN, Inf, absurd, wrong length, in turn.
    const bool corrupt = a.corrupt_every > 0 && n % a.corrupt_every == a.corrupt_every - 1;
    if (corrupt) {
      switch ((n / a.corrupt_every) % 4) {
        case 0: msg.position()[1] = std::numeric_limits<double>::quiet_NaN(); break;
        case 1: msg.position()[2] = std::numeric_limits<double>::infinity(); break;
        case 2: msg.position()[0] = 1e9; break;
        case 3: msg.position().pop_back(); break;
      }
    }
    setTime(msg.header().stamp(), t);
    writer.write(msg);
    if (corrupt) msg.position().resize(static_cast<std::size_t>(a.joints));
    loop.waitNext();
  }
  emit({{"event", "stopped"}, {"samples", writer.counters().samples.load()}, {"overruns", loop.overruns()}});
  return 0;
}

// A raw wrench at a fixed rate, the stand-in for a force sensor driver; --corrupt-every makes every
// Nth sample NaN, Inf or saturated (1e4 N), in turn.
int pubWrench(const PubArgs& a) {
  const std::vector<double>& v = a.wrench;  // 6 finite values (CLI11)
  auto logger = makeLogger("topic-pub", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-topic-pub"), logger);
  dds::Writer<geometry_msgs::msg::WrenchStampedPubSubType> writer(participant, a.topic, a.rate_hz);
  geometry_msgs::msg::WrenchStamped m;
  installStopHandlers();
  FixedRateLoop loop(a.rate_hz);
  emit({{"event", "started"}, {"topic", a.topic}, {"pid", ::getpid()}, {"t_ns", steadyNs()}});
  for (long n = 0; !stopRequested() && (a.count == 0 || n < a.count); ++n) {
    std::vector<double> w = v;
    if (a.corrupt_every > 0 && n % a.corrupt_every == a.corrupt_every - 1) {
      switch ((n / a.corrupt_every) % 3) {
        case 0: w[0] = std::numeric_limits<double>::quiet_NaN(); break;
        case 1: w[4] = std::numeric_limits<double>::infinity(); break;
        case 2: w[2] = 1e4; break;
      }
    }
    m.wrench().force().x(w[0]), m.wrench().force().y(w[1]), m.wrench().force().z(w[2]);
    m.wrench().torque().x(w[3]), m.wrench().torque().y(w[4]), m.wrench().torque().z(w[5]);
    setTime(m.header().stamp(), static_cast<double>(n) / a.rate_hz);
    writer.write(m);
    loop.waitNext();
  }
  return 0;
}

// Gripper commands (reliable, event-like): after a reader matched, `count` of them (default one),
// each acknowledged; sequence numbers from 1.
int pubGripper(const PubArgs& a) {
  static const std::map<std::string, phri::msg::GripperAction> actions{
      {"stop", phri::msg::GRIPPER_STOP}, {"open", phri::msg::GRIPPER_OPEN}, {"close", phri::msg::GRIPPER_CLOSE}, {"spread", phri::msg::GRIPPER_SPREAD}};
  const auto it = actions.find(a.gripper);
  if (it == actions.end()) throw std::invalid_argument("--gripper: expected stop, open, close or spread, got '" + a.gripper + "'");
  auto logger = makeLogger("topic-pub", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-topic-pub"), logger);
  dds::Writer<phri::msg::GripperCommandPubSubType> writer(participant, a.topic);
  installStopHandlers();
  emit({{"event", "started"}, {"topic", a.topic}, {"pid", ::getpid()}, {"t_ns", steadyNs()}});
  const int readers = writer.waitForReaders(1, 0.2, 10.0);
  phri::msg::GripperCommand m;
  m.action(it->second);
  m.spread_rad(a.spread_rad);
  FixedRateLoop loop(a.rate_hz);
  const long count = a.count == 0 ? 1 : a.count;
  for (long n = 0; !stopRequested() && n < count; ++n) {
    m.sequence_number(static_cast<std::uint32_t>(n + 1));
    setTimeNow(m.header().stamp());
    writer.write(m);
    if (n + 1 < count) loop.waitNext();
  }
  const bool acked = writer.waitForAcknowledgments(5.0);
  emit({{"event", "stopped"}, {"readers_matched", readers}, {"samples", count}, {"acknowledged", acked}});
  return readers > 0 && acked ? 0 : 1;
}

// A platform velocity command at a fixed rate (ROS units: m/s, rad/s), as a base controller or a
// ROS 2 teleop would send it; the last line says how many readers it ever matched.
int pubCmdVel(const PubArgs& a) {
  const std::vector<double>& v = a.twist;
  auto logger = makeLogger("topic-pub", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-topic-pub"), logger);
  dds::Writer<geometry_msgs::msg::TwistPubSubType> writer(participant, a.topic, a.rate_hz);
  geometry_msgs::msg::Twist m;
  m.linear().x(v[0]), m.linear().y(v[1]), m.linear().z(v[2]);
  m.angular().x(v[3]), m.angular().y(v[4]), m.angular().z(v[5]);
  installStopHandlers();
  // A short burst sent before discovery matched is lost (volatile): a caller that needs it all waits.
  if (a.wait_readers_s > 0) writer.waitForReaders(1, 0.2, a.wait_readers_s);
  FixedRateLoop loop(a.rate_hz);
  emit({{"event", "started"}, {"topic", a.topic}, {"pid", ::getpid()}, {"t_ns", steadyNs()}});
  int matched = 0;
  for (long n = 0; !stopRequested() && (a.count == 0 || n < a.count); ++n) {
    writer.write(m);
    matched = std::max(matched, writer.counters().matched.load());
    loop.waitNext();
  }
  emit({{"event", "stopped"}, {"samples", writer.counters().samples.load()}, {"readers_matched", matched}});
  return 0;
}

// A hand twist command at a fixed rate (or a mode request, transient-local, sent once and kept).
int pubArm(const PubArgs& a) {
  auto logger = makeLogger("topic-pub", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-topic-pub"), logger);
  installStopHandlers();
  emit({{"event", "started"}, {"topic", a.topic}, {"pid", ::getpid()}, {"t_ns", steadyNs()}});
  if (a.topic == "phri/arm/mode") {
    static const std::map<std::string, phri::msg::ArmMode> modes = {
        {"hold", phri::msg::ARM_HOLD}, {"hand_velocity", phri::msg::ARM_HAND_VELOCITY},
        {"target_tracking", phri::msg::ARM_TARGET_TRACKING}, {"joint_move", phri::msg::ARM_JOINT_MOVE}};
    auto it = modes.find(a.mode);
    if (it == modes.end()) throw std::invalid_argument("--mode: expected hold, hand_velocity, target_tracking or joint_move, got '" + a.mode + "'");
    dds::Writer<phri::msg::ArmModeRequestPubSubType> writer(participant, a.topic);
    phri::msg::ArmModeRequest m;
    m.mode(it->second);
    writer.write(m);
    while (!stopRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));  // transient-local: stay to serve late joiners
    return 0;
  }
  if (a.topic == "phri/perception/arm_obstacles") {
    // A cloud of points around the forearm's usual place (arm base frame, mm), 30 mm radius each.
    dds::Writer<phri::msg::ObstacleArrayPubSubType> writer(participant, a.topic, a.rate_hz);
    phri::msg::ObstacleArray m;
    m.points().resize(static_cast<std::size_t>(a.points));
    for (int j = 0; j < a.points; ++j) {
      auto& p = m.points()[static_cast<std::size_t>(j)];
      p.id(static_cast<uint32_t>(j));
      p.position_mm().x(300 + 5.0 * j);
      p.position_mm().y(-700);
      p.position_mm().z(100);
      p.effective_radius_mm(30);
    }
    FixedRateLoop loop(a.rate_hz);
    for (long n = 0; !stopRequested() && (a.count == 0 || n < a.count); ++n) {
      writer.write(m);
      loop.waitNext();
    }
    return 0;
  }
  if (a.topic == "phri/arm/target") {
    // A fixed target; --corrupt-every: every Nth sample in turn a NaN x, an infinite z, timeout_s 0,
    // a target 1e9 mm away.
    dds::Writer<phri::msg::TargetCommandPubSubType> writer(participant, a.topic, a.rate_hz);
    phri::msg::TargetCommand m;
    FixedRateLoop loop(a.rate_hz);
    for (long n = 0; !stopRequested() && (a.count == 0 || n < a.count); ++n) {
      m.target_mm().x(a.target[0]), m.target_mm().y(a.target[1]), m.target_mm().z(a.target[2]);
      m.timeout_s(a.timeout_s);
      if (a.corrupt_every > 0 && n % a.corrupt_every == a.corrupt_every - 1) {
        switch ((n / a.corrupt_every) % 4) {
          case 0: m.target_mm().x(std::numeric_limits<double>::quiet_NaN()); break;
          case 1: m.target_mm().z(std::numeric_limits<double>::infinity()); break;
          case 2: m.timeout_s(0); break;
          default: m.target_mm().x(1e9); break;
        }
      }
      setTime(m.header().stamp(), static_cast<double>(n) / a.rate_hz);
      writer.write(m);
      loop.waitNext();
    }
    return 0;
  }
  const std::vector<double>& v = a.twist;  // 6 finite values (CLI11)
  dds::Writer<phri::msg::HandTwistCommandPubSubType> writer(participant, a.topic, a.rate_hz);
  phri::msg::HandTwistCommand m;
  m.twist().linear().x(v[0]); m.twist().linear().y(v[1]); m.twist().linear().z(v[2]);
  m.twist().angular().x(v[3]); m.twist().angular().y(v[4]); m.twist().angular().z(v[5]);
  m.axis_mask(static_cast<uint8_t>(a.mask));
  m.timeout_s(a.timeout_s);
  FixedRateLoop loop(a.rate_hz);
  for (long n = 0; !stopRequested() && (a.count == 0 || n < a.count); ++n) {
    writer.write(m);
    loop.waitNext();
  }
  return 0;
}

// Subscribes with the table's QoS and prints one JSON line per event (matched, first sample,
// deadline missed, liveliness lost, incompatible QoS), stamped with the steady clock.
int watch(const WatchArgs& a) {
  const auto& spec = dds::topicSpec(a.topic);
  auto it = readerFactories().find(std::string(spec.type));
  if (it == readerFactories().end()) {
    std::fprintf(stderr, "phri topic watch: no reader for type %s\n", std::string(spec.type).c_str());
    return 2;
  }
  auto logger = makeLogger("topic-watch", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-topic-watch"), logger);
  auto reader = it->second(participant, a.topic, a.rate_hz);
  const auto q = dds::resolveQos(spec, a.rate_hz);
  // Where it listens: a watch that meets nothing is most often on another domain or profile than
  // the system (phri run: phri_loopback, and the domain it prints).
  emit({{"event", "started"}, {"topic", a.topic}, {"deadline_s", q.deadline_s}, {"domain", participant.domainId()},
        {"profile", participant.profile()}, {"profiles", participant.profilesFile()}, {"t_ns", steadyNs()}});
  installStopHandlers();
  const auto& c = reader->counters();
  bool told_nothing = false;
  std::uint64_t seen_samples = 0, seen_missed = 0, seen_lost = 0, seen_incompat = 0;
  int seen_matched = 0;
  const auto start = Clock::now();
  while (!stopRequested()) {
    if (a.duration_s > 0 && Clock::now() - start > std::chrono::duration<double>(a.duration_s)) break;
    const auto samples = c.samples.load();
    if (seen_samples == 0 && samples > 0) emit({{"event", "first_sample"}, {"t_ns", steadyNs()}});
    seen_samples = samples;
    if (c.matched.load() != seen_matched) {
      seen_matched = c.matched.load();
      emit({{"event", "matched"}, {"writers", seen_matched}, {"t_ns", steadyNs()}});
    }
    if (c.deadline_missed.load() != seen_missed) {
      seen_missed = c.deadline_missed.load();
      emit({{"event", "deadline_missed"}, {"total", seen_missed}, {"samples", samples}, {"t_ns", steadyNs()}});
    }
    if (c.liveliness_lost.load() != seen_lost) {
      seen_lost = c.liveliness_lost.load();
      emit({{"event", "liveliness_lost"}, {"total", seen_lost}, {"t_ns", steadyNs()}});
    }
    if (c.incompatible_qos.load() != seen_incompat) {
      seen_incompat = c.incompatible_qos.load();
      emit({{"event", "incompatible_qos"}, {"total", seen_incompat}, {"t_ns", steadyNs()}});
    }
    if (!told_nothing && seen_matched == 0 && Clock::now() - start > std::chrono::seconds(5)) {
      told_nothing = true;
      emit({{"event", "nothing_matched"}, {"topic", a.topic}, {"after_s", 5}, {"domain", participant.domainId()},
            {"profile", participant.profile()},
            {"hint", "no writer on this domain with this profile: check --domain / PHRI_DOMAIN_ID and --profile / "
                     "PHRI_PROFILE (phri run uses phri_loopback and prints its domain)"}});
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  emit({{"event", "stopped"}, {"samples", c.samples.load()}, {"deadline_missed", c.deadline_missed.load()},
        {"non_finite_samples", reader->non_finite.load()}});
  return 0;
}
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  auto* topic = app.add_subcommand("topic", "DDS tooling on phri's topic table");
  topic->require_subcommand(1);

  topic->add_subcommand("list", "list every topic with its type, rate and reliability")
      ->callback([&rc] { rc = list(); });
  topic->add_subcommand("markdown", "print the topic table as Markdown (docs/topics.md)")
      ->callback([&rc] { rc = markdown(); });

  static PubArgs pub;
  auto* p = topic->add_subcommand("pub", "publish synthetic samples (joint_states) at a fixed rate");
  p->add_option("topic", pub.topic, "topic name")->required();
  p->add_option("--rate", pub.rate_hz, "rate in Hz")->check(CLI::PositiveNumber);
  p->add_option("--joints", pub.joints, "joint count")->check(CLI::Range(1, 12));
  p->add_option("--count", pub.count, "samples to send (0: until stopped)");
  p->add_option("--wait-readers", pub.wait_readers_s, "cmd_vel: seconds to wait for a matched reader before sending (0: none)")
      ->check(CLI::Range(0.0, 60.0));
  cli::addList(p, "--twist", pub.twist, "phri/arm/hand_twist: vx,vy,vz (mm/s),wx,wy,wz (rad/s); cmd_vel: m/s, rad/s", 6);
  p->add_option("--mask", pub.mask, "phri/arm/hand_twist: axis mask (bits vx..wz)")->check(CLI::Range(0, 63));
  p->add_option("--timeout", pub.timeout_s, "phri/arm/hand_twist, phri/arm/target: timeout_s");
  cli::addList(p, "--target", pub.target, "phri/arm/target: x,y,z (mm, arm base frame)", 3);
  p->add_flag("--no-velocity", pub.no_velocity, "joint_states: positions only (a consumer cannot tell whether the drives follow)");
  p->add_option("--mode", pub.mode, "phri/arm/mode: hold, hand_velocity, target_tracking, joint_move");
  cli::addList(p, "--wrench", pub.wrench, "force/raw, sim/ft_truth: fx,fy,fz (N),tx,ty,tz (N.m), sensor frame", 6);
  p->add_option("--points", pub.points, "phri/perception/arm_obstacles: number of points")->check(CLI::Range(0, 128));
  p->add_option("--corrupt-every", pub.corrupt_every, "every Nth sample carries NaN, Inf, an absurd value or a wrong length (robustness tests)");
  p->add_option("--gripper", pub.gripper, "phri/gripper/command: stop, open, close or spread (one command unless --count)");
  p->add_option("--spread", pub.spread_rad, "phri/gripper/command with --gripper spread: the spread (rad, 0..pi)");
  p->add_option("--config", "ignored: accepted for the launcher's uniform command line");
  pub.dds.add(p);
  p->callback([&rc] {
    rc = cli::guarded("phri topic pub", [] {
      const auto& spec = dds::topicSpec(pub.topic);
      if (spec.type == "sensor_msgs::msg::JointState") return pubJointStates(pub);
      if (pub.topic == "force/raw" || pub.topic == "sim/ft_truth") return pubWrench(pub);
      if (pub.topic == "cmd_vel") return pubCmdVel(pub);
      if (pub.topic == "phri/gripper/command") return pubGripper(pub);
      if (pub.topic == "phri/arm/hand_twist" || pub.topic == "phri/arm/mode" || pub.topic == "phri/arm/target" ||
          pub.topic == "phri/perception/arm_obstacles")
        return pubArm(pub);
      throw std::invalid_argument("supports joint_states, force/raw, cmd_vel, phri/gripper/command, phri/arm/hand_twist, phri/arm/mode, "
                                  "phri/arm/target and phri/perception/arm_obstacles, got " + pub.topic);
    });
  });

  static WatchArgs w;
  auto* wc = topic->add_subcommand("watch", "subscribe with the table's QoS and print events as JSON lines");
  wc->add_option("topic", w.topic, "topic name")->required();
  wc->add_option("--rate", w.rate_hz, "expected rate in Hz (sets the deadline)");
  wc->add_option("--duration", w.duration_s, "seconds to watch (0: until stopped)")->check(cli::seconds(7 * 24 * 3600));
  w.dds.add(wc);
  wc->callback([&rc] { rc = cli::guarded("phri topic watch", [] { return watch(w); }); });
}

}  // namespace phri::topic_cli
