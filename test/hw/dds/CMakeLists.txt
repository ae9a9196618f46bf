# The DDS link of hw/ (cmake/Dds.cmake): wire format, loopback pub/sub, the offboard
# handshake, and interoperability with Eclipse Cyclone DDS (an independent implementation).
aerobull_add_test(NAME hw_dds_cdr_golden_test SOURCES dds_cdr_golden_test.cpp
                  LIBS aerobull::px4_msgs_fastdds LABELS fast)
aerobull_add_test(NAME hw_dds_offboard_handshake_test SOURCES offboard_handshake_test.cpp
                  LIBS aerobull::hw_dds LABELS fast)
aerobull_add_test(NAME hw_dds_loopback_test SOURCES dds_loopback_test.cpp
                  LIBS aerobull::hw_dds LABELS fast TIMEOUT 120)
