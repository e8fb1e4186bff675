/* A Cyclone DDS subscriber of grindid's sample batches and source status, its types compiled by
 * Cyclone's idlc from the same idl/grindid.idl. Receiving grindid-acquisition's (Fast DDS) stream
 * proves the topic and type names and the CDR layout agree across vendors.
 * Usage: grindid_cyclone_subscriber DOMAIN TIMEOUT_S
 * Exit 0 once the source's FINISHED status arrived and all its samples_published samples
 * arrived before it, with seq 0, 1, ... in order (batch by batch, first_seq + i). */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>

#include "grindid.h"

#define MAX_BATCH 64

static dds_entity_t make_reader(dds_entity_t participant, const dds_topic_descriptor_t* type,
                                const char* name, int transient_local) {
  const dds_entity_t topic = dds_create_topic(participant, type, name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "dds_create_topic %s: %s\n", name, dds_strretcode(-topic));
    exit(1);
  }
  /* Same QoS as the grindid readers of these topics, so Fast DDS's writers match. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  if (transient_local) dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "dds_create_reader %s: %s\n", name, dds_strretcode(-reader));
    exit(1);
  }
  return reader;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s DOMAIN TIMEOUT_S\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const dds_time_t deadline = dds_time() + DDS_SECS(atoi(argv[2]));

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_entity_t samples_reader = make_reader(participant, &grindid_msg_dds__ContactBatch__desc,
                                                  "rt/grindid/contact_samples", 0);
  const dds_entity_t status_reader = make_reader(
      participant, &grindid_msg_dds__SourceStatusV3__desc, "rt/grindid/source_status", 1);
  printf("cyclone subscriber ready on domain %d, type %s\n", (int)domain,
         grindid_msg_dds__ContactBatch__desc.m_typename);
  fflush(stdout);

  void* buffers[MAX_BATCH] = {NULL};
  dds_sample_info_t infos[MAX_BATCH];
  unsigned long long received = 0;
  unsigned long long batches = 0;
  long long total = -1; /* samples_published of the FINISHED status, once seen */
  int in_order = 1;
  char source_id[128] = "";
  while ((total < 0 || (long long)received < total) && dds_time() < deadline) {
    dds_return_t n = dds_take(samples_reader, buffers, infos, MAX_BATCH, MAX_BATCH);
    if (n < 0) {
      fprintf(stderr, "dds_take samples: %s\n", dds_strretcode(-n));
      return 1;
    }
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const grindid_msg_dds__ContactBatch_* b = buffers[i];
      if (b->first_seq != received) in_order = 0;
      if (received == 0) snprintf(source_id, sizeof source_id, "%s", b->source_id);
      received += b->points._length;
      ++batches;
    }
    if (n > 0) dds_return_loan(samples_reader, buffers, n);
    const int idle = n == 0;

    n = dds_take(status_reader, buffers, infos, MAX_BATCH, MAX_BATCH);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const grindid_msg_dds__SourceStatusV3_* s = buffers[i];
      if (s->state == grindid_msg_dds__SOURCE_FINISHED) {
        total = (long long)s->samples_published;
        printf("FINISHED from '%s' (%s): %llu samples\n", s->source_id, s->source_kind,
               (unsigned long long)s->samples_published);
      }
    }
    if (n > 0) dds_return_loan(status_reader, buffers, n);
    if (idle) dds_sleepfor(DDS_MSECS(5));
  }
  printf("received %llu of %lld samples in %llu batches from '%s'%s\n", received, total, batches,
         source_id, in_order ? "" : " (out of order)");
  dds_delete(participant);
  return total > 0 && (long long)received == total && in_order ? 0 : 1;
}
