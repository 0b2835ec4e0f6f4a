// The one table of phri's topics and their QoS. Every writer and reader takes its QoS from here,
// and docs/topics.md is checked against it by a test.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace phri::dds {

enum class Reliability { BestEffort, Reliable };
enum class Durability { Volatile, TransientLocal };

struct TopicSpec {
  std::string_view name;         // ROS 2 name; on the wire "rt/" + name
  std::string_view type;         // IDL type, e.g. "sensor_msgs::msg::JointState"
  std::string_view publishers;
  std::string_view subscribers;
  double rate_hz = 0;            // nominal rate; 0 for event topics
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  int history_depth = 1;         // KEEP_LAST depth; 0 means KEEP_ALL
  double deadline_periods = 0;   // 0: no deadline
  double lease_periods = 0;      // automatic liveliness lease; 0: infinite
  std::string_view why;
  // Samples of hundreds of kB (images): sent by Fast DDS's own thread (asynchronous publication,
  // the writer's loop does not wait for the fragments), lost fragments repaired at once (20 ms
  // heartbeats instead of 3 s, before the next sample replaces the one in repair).
  bool large_samples = false;
};

// QoS with the rate resolved: deadline and lease in seconds (0 = none).
struct ResolvedQos {
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  int history_depth = 1;
  double deadline_s = 0;
  double lease_s = 0;
  bool large_samples = false;
};

const std::vector<TopicSpec>& topicTable();

// Throws std::invalid_argument("unknown topic 'x'") for a name not in the table.
const TopicSpec& topicSpec(std::string_view name);

// The deadline and lease follow the configured rate when one is given (rate_hz > 0),
// else the table's nominal rate. Throws for a non-finite or negative rate.
ResolvedQos resolveQos(const TopicSpec& spec, double rate_hz = 0);

// "rt/" + name, ROS 2's mapping of topic names onto DDS.
std::string wireName(std::string_view name);

// "sensor_msgs::msg::JointState" -> "sensor_msgs::msg::dds_::JointState_" (ROS 2 type naming).
std::string wireTypeName(std::string_view idl_type);

const char* toString(Reliability r);
const char* toString(Durability d);

}  // namespace phri::dds
