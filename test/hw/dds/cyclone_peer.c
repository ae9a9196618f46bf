/* The other vendor of the interoperability test (test/hw/dds/dds_cyclone_interop_test.cpp):
 * Eclipse Cyclone DDS, its C API, and types its idlc compiled from the same IDL
 * (hw/idl/px4_msgs/msg/). Plays PX4: reads ActuatorMotors on rt/fmu/in/actuator_motors and, for
 * each sample, writes a VehicleOdometry on rt/fmu/out/vehicle_odometry whose fields are the
 * sample's (timestamps copied, control[0..11] into position, q, velocity, angular_velocity, the
 * reversible flags into reset_counter), so the Fast DDS side checks both directions from one
 * exchange. Loopback only, discovery by unicast to 127.0.0.1.
 *
 * usage: cyclone_peer DOMAIN_ID ECHOES TIMEOUT_S
 * exits 0 after ECHOES echoes, 1 on timeout, 2 on bad arguments or a DDS error. */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ActuatorMotors.h"
#include "VehicleOdometry.h"

static const char* kConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces>"
    "<NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: cyclone_peer DOMAIN_ID ECHOES TIMEOUT_S\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const int echoes_wanted = atoi(argv[2]);
  const double timeout_s = atof(argv[3]);

  /* the domain with this configuration, then a participant on it */
  const dds_entity_t dom = dds_create_domain(domain, kConfig);
  if (dom < 0) {
    fprintf(stderr, "cyclone_peer: dds_create_domain: %s\n", dds_strretcode(dom));
    return 2;
  }
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_peer: dds_create_participant: %s\n", dds_strretcode(participant));
    return 2;
  }

  /* PX4's QoS (hw/include/aerobull/hw/dds/dds_topics.hpp): best effort; its writers transient
   * local, its readers volatile */
  dds_qos_t* reader_qos = dds_create_qos();
  dds_qset_reliability(reader_qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(reader_qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(reader_qos, DDS_HISTORY_KEEP_LAST, 16);
  dds_qos_t* writer_qos = dds_create_qos();
  dds_qset_reliability(writer_qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(writer_qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(writer_qos, DDS_HISTORY_KEEP_LAST, 1);

  const dds_entity_t motors_topic =
      dds_create_topic(participant, &px4_msgs_msg_dds__ActuatorMotors__desc,
                       "rt/fmu/in/actuator_motors", NULL, NULL);
  const dds_entity_t odometry_topic =
      dds_create_topic(participant, &px4_msgs_msg_dds__VehicleOdometry__desc,
                       "rt/fmu/out/vehicle_odometry", NULL, NULL);
  if (motors_topic < 0 || odometry_topic < 0) {
    fprintf(stderr, "cyclone_peer: dds_create_topic failed\n");
    return 2;
  }
  const dds_entity_t reader = dds_create_reader(participant, motors_topic, reader_qos, NULL);
  const dds_entity_t writer = dds_create_writer(participant, odometry_topic, writer_qos, NULL);
  dds_delete_qos(reader_qos);
  dds_delete_qos(writer_qos);
  if (reader < 0 || writer < 0) {
    fprintf(stderr, "cyclone_peer: reader or writer failed\n");
    return 2;
  }

  int echoes = 0;
  const double end_s = now_s() + timeout_s;
  /* A best-effort echo written before this writer has matched the test's reader is lost, and
   * discovery is not symmetric: the test may see this writer (and start publishing) before this
   * writer sees its reader. Echo only once it has; the full suite's parallel run lost all 5. */
  dds_publication_matched_status_t matched = {0};
  while (now_s() < end_s &&
         (dds_get_publication_matched_status(writer, &matched) < 0 || matched.current_count == 0)) {
    dds_sleepfor(DDS_MSECS(2));
  }
  while (echoes < echoes_wanted && now_s() < end_s) {
    px4_msgs_msg_dds__ActuatorMotors_ motors;
    void* samples[1] = {&motors};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
    if (n <= 0 || !info.valid_data) {
      dds_sleepfor(DDS_MSECS(2));
      continue;
    }
    /* the echo */
    px4_msgs_msg_dds__VehicleOdometry_ odometry = {0};
    odometry.timestamp = motors.timestamp;
    odometry.timestamp_sample = motors.timestamp_sample;
    odometry.pose_frame = 1;
    odometry.velocity_frame = 1;
    for (int i = 0; i < 3; ++i) odometry.position[i] = motors.control[i];
    for (int i = 0; i < 4; ++i) odometry.q[i] = motors.control[3 + i];
    for (int i = 0; i < 3; ++i) odometry.velocity[i] = motors.control[7 + i];
    odometry.angular_velocity[0] = motors.control[10];
    odometry.angular_velocity[1] = motors.control[11];
    odometry.angular_velocity[2] = 0.0f;
    for (int i = 0; i < 3; ++i) {
      odometry.position_variance[i] = 0.25f;
      odometry.orientation_variance[i] = 0.5f;
      odometry.velocity_variance[i] = 0.75f;
    }
    odometry.reset_counter = (uint8_t)(motors.reversible_flags & 0xff);
    odometry.quality = (char)-1;
    if (dds_write(writer, &odometry) < 0) {
      fprintf(stderr, "cyclone_peer: dds_write failed\n");
      return 2;
    }
    ++echoes;
  }
  printf("cyclone_peer: %d echoes\n", echoes);
  dds_delete(dom);
  return echoes >= echoes_wanted ? 0 : 1;
}
