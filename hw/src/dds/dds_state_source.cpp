#include "aerobull/hw/dds/dds_state_source.hpp"

#include <stdexcept>

#include "aerobull/hw/dds/px4_dds_convert.hpp"

namespace aerobull::hw::dds {

DdsStateSource::DdsStateSource(DdsParticipant& participant, const DdsStateSourceParams& params,
                               LinkClock clock)
    : params_(params),
      clock_(std::move(clock)),
      reader_(participant, params.topic, kCompanionQos,
              [this](const px4_msgs::msg::dds_::VehicleOdometry_& m) { onSample(m); }) {
  if (!(params.max_age_s >= 0.0)) {
    throw std::invalid_argument("DdsStateSourceParams: max_age_s must be >= 0");
  }
}

void DdsStateSource::onSample(const px4_msgs::msg::dds_::VehicleOdometry_& message) {
  received_.fetch_add(1);
  const std::uint64_t now_us = clock_();
  latency_.add(message.timestamp(), now_us);
  // out of order: not newer than what the loop already has
  if (any_accepted_ && message.timestamp_sample() <= newest_sample_us_) {
    out_of_order_.fetch_add(1);
    return;
  }
  // late: the sample is older than the loop may use
  if (params_.max_age_s > 0.0) {
    const double age_s = now_us > message.timestamp_sample()
                             ? 1e-6 * static_cast<double>(now_us - message.timestamp_sample())
                             : 0.0;
    if (age_s > params_.max_age_s) {
      late_.fetch_add(1);
      return;
    }
  }
  newest_sample_us_ = message.timestamp_sample();
  any_accepted_ = true;
  inner_.push(fromDds(message));
}

}  // namespace aerobull::hw::dds
