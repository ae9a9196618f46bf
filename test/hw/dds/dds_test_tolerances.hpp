// Tolerances and waits of the DDS tests, in one place, each with its reason.
#pragma once

namespace aerobull::hw::dds::test {

/// Discovery of two participants over loopback unicast [s]: Fast DDS announces at start-up and
/// then every few hundred ms; 10 s covers a loaded 2-core machine by far.
inline constexpr double kDiscoveryTimeout_s = 10.0;
/// A sample published after matching arrives within this [s] (loopback: well under 1 ms; the
/// slack is for scheduler stalls while other builds run).
inline constexpr double kDeliveryTimeout_s = 2.0;
/// Poll period of the waits [s].
inline constexpr double kPoll_s = 0.005;
/// controller::State fields after float32 on the wire and the NED/FRD rotation: float32's
/// relative precision (6e-8) on values of order 1 to 10, with margin.
inline constexpr double kFloat32StateTol = 1e-5;

}  // namespace aerobull::hw::dds::test
