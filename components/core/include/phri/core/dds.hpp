// Thin typed layer over Fast DDS 2.9. Participants come from XML profiles; writers and readers
// take their QoS from the topic table (topics.hpp); deadline, liveliness and incompatible-QoS
// events are logged and counted. Only process adapters include this header, never algorithm code.
#pragma once

#include "phri/core/latency_histogram.hpp"
#include "phri/core/log.hpp"
#include "phri/core/topics.hpp"
#include "phri/core/wall_clock.hpp"
#include "phri/core/writer_switches.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <array>
#include <map>
#include <memory>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace phri::dds {

struct ParticipantOptions {
  int domain_id = 0;
  std::string profiles_file;       // XML profiles; empty: Fast DDS defaults / environment
  std::string profile;             // participant profile name in the XML; empty: resolveProfile("")
  std::string name = "phri";  // also picks the DDS Security identity (resolveSecurity)
};

// Domain id from --domain (if >= 0), else PHRI_DOMAIN_ID, else 0. Throws on a bad value.
int resolveDomainId(int cli_domain);
// Profiles file from --profiles, else FASTRTPS_DEFAULT_PROFILES_FILE, else phri's default.
std::string resolveProfilesFile(const std::string& cli_profiles);
// Participant profile from --profile, else PHRI_PROFILE, else "phri": one choice for every
// component and every verb, so a tool meets the system it is pointed at.
std::string resolveProfile(const std::string& cli_profile);

struct EventCounters {
  std::atomic<std::uint64_t> samples{0};
  std::atomic<std::uint64_t> deadline_missed{0};
  std::atomic<std::uint64_t> liveliness_lost{0};      // writer side / reader: alive -> not alive
  std::atomic<std::uint64_t> incompatible_qos{0};
  std::atomic<std::uint64_t> samples_lost{0};
  std::atomic<int> matched{0};
  std::atomic<int> active_writers{0};  // readers: writers interleaving their samples (1: one at a time)
  LatencyHistogram latency;  // readers: a sample's source time (the writer's write) -> its take here
};

// Every participant's listener: remote participants, writers and readers from discovery (what a
// monitor shows per topic), and with DDS Security each remote participant's authentication, logged
// (a refused one is an intruder or a misconfigured host) and counted.
class ParticipantEvents : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit ParticipantEvents(Logger logger) : logger_(std::move(logger)) {}
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  std::atomic<std::uint64_t> refused{0};

  // Remote endpoints of one topic (ROS 2 name) and the names of their participants.
  struct TopicEndpoints {
    int writers = 0, readers = 0;
    std::vector<std::string> writer_participants, reader_participants;  // sorted, unique
  };
  std::map<std::string, TopicEndpoints> endpoints() const;

 private:
  struct Endpoint {
    std::string topic;
    eprosima::fastrtps::rtps::GuidPrefix_t participant;
    bool writer = false;
  };
  Logger logger_;
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> participant_names_;
  std::map<eprosima::fastrtps::rtps::GUID_t, Endpoint> endpoints_;
};

class Participant {
 public:
  Participant(const ParticipantOptions& options, Logger logger);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::Topic* topic(const TopicSpec& spec, eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  const Logger& logger() const { return logger_; }
  int domainId() const { return domain_id_; }
  const std::string& profile() const { return profile_; }
  const std::string& profilesFile() const { return profiles_file_; }
  const std::string& securityIdentity() const { return security_identity_; }  // empty: security off
  // Remote participants refused by authentication (0 without security).
  std::uint64_t refusedParticipants() const { return events_->refused.load(); }
  // Remote writers and readers per topic, from discovery.
  std::map<std::string, ParticipantEvents::TopicEndpoints> discoveredEndpoints() const { return events_->endpoints(); }

  // The latency histograms this participant's readers (and its component) keep, by name, for the
  // health message. The histogram must outlive its registration.
  void addLatency(std::string name, const LatencyHistogram* h);
  void removeLatency(const LatencyHistogram* h);
  template <class F>
  void forEachLatency(F&& f) const {
    std::lock_guard<std::mutex> lock(latency_mutex_);
    for (const auto& [name, h] : latencies_) f(name, *h);
  }

 private:
  Logger logger_;
  int domain_id_ = 0;
  std::string profile_, profiles_file_;
  std::string security_identity_;  // empty: security off
  std::unique_ptr<ParticipantEvents> events_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  mutable std::mutex latency_mutex_;
  std::vector<std::pair<std::string, const LatencyHistogram*>> latencies_;
};

eprosima::fastdds::dds::DataWriterQos writerQos(const ResolvedQos& q,
                                                const eprosima::fastdds::dds::DataWriterQos& base);
eprosima::fastdds::dds::DataReaderQos readerQos(const ResolvedQos& q,
                                                const eprosima::fastdds::dds::DataReaderQos& base);

// Checks that the generated type behind a writer/reader is the one the table names.
void checkTopicType(const TopicSpec& spec, const std::string& generated_wire_name);

namespace detail {
class WriterEvents : public eprosima::fastdds::dds::DataWriterListener {
 public:
  WriterEvents(std::string topic, Logger logger, EventCounters& c)
      : topic_(std::move(topic)), logger_(std::move(logger)), c_(c) {}
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_deadline_missed(eprosima::fastdds::dds::DataWriter*,
                                  const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override;
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override;

 private:
  std::string topic_;
  Logger logger_;
  EventCounters& c_;
};

class ReaderEvents : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderEvents(std::string topic, Logger logger, EventCounters& c,
               std::function<void(eprosima::fastdds::dds::DataReader*)> on_data)
      : topic_(std::move(topic)), logger_(std::move(logger)), c_(c), on_data_(std::move(on_data)) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* r) override { on_data_(r); }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override;
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& s) override;

  std::function<void(std::uint64_t total)> on_deadline_missed;

 private:
  std::string topic_;
  Logger logger_;
  EventCounters& c_;
  std::function<void(eprosima::fastdds::dds::DataReader*)> on_data_;
};
}  // namespace detail

// Typed writer. PubSubT is the fastddsgen-generated XxxPubSubType.
template <class PubSubT>
class Writer {
 public:
  using Msg = typename PubSubT::type;

  Writer(Participant& participant, std::string_view topic_name, double rate_hz = 0)
      : spec_(topicSpec(topic_name)),
        events_(std::string(topic_name), participant.logger(), counters_) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubT());
    checkTopicType(spec_, type.get_type_name());
    auto* topic = participant.topic(spec_, type);
    auto* pub = participant.publisher();
    writer_ = pub->create_datawriter(topic, writerQos(resolveQos(spec_, rate_hz), pub->get_default_datawriter_qos()),
                                     &events_, eprosima::fastdds::dds::StatusMask::all());
    if (!writer_)
      throw std::runtime_error("topic '" + std::string(topic_name) + "': cannot create writer" +
                               (participant.securityIdentity().empty()
                                    ? std::string()
                                    : " (DDS Security: identity '" + participant.securityIdentity() + "' may not publish it)"));
    publisher_ = pub;
  }
  ~Writer() {
    if (writer_) publisher_->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  bool write(Msg& msg) {
    const bool ok = writer_->write(&msg);
    if (ok) counters_.samples.fetch_add(1, std::memory_order_relaxed);
    return ok;
  }
  const EventCounters& counters() const { return counters_; }
  const TopicSpec& spec() const { return spec_; }
  // Reliable topics: until every matched reader acknowledged what was written (false: timed out).
  bool waitForAcknowledgments(double seconds) {
    eprosima::fastrtps::Duration_t d(seconds);
    return writer_->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK;
  }
  // Until at least `readers` readers matched and none more for `settle_s` (discovery done), or
  // `timeout_s`; returns the number matched.
  int waitForReaders(int readers, double settle_s, double timeout_s) const {
    const auto t0 = std::chrono::steady_clock::now();
    auto changed = t0;
    int last = counters_.matched.load();
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
      const int m = counters_.matched.load();
      if (m != last) last = m, changed = std::chrono::steady_clock::now();
      if (m >= readers && std::chrono::duration<double>(std::chrono::steady_clock::now() - changed).count() >= settle_s) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return counters_.matched.load();
  }

 private:
  const TopicSpec& spec_;
  EventCounters counters_;
  detail::WriterEvents events_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

// Typed reader with a latest-sample cache for control loops: the listener thread takes every
// sample; the loop copies the newest one under a short lock (same-size copies do not allocate).
template <class PubSubT>
class Reader {
 public:
  using Msg = typename PubSubT::type;
  using Clock = std::chrono::steady_clock;

  // `on_sample` (optional) runs on the listener thread for every valid sample; `on_stored` after
  // the sample became the newest one that latest() returns (to wake a loop that waits for it).
  Reader(Participant& participant, std::string_view topic_name, double rate_hz = 0,
         std::function<void(const Msg&)> on_sample = {}, std::function<void()> on_stored = {})
      : spec_(topicSpec(topic_name)),
        qos_(resolveQos(spec_, rate_hz)),
        on_sample_(std::move(on_sample)),
        on_stored_(std::move(on_stored)),
        events_(std::string(topic_name), participant.logger(), counters_, [this](eprosima::fastdds::dds::DataReader* r) { drain(r); }) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubT());
    checkTopicType(spec_, type.get_type_name());
    auto* topic = participant.topic(spec_, type);
    auto* sub = participant.subscriber();
    subscriber_ = sub;
    reader_ = sub->create_datareader(topic, readerQos(qos_, sub->get_default_datareader_qos()),
                                     &events_, eprosima::fastdds::dds::StatusMask::all());
    if (!reader_)
      throw std::runtime_error("topic '" + std::string(topic_name) + "': cannot create reader" +
                               (participant.securityIdentity().empty()
                                    ? std::string()
                                    : " (DDS Security: identity '" + participant.securityIdentity() + "' may not subscribe to it)"));
    participant_ = &participant;
    participant.addLatency(std::string(topic_name), &counters_.latency);
  }
  ~Reader() {
    participant_->removeLatency(&counters_.latency);
    if (reader_) {
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Copies the newest sample into `out`; false if none has arrived yet. `written_ns`: its DDS
  // source time (wall-clock ns, when its writer wrote it).
  bool latest(Msg& out, Clock::time_point* received_at = nullptr, std::int64_t* written_ns = nullptr) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!has_sample_) return false;
    out = latest_;
    if (received_at) *received_at = received_at_;
    if (written_ns) *written_ns = written_ns_;
    return true;
  }
  // Age of the newest sample, or a very large duration if none has arrived.
  Clock::duration age() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return has_sample_ ? Clock::now() - received_at_ : Clock::duration::max();
  }
  void onDeadlineMissed(std::function<void(std::uint64_t)> f) { events_.on_deadline_missed = std::move(f); }
  const EventCounters& counters() const { return counters_; }
  const TopicSpec& spec() const { return spec_; }
  const ResolvedQos& qos() const { return qos_; }  // as requested (deadline_s: the one onDeadlineMissed reports)

 private:
  void drain(eprosima::fastdds::dds::DataReader* reader) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::int64_t written = info.source_timestamp.to_ns();
      counters_.latency.record(static_cast<double>(wallNs() - written) * 1e-3);
      countWriter(info.publication_handle);
      counters_.samples.fetch_add(1, std::memory_order_relaxed);
      if (on_sample_) on_sample_(scratch_);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        std::swap(latest_, scratch_);
        received_at_ = Clock::now();
        written_ns_ = written;
        has_sample_ = true;
      }
      if (on_stored_) on_stored_();
    }
  }

  // A second writer on a command topic is a fault; counted by interleaving (see writer_switches.hpp).
  void countWriter(const eprosima::fastdds::dds::InstanceHandle_t& h) {
    counters_.active_writers.store(writers_.sample(h, Clock::now()), std::memory_order_relaxed);
  }

  const TopicSpec& spec_;
  ResolvedQos qos_;
  WriterSwitches<eprosima::fastdds::dds::InstanceHandle_t, Clock> writers_;
  std::function<void(const Msg&)> on_sample_;
  std::function<void()> on_stored_;
  EventCounters counters_;
  detail::ReaderEvents events_;
  Participant* participant_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  Msg scratch_{};
  mutable std::mutex mutex_;
  Msg latest_{};
  Clock::time_point received_at_{};
  std::int64_t written_ns_ = 0;
  bool has_sample_ = false;
};

}  // namespace phri::dds
