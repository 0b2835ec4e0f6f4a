#include "phri/core/dds.hpp"
#include "phri/core/security.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace phri::dds {
namespace fdds = eprosima::fastdds::dds;

int resolveDomainId(int cli_domain) {
  int id = cli_domain;
  std::string source = "--domain";
  if (id < 0) {
    const char* env = std::getenv("PHRI_DOMAIN_ID");
    if (!env || !*env) return 0;
    source = "PHRI_DOMAIN_ID";
    char* end = nullptr;
    long v = std::strtol(env, &end, 10);
    if (*end != '\0') throw std::invalid_argument(source + ": expected an integer, got '" + env + "'");
    id = static_cast<int>(v);
  }
  if (id < 0 || id > 232)
    throw std::invalid_argument(source + ": expected a domain id in [0, 232], got " + std::to_string(id));
  return id;
}

std::string resolveProfile(const std::string& cli_profile) {
  if (!cli_profile.empty()) return cli_profile;
  if (const char* env = std::getenv("PHRI_PROFILE"); env && *env) return env;
  return "phri";
}

std::string resolveProfilesFile(const std::string& cli_profiles) {
  if (!cli_profiles.empty()) return cli_profiles;
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env && *env) return env;
#ifdef PHRI_DEFAULT_PROFILES_FILE
  return PHRI_DEFAULT_PROFILES_FILE;
#else
  return {};
#endif
}

Participant::Participant(const ParticipantOptions& options, Logger logger)
    : logger_(std::move(logger)),
      domain_id_(options.domain_id),
      profile_(resolveProfile(options.profile)),
      profiles_file_(options.profiles_file) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  events_ = std::make_unique<ParticipantEvents>(logger_);
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  const std::string unusable = "DDS profiles '" + options.profiles_file + "': no participant profile '" + profile_ +
                               "' (or domain " + std::to_string(options.domain_id) + " unusable)";
  if (!options.profiles_file.empty()) {
    if (factory->load_XML_profiles_file(options.profiles_file) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("DDS profiles '" + options.profiles_file + "': cannot load (missing file or bad XML)");
    if (factory->get_participant_qos_from_profile(profile_, qos) != ReturnCode_t::RETCODE_OK) throw std::runtime_error(unusable);
  }
  qos.name(options.name);  // the name discovery shows (phri monitor), not the profile's
  const auto sec = resolveSecurity(options.name);
  if (sec)  // the plugins' properties added to the profile's QoS
    for (const auto& [k, v] : securityProperties(*sec)) qos.properties().properties().emplace_back(k, v);
  participant_ = factory->create_participant(options.domain_id, qos, events_.get(), fdds::StatusMask::none());
  if (!participant_) {
    if (sec)
      throw std::runtime_error("DDS Security (" + sec->dir + "): cannot create the participant as '" + sec->identity +
                               "' (certificate, governance or permissions refused; Fast DDS logs why)");
    throw std::runtime_error(options.profiles_file.empty()
                                 ? "cannot create DDS participant on domain " + std::to_string(options.domain_id)
                                 : unusable);
  }
  if (sec) security_identity_ = sec->identity;
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create DDS publisher/subscriber");
  logger_->debug("DDS participant on domain {} (profile '{}')", domain_id_, profile_);
  if (!security_identity_.empty()) logger_->info("DDS Security on: identity {}", security_identity_);
}

void ParticipantEvents::onParticipantAuthentication(fdds::DomainParticipant*,
                                                    eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status == eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) return;
  std::ostringstream guid;
  guid << info.guid.guidPrefix;
  const auto n = ++refused;
  if (n <= 10 || n % 100 == 0)
    logger_->warn("DDS Security: participant {} refused (authentication failed; {} so far)", guid.str(), n);
}

void ParticipantEvents::on_participant_discovery(fdds::DomainParticipant*,
                                                 eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& prefix = info.info.m_guid.guidPrefix;
  if (info.status == S::DISCOVERED_PARTICIPANT || info.status == S::CHANGED_QOS_PARTICIPANT) {
    participant_names_[prefix] = info.info.m_participantName.to_string();
    if (info.status == S::DISCOVERED_PARTICIPANT)
      logger_->debug("participant '{}' discovered", info.info.m_participantName.to_string());
  } else {  // removed, dropped, ignored: its endpoints with it
    participant_names_.erase(prefix);
    for (auto it = endpoints_.begin(); it != endpoints_.end();)
      it = it->second.participant == prefix ? endpoints_.erase(it) : std::next(it);
  }
}

namespace {
std::string rosName(const std::string& wire) { return wire.rfind("rt/", 0) == 0 ? wire.substr(3) : wire; }
}  // namespace

namespace {
// One remote endpoint discovered (alive) or gone, in the ledger keyed by its GUID.
template <class Ledger>
void noteEndpoint(Ledger& ledger, const eprosima::fastrtps::rtps::GUID_t& guid, const std::string& wire_topic, bool alive,
                  bool writer) {
  if (alive)
    ledger[guid] = {rosName(wire_topic), guid.guidPrefix, writer};
  else
    ledger.erase(guid);
}
}  // namespace

void ParticipantEvents::on_subscriber_discovery(fdds::DomainParticipant*,
                                                eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) {
  using S = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
  std::lock_guard<std::mutex> lock(mutex_);
  noteEndpoint(endpoints_, info.info.guid(), info.info.topicName().to_string(),
               info.status == S::DISCOVERED_READER || info.status == S::CHANGED_QOS_READER, false);
}

void ParticipantEvents::on_publisher_discovery(fdds::DomainParticipant*,
                                               eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
  std::lock_guard<std::mutex> lock(mutex_);
  noteEndpoint(endpoints_, info.info.guid(), info.info.topicName().to_string(),
               info.status == S::DISCOVERED_WRITER || info.status == S::CHANGED_QOS_WRITER, true);
}

std::map<std::string, ParticipantEvents::TopicEndpoints> ParticipantEvents::endpoints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, TopicEndpoints> out;
  for (const auto& [guid, e] : endpoints_) {
    TopicEndpoints& t = out[e.topic];
    const auto name = participant_names_.find(e.participant);
    const std::string who = name != participant_names_.end() && !name->second.empty() ? name->second : "?";
    (e.writer ? t.writers : t.readers) += 1;
    auto& names = e.writer ? t.writer_participants : t.reader_participants;
    if (std::find(names.begin(), names.end(), who) == names.end()) names.insert(std::upper_bound(names.begin(), names.end(), who), who);
  }
  return out;
}

Participant::~Participant() {
  if (participant_) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

void Participant::addLatency(std::string name, const LatencyHistogram* h) {
  std::lock_guard<std::mutex> lock(latency_mutex_);
  latencies_.emplace_back(std::move(name), h);
}

void Participant::removeLatency(const LatencyHistogram* h) {
  std::lock_guard<std::mutex> lock(latency_mutex_);
  latencies_.erase(std::remove_if(latencies_.begin(), latencies_.end(), [h](const auto& e) { return e.second == h; }),
                   latencies_.end());
}

fdds::Topic* Participant::topic(const TopicSpec& spec, fdds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string name = wireName(spec.name);
  if (auto* found = participant_->find_topic(name, eprosima::fastrtps::Duration_t(0, 0))) return found;
  if (participant_->find_type(type.get_type_name()) == nullptr) type.register_type(participant_);
  auto* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw std::runtime_error("topic '" + std::string(spec.name) + "': cannot create DDS topic");
  return t;
}

namespace {
// Instances a keyed topic's endpoint keeps (components on phri/health, writers of the e-stop).
constexpr int kMaxInstances = 256;
template <class Qos>
void applyCommon(const ResolvedQos& q, Qos& qos) {
  // No data sharing: its segments in /dev/shm outlive a killed process (12 after one run of the
  // kill/stall matrix). Between processes of one host the shared-memory transport (profiles phri,
  // phri_local_shm) is the host-local path; `fastdds shm clean` removes what a killed one left.
  qos.data_sharing().off();
  qos.reliability().kind = q.reliability == Reliability::Reliable ? fdds::RELIABLE_RELIABILITY_QOS
                                                                   : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = q.durability == Durability::Volatile ? fdds::VOLATILE_DURABILITY_QOS
                                                               : fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  if (q.history_depth > 0) {
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = q.history_depth;
    // Keyed topics (phri/health: one instance per component): Fast DDS keeps 10 instances by
    // default, and a reader then rejects the 11th component's samples (a 14-component run lost
    // two components' health). Up to kMaxInstances, each keeping its last `depth`.
    qos.resource_limits().max_instances = kMaxInstances;
    qos.resource_limits().max_samples_per_instance = q.history_depth;
    qos.resource_limits().max_samples = kMaxInstances * q.history_depth;
    qos.resource_limits().allocated_samples = std::min(qos.resource_limits().allocated_samples, qos.resource_limits().max_samples);
  } else {
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  }
  if (q.deadline_s > 0) qos.deadline().period = eprosima::fastrtps::Duration_t(q.deadline_s);
  if (q.lease_s > 0) {
    qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(q.lease_s);
  }
}
}  // namespace

fdds::DataWriterQos writerQos(const ResolvedQos& q, const fdds::DataWriterQos& base) {
  fdds::DataWriterQos qos = base;
  applyCommon(q, qos);
  if (q.lease_s > 0) qos.liveliness().announcement_period = eprosima::fastrtps::Duration_t(q.lease_s / 3);
  // Control topics reuse preallocated sample memory.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  if (q.large_samples) {
    qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
    qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0.02);
  }
  return qos;
}

fdds::DataReaderQos readerQos(const ResolvedQos& q, const fdds::DataReaderQos& base) {
  fdds::DataReaderQos qos = base;
  applyCommon(q, qos);
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

void checkTopicType(const TopicSpec& spec, const std::string& generated_wire_name) {
  const std::string expected = wireTypeName(spec.type);
  if (generated_wire_name != expected)
    throw std::invalid_argument("topic '" + std::string(spec.name) + "': expected type " + expected +
                                ", got " + generated_wire_name);
}

namespace detail {
void WriterEvents::on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) {
  c_.matched = s.current_count;
  logger_->debug("{}: {} reader(s) matched", topic_, s.current_count);
}
void WriterEvents::on_offered_deadline_missed(fdds::DataWriter*, const fdds::OfferedDeadlineMissedStatus& s) {
  c_.deadline_missed = static_cast<std::uint64_t>(s.total_count);
  // The first miss is a warning, then one every 100: counted always, logged without spam.
  if (s.total_count == 1 || s.total_count % 100 == 0)
    logger_->warn("{}: offered deadline missed (total {})", topic_, s.total_count);
  else
    logger_->debug("{}: offered deadline missed (total {})", topic_, s.total_count);
}
void WriterEvents::on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s) {
  c_.incompatible_qos = static_cast<std::uint64_t>(s.total_count);
  logger_->error("{}: a reader requested incompatible QoS (policy id {}, total {})", topic_,
                 s.last_policy_id, s.total_count);
}
void WriterEvents::on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& s) {
  c_.liveliness_lost = static_cast<std::uint64_t>(s.total_count);
  logger_->warn("{}: liveliness lost (total {})", topic_, s.total_count);
}

void ReaderEvents::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) {
  c_.matched = s.current_count;
  logger_->debug("{}: {} writer(s) matched", topic_, s.current_count);
}
void ReaderEvents::on_requested_deadline_missed(fdds::DataReader*,
                                                const fdds::RequestedDeadlineMissedStatus& s) {
  c_.deadline_missed = static_cast<std::uint64_t>(s.total_count);
  if (on_deadline_missed) on_deadline_missed(static_cast<std::uint64_t>(s.total_count));
  // The first miss of a silence is a warning; repeats every period are debug, not log spam.
  if (s.total_count == 1 || s.total_count % 100 == 0)
    logger_->warn("{}: requested deadline missed (total {})", topic_, s.total_count);
  else
    logger_->debug("{}: requested deadline missed (total {})", topic_, s.total_count);
}
void ReaderEvents::on_requested_incompatible_qos(fdds::DataReader*,
                                                 const fdds::RequestedIncompatibleQosStatus& s) {
  c_.incompatible_qos = static_cast<std::uint64_t>(s.total_count);
  logger_->error("{}: a writer offers incompatible QoS (policy id {}, total {})", topic_,
                 s.last_policy_id, s.total_count);
}
void ReaderEvents::on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) {
  if (s.not_alive_count_change > 0) {
    c_.liveliness_lost.fetch_add(static_cast<std::uint64_t>(s.not_alive_count_change));
    logger_->warn("{}: a writer lost liveliness ({} alive)", topic_, s.alive_count);
  }
}
void ReaderEvents::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) {
  c_.samples_lost = static_cast<std::uint64_t>(s.total_count);
  logger_->debug("{}: {} sample(s) lost in total", topic_, s.total_count);
}
}  // namespace detail

}  // namespace phri::dds
