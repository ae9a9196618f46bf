#include "aerobull/hw/dds/dds_topics.hpp"

#include <cstring>

namespace aerobull::hw::dds {

std::string rosTopicName(const TopicSpec& topic) {
  // ROS 2 prefixes topics with "rt" (rmw: ros_topic_prefix)
  const char* name = topic.topic_name;
  if (std::strncmp(name, "rt/", 3) == 0) return std::string(name + 2);
  return std::string(name);
}

}  // namespace aerobull::hw::dds
