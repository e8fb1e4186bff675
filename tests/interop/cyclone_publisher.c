/* A Cyclone DDS publisher of grindid contact samples, its types compiled by Cyclone's idlc from
 * idl/grindid.idl: the other direction of the interop check (a foreign sensor gateway feeding
 * grindid), and the "stranger on the plant network" of the security tests.
 * Usage: grindid_cyclone_publisher DOMAIN SOURCE_ID COUNT WAIT_READERS TIMEOUT_S
 * Waits (at most TIMEOUT_S) until WAIT_READERS sample readers matched, publishes COUNT samples
 * of a Hunt-Crossley contact (h 1.64e4 N/m, b 222.2 N*s/m^2, n 1, 512 Hz), then SourceStatus
 * FINISHED with the count, and waits for the readers' acknowledgments.
 * Exit 0 when the readers matched (always with WAIT_READERS 0) and every write succeeded. */
#include <dds/dds.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grindid.h"

#define BATCH 16

static dds_entity_t make_writer(dds_entity_t participant, const dds_topic_descriptor_t* type,
                                const char* name, int transient_local) {
  const dds_entity_t topic = dds_create_topic(participant, type, name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "dds_create_topic %s: %s\n", name, dds_strretcode(-topic));
    exit(1);
  }
  /* The QoS of grindid's writers of these topics (reliable, KEEP_ALL, transient local: a volatile
     writer would not match grindid's transient-local readers). */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  if (transient_local) dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) {
    fprintf(stderr, "dds_create_writer %s: %s\n", name, dds_strretcode(-writer));
    exit(1);
  }
  return writer;
}

int main(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: %s DOMAIN SOURCE_ID COUNT WAIT_READERS TIMEOUT_S\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const char* source_id = argv[2];
  if (strlen(source_id) > 64) {
    fprintf(stderr, "SOURCE_ID is longer than the IDL's 64 characters\n");
    return 2;
  }
  /* A new stream epoch per start, as grindid's live sources choose it: UTC microseconds. */
  const unsigned long long epoch = (unsigned long long)(dds_time() / 1000);
  const long count = atol(argv[3]);
  const int wait_readers = atoi(argv[4]);
  const dds_time_t deadline = dds_time() + DDS_SECS(atoi(argv[5]));

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_entity_t samples = make_writer(participant, &grindid_msg_dds__ContactBatch__desc,
                                           "rt/grindid/contact_samples", 1);
  const dds_entity_t status = make_writer(participant, &grindid_msg_dds__SourceStatusV3__desc,
                                          "rt/grindid/source_status", 1);

  dds_publication_matched_status_t matched = {0};
  while (dds_time() < deadline) {
    dds_get_publication_matched_status(samples, &matched);
    if ((int)matched.current_count >= wait_readers) break;
    dds_sleepfor(DDS_MSECS(20));
  }
  printf("cyclone publisher: %d sample readers matched (waited for %d)\n",
         (int)matched.current_count, wait_readers);
  fflush(stdout);
  if ((int)matched.current_count < wait_readers) return 1;

  const double rate_hz = 512.0, h = 1.64e4, b = 222.2;
  int failures = 0;
  /* Batches of up to BATCH samples, as grindid's acquisition sends them at speed 0. */
  grindid_msg_dds__ContactPoint_ points[BATCH];
  for (long first = 0; first < count; first += BATCH) {
    const long n = count - first < BATCH ? count - first : BATCH;
    for (long k = 0; k < n; ++k) {
      const double t = (double)(first + k) / rate_hz;
      /* Penetration 1 mm with a 40 Hz, 0.2 mm vibration: x-dot excites the damping term. */
      const double w = 2.0 * M_PI * 40.0;
      const double x = 1.0e-3 + 2.0e-4 * sin(w * t);
      const double v = 2.0e-4 * w * cos(w * t);
      grindid_msg_dds__ContactPoint_ p = {0};
      p.stamp_s = t;
      p.penetration_m = x;
      p.velocity_mps = v;
      p.force_n = h * x + b * x * v;
      p.power_setpoint_w = 500.0;
      p.in_contact = true;
      points[k] = p;
    }
    grindid_msg_dds__ContactBatch_ batch = {0};
    snprintf(batch.source_id, sizeof batch.source_id, "%s", source_id);
    batch.epoch = epoch;
    batch.first_seq = (unsigned long long)first;
    batch.points._maximum = BATCH;
    batch.points._length = (uint32_t)n;
    batch.points._buffer = points;
    batch.points._release = false;
    if (dds_write(samples, &batch) < 0) ++failures;
  }
  grindid_msg_dds__SourceStatusV3_ st = {0};
  snprintf(st.source_id, sizeof st.source_id, "%s", source_id);
  snprintf(st.source_kind, sizeof st.source_kind, "%s", "cyclone");
  st.epoch = epoch;
  st.state = grindid_msg_dds__SOURCE_FINISHED;
  st.samples_published = (unsigned long long)count;
  st.rate_hz = rate_hz;
  st.in_contact = false;
  st.power_setpoint_w = 500.0;
  if (dds_write(status, &st) < 0) ++failures;
  if (wait_readers > 0) {
    dds_wait_for_acks(samples, DDS_SECS(10));
    dds_wait_for_acks(status, DDS_SECS(10));
  } else {
    dds_sleepfor(DDS_SECS(1)); /* let a stray reader have its chance */
  }
  printf("cyclone publisher: %ld samples from '%s', %d failed writes\n", count, source_id,
         failures);
  dds_delete(participant);
  return failures == 0 ? 0 : 1;
}
