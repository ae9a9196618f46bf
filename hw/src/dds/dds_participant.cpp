#include "aerobull/hw/dds/dds_participant.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <optional>

#include "aerobull/hw/realtime.hpp"

namespace aerobull::hw::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {
constexpr std::uint32_t kInitialAnnouncements = 50;
constexpr std::uint32_t kInitialAnnouncementPeriod_ns = 100000000;  // 0.1 s
// Participant ids whose well-known discovery ports a participant announces itself to (Fast DDS's
// default is 4). Each new participant of a process takes the next id, so the third pair a test
// process made (ids 4 and 5) found nobody; 32 covers a test binary's every pair, and a vehicle's
// companion and PX4 bridge use ids 0 and 1. Each id is one small datagram per announcement, on
// loopback.
constexpr std::uint32_t kDiscoveredParticipantIds = 32;
}  // namespace

void validateDomainId(int domain_id) {
  if (domain_id < 0 || domain_id > kMaxDomainId) {
    throw std::invalid_argument("DDS domain id " + std::to_string(domain_id) +
                                " out of range (allowed: 0.." + std::to_string(kMaxDomainId) + ")");
  }
}

void disableIntraprocessDelivery() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

DdsParticipant::DdsParticipant(int domain_id, const std::string& name, int receive_fifo_priority)
    : domain_id_(domain_id) {
  validateDomainId(domain_id);
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  // loopback only: no shared memory, no other interface
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = kDiscoveredParticipantIds;
  qos.transport().user_transports.push_back(udp);
  // discovery by unicast: port 0 makes Fast DDS try the well-known ports of the first
  // kDiscoveredParticipantIds participant ids of the domain
  eprosima::fastrtps::rtps::Locator_t peer;
  peer.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  peer.port = 0;
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  qos.wire_protocol().builtin.avoid_builtin_multicast = true;
  // announce every 0.1 s for the first 5 s (default: 5 times, then every 3 s): a peer that
  // starts up to 5 s later (the companion after the PX4 stand-in) is found in ~0.1 s, not after
  // the next 3 s announcement
  qos.wire_protocol().builtin.discovery_config.initial_announcements.count = kInitialAnnouncements;
  qos.wire_protocol().builtin.discovery_config.initial_announcements.period =
      eprosima::fastrtps::Duration_t(0, kInitialAnnouncementPeriod_ns);

  {
    // the participant's threads start here and inherit this thread's scheduling policy
    std::optional<RealtimeScope> receive_priority;
    if (receive_fifo_priority > 0) {
      RealtimeParams realtime;
      realtime.fifo_priority = receive_fifo_priority;
      realtime.lock_memory = false;
      receive_priority.emplace(realtime);
    }
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<fdds::DomainId_t>(domain_id), qos);
  }
  if (participant_ == nullptr) {
    throw std::runtime_error("DDS: cannot create a participant on domain " +
                             std::to_string(domain_id));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    throw std::runtime_error("DDS: cannot create a publisher or subscriber");
  }
}

DdsParticipant::~DdsParticipant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic& DdsParticipant::topic(const TopicSpec& spec, fdds::TypeSupport type) {
  if (auto* existing =
          dynamic_cast<fdds::Topic*>(participant_->lookup_topicdescription(spec.topic_name))) {
    return *existing;
  }
  if (participant_->find_type(spec.type_name).empty()) {
    type->setName(spec.type_name);
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("DDS: cannot register type ") + spec.type_name);
    }
  }
  fdds::Topic* topic =
      participant_->create_topic(spec.topic_name, spec.type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw std::runtime_error(std::string("DDS: cannot create topic ") + spec.topic_name);
  }
  return *topic;
}

namespace {

template <class Qos>
void applyQos(const EndpointQos& in, Qos& out) {
  out.reliability().kind = in.reliability == Reliability::kReliable
                               ? fdds::RELIABLE_RELIABILITY_QOS
                               : fdds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind = in.durability == Durability::kTransientLocal
                              ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : fdds::VOLATILE_DURABILITY_QOS;
  out.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = in.depth;
}

}  // namespace

fdds::DataWriterQos writerQos(const EndpointQos& qos) {
  fdds::DataWriterQos out = fdds::DATAWRITER_QOS_DEFAULT;
  applyQos(qos, out);
  // synchronous: write() sends in the caller's thread, no extra hop of latency
  out.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  return out;
}

fdds::DataReaderQos readerQos(const EndpointQos& qos) {
  fdds::DataReaderQos out = fdds::DATAREADER_QOS_DEFAULT;
  applyQos(qos, out);
  return out;
}

}  // namespace aerobull::hw::dds
