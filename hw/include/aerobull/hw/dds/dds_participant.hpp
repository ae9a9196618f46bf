// A Fast DDS domain participant restricted to this machine, and typed writers and readers on the
// topics of dds_topics.hpp. Everything of hw/ that touches the Fast DDS API goes through here.
//
// Transport: UDPv4 on 127.0.0.1 only, discovery by unicast to 127.0.0.1 (the loopback
// interface has no multicast), RTPS well-known ports of the domain id. A ROS 2 node on the same
// machine with ROS_LOCALHOST_ONLY=1 sees the topics; Cyclone DDS with a 127.0.0.1 peer too
// (test/hw/dds/cyclone_peer.c).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "aerobull/hw/dds/dds_topics.hpp"
#include "aerobull/hw/monotonic_clock.hpp"

namespace aerobull::hw::dds {

/// The clock of message timestamps [us]: CLOCK_MONOTONIC, shared by both processes on this
/// machine (on the vehicle PX4's timesync maps the companion's clock onto PX4's).
inline std::uint64_t linkTime_us() { return static_cast<std::uint64_t>(monotonicNow_s() * 1e6); }
using LinkClock = std::function<std::uint64_t()>;

/// Throws std::invalid_argument outside 0..kMaxDomainId.
void validateDomainId(int domain_id);

/// Makes participants of one process talk over the transport too (Fast DDS otherwise hands
/// samples between them in memory). For tests and benchmarks that measure the wire; call before
/// the first participant is created.
void disableIntraprocessDelivery();

/// One DomainParticipant with one Publisher and one Subscriber. Topics are created on first use
/// and shared by the writers and readers of the same name.
class DdsParticipant {
 public:
  /// Throws std::invalid_argument for a bad domain id, std::runtime_error when Fast DDS cannot
  /// create the participant. receive_fifo_priority > 0: Fast DDS's threads (the UDP receive
  /// threads run the readers' callbacks) are created under SCHED_FIFO at that priority (they
  /// inherit the creating thread's policy), so a sample for the loop does not wait behind
  /// normal-priority work; pick it below the loop's. Refused without privileges (a warning on
  /// stderr, normal priority). 0: the caller's policy.
  DdsParticipant(int domain_id, const std::string& name, int receive_fifo_priority = 0);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  int domainId() const { return domain_id_; }
  eprosima::fastdds::dds::DomainParticipant& participant() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }

  /// The topic of spec, registering type (a generated XPubSubType) under spec.type_name the first
  /// time. Throws std::runtime_error when Fast DDS refuses.
  eprosima::fastdds::dds::Topic& topic(const TopicSpec& spec,
                                       eprosima::fastdds::dds::TypeSupport type);

 private:
  int domain_id_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

/// Fast DDS writer QoS for an EndpointQos.
eprosima::fastdds::dds::DataWriterQos writerQos(const EndpointQos& qos);
/// Fast DDS reader QoS for an EndpointQos.
eprosima::fastdds::dds::DataReaderQos readerQos(const EndpointQos& qos);

/// A writer of one generated type (PubSubType: e.g.
/// px4_msgs::msg::dds_::VehicleOdometry_PubSubType).
template <class PubSubType>
class DdsWriter {
 public:
  using Message = typename PubSubType::type;

  /// Throws std::runtime_error when Fast DDS refuses the writer.
  DdsWriter(DdsParticipant& participant, const TopicSpec& spec, const EndpointQos& qos)
      : participant_(participant) {
    auto& topic = participant.topic(spec, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    writer_ = participant.publisher().create_datawriter(&topic, writerQos(qos));
    if (writer_ == nullptr) {
      throw std::runtime_error(std::string("DDS: cannot create a writer on ") + spec.topic_name);
    }
  }
  ~DdsWriter() { participant_.publisher().delete_datawriter(writer_); }
  DdsWriter(const DdsWriter&) = delete;
  DdsWriter& operator=(const DdsWriter&) = delete;

  /// Publishes message; false when Fast DDS reports an error (never blocks: best effort).
  bool write(Message& message) { return writer_->write(&message); }
  /// Readers matched so far.
  int matchedReaders() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  DdsParticipant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// A reader of one generated type that hands every valid sample to a callback, in Fast DDS's
/// listener thread (one thread per reader: the callback may write a LatestValue).
template <class PubSubType>
class DdsReader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Message = typename PubSubType::type;
  using Callback = std::function<void(const Message&)>;

  /// Throws std::runtime_error when Fast DDS refuses the reader.
  DdsReader(DdsParticipant& participant, const TopicSpec& spec, const EndpointQos& qos,
            Callback callback)
      : participant_(participant), callback_(std::move(callback)) {
    auto& topic = participant.topic(spec, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    reader_ = participant.subscriber().create_datareader(&topic, readerQos(qos), this);
    if (reader_ == nullptr) {
      throw std::runtime_error(std::string("DDS: cannot create a reader on ") + spec.topic_name);
    }
  }
  ~DdsReader() {
    reader_->set_listener(nullptr);
    participant_.subscriber().delete_datareader(reader_);
  }
  DdsReader(const DdsReader&) = delete;
  DdsReader& operator=(const DdsReader&) = delete;

  /// Writers matched so far.
  int matchedWriters() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) callback_(sample_);
    }
  }

  DdsParticipant& participant_;
  Callback callback_;
  Message sample_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace aerobull::hw::dds
