// The ROS 2 message definitions (ros2msg) of the standard types on phri's wire, for MCAP files, and
// a message's CDR payload as its writer puts it on the wire (encapsulation header included).
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace phri::record_cli {

// ROS 2 message definitions (ros2msg: the type's fields, then each dependency after a separator
// line and "MSG: name"), as rosidl and the MCAP ros2 profile give them.
inline const std::string kSep = "\n================================================================================\n";
inline const std::string kTime = "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec";
inline const std::string kHeader = "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id";
inline const std::string kVector3 = "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z";
inline const std::string kTwist = "MSG: geometry_msgs/Twist\nVector3 linear\nVector3 angular";

struct RosType {
  const char* schema_name;  // e.g. sensor_msgs/msg/JointState
  std::string definition;
};
inline const std::map<std::string, RosType>& rosTypes() {
  static const std::map<std::string, RosType> m = {
      {"sensor_msgs::msg::JointState",
       {"sensor_msgs/msg/JointState",
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort" + kSep + kHeader +
            kSep + kTime}},
      {"sensor_msgs::msg::LaserScan",
       {"sensor_msgs/msg/LaserScan",
        "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\n"
        "float32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities" +
            kSep + kHeader + kSep + kTime}},
      {"sensor_msgs::msg::Image",
       {"sensor_msgs/msg/Image",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data" +
            kSep + kHeader + kSep + kTime}},
      {"sensor_msgs::msg::CameraInfo",
       {"sensor_msgs/msg/CameraInfo",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\n"
        "float64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nRegionOfInterest roi" +
            kSep + kHeader + kSep + kTime + kSep +
            "MSG: sensor_msgs/RegionOfInterest\nuint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify"}},
      {"geometry_msgs::msg::Twist", {"geometry_msgs/msg/Twist", "Vector3 linear\nVector3 angular" + kSep + kVector3}},
      {"geometry_msgs::msg::TwistStamped",
       {"geometry_msgs/msg/TwistStamped",
        "std_msgs/Header header\nTwist twist" + kSep + kHeader + kSep + kTime + kSep + kTwist + kSep + kVector3}},
      {"geometry_msgs::msg::WrenchStamped",
       {"geometry_msgs/msg/WrenchStamped",
        "std_msgs/Header header\nWrench wrench" + kSep + kHeader + kSep + kTime + kSep +
            "MSG: geometry_msgs/Wrench\nVector3 force\nVector3 torque" + kSep + kVector3}},
      {"geometry_msgs::msg::PoseStamped",
       {"geometry_msgs/msg/PoseStamped",
        "std_msgs/Header header\nPose pose" + kSep + kHeader + kSep + kTime + kSep +
            "MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation" + kSep +
            "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z" + kSep +
            "MSG: geometry_msgs/Quaternion\nfloat64 x\nfloat64 y\nfloat64 z\nfloat64 w"}},
  };
  return m;
}

// The payload of one message (PubSubT: a generated Fast DDS type support).
template <class PubSubT>
std::vector<std::uint8_t> cdrPayload(const typename PubSubT::type& m) {
  PubSubT type;
  auto* data = const_cast<typename PubSubT::type*>(&m);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) return {};
  return {payload.data, payload.data + payload.length};
}

}  // namespace phri::record_cli
