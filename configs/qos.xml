<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS QoS profiles of grindid, one data_writer/data_reader pair per topic role.
  Loaded at start by every grindid executable (DomainParticipantFactory::load_XML_profiles_file).
  Profile names are constants in common/dds/include/grindid/dds/qos_profiles.hpp.

  Why these values:
  - Every topic is reliable: an estimate row must exist for every sample, and the logger stores
    every row. The estimate and truth writers block (max_blocking_time, retried) instead of
    dropping when a reader falls behind; the samples writer does not (see below).
  - KEEP_ALL writers free a sample only once every reader acknowledged it, and readers acknowledge
    in answer to heartbeats. With the 3 s default heartbeat a full history waits for the next
    heartbeat, throttling the stream to ~3.4 k samples/s; 10 ms keeps the stream flowing.
  - Resource limits are sized so the history is never the bottleneck at 512 Hz: several seconds
    of samples per writer and reader (a reader holds at least a writer's whole history, which a
    restarted reader receives at once). Topics are keyless (one instance), so max_samples_per_instance
    equals max_samples.
  - Every topic is TRANSIENT_LOCAL so a logger or monitor that starts late, or is restarted after
    a crash, still receives what was published while it was away (samples: the last 60 s,
    estimates: the last 65536, status: the latest); the logger's INSERT OR IGNORE stores what it
    already had only once. A late estimator answers the samples from the history too.
  - The samples writer keeps its last N samples, KEEP_LAST: no reader holds the source hostage.
    With KEEP_ALL (bounded by max_samples) a full history blocked the writer while any matched
    reader had not acknowledged its oldest sample, so a live reader that never acknowledges (a
    foreign tool with a small KEEP_ALL history it never takes) blocked it for good. KEEP_LAST
    overwrites the oldest
    sample whether or not every reader acknowledged it (Fast DDS 2.9
    DataWriterHistory::prepare_change: remove_min_change), so the writer never waits on a reader;
    a reader more than N samples behind loses the oldest ones and sees a seq gap, which the
    estimator and logger count. N is the outage a reader may have and still get everything:
    grindid-acquisition sets depth and max_samples in code, from service.history_s (default
    60 s) times the stream's rate (service.history_rate_hz, default the simulation's
    sample_rate_hz); 30720 is 60 s at 512 Hz for other programs using this profile. Between the
    sensor loop and this writer the acquisition has a bounded queue (service.queue_s, 30 s)
    drained by a writer thread, so the sensor loop never blocks on DDS. Sending the history to a
    restarted reader held the writer up for 2.5-16 s until the whole history was allocated up
    front (next point); since then the longest write in tests/faults/bar_run.sh is 0.03-0.15 s,
    and the queue absorbs whatever stall is left. Replay at speed 0, which
    has no real time to keep and must lose nothing, is paced explicitly instead: every N/2
    samples the writer waits for every reader's acknowledgements, at most
    service.ack_stall_timeout_s (10 s), after which a silent reader no longer holds it back.
  - The samples and estimates writers allocate their whole history up front (allocated_samples =
    max_samples; grindid-acquisition sets it along with the depth). Fast DDS 2.9 keeps, per matched
    reliable reader, a list of the samples that reader has not acknowledged yet
    (ReaderProxy::changes_for_reader_). Its capacity starts at allocated_samples and grows one
    entry at a time up to max_samples (ReaderProxy's constructor passes a growth step of 0, i.e. 1,
    to resource_limits_from_history; ResourceLimitedVector::ensure_capacity), unless the two are
    equal: then it is reserved once. A reader that joins a full history
    (StatefulWriter::matched_reader_add puts every sample of it on that list) reallocated and
    copied the list once per sample: quadratic, seconds for 12-30 k samples, in the thread that
    discovered the reader and under the writer's mutex. The participant's single event thread,
    which sends the heartbeats, the NACK responses and the participant's own announcements, waited
    on that mutex (send_periodic_heartbeat), so the source stopped announcing itself and its other
    readers dropped it on the 1.5 s lease: in bar_run.sh rls sometimes never heard from the source
    again. The estimators' estimates writers did the same whenever the logger came back. Measured
    with the bar's restarts: longest samples write 10.5 s before, 0.03-0.15 s after; in-process
    (tests/faults history_burst_test.cpp, 30720 samples) 16.8 s and a dropped third reader before,
    10-150 ms after. The same growth slowed replay at speed 0, where a reader is up to half a
    history behind: the five-level demo went from 1600-1900 samples/s, with 2560 samples not
    published at the deadline, to 2500-3000 samples/s with every sample stored (2-core machine
    shared with other builds). The memory is what a full history holds anyway (a TRANSIENT_LOCAL
    history is full after history_s, or 65536 estimates); the estimator's resident size is ~66 MB
    from the start instead of growing from ~29 MB. Each matched reader's list is reserved whole as
    well: 72 bytes a sample, 2.2 MB per reader of 30720 samples, 4.7 MB per reader of estimates (a
    7 kHz live source keeping 60 s: 30 MB per reader, which a reader catching up needed anyway,
    copied quadratically). Pacing the resend (an asynchronous writer with a flow controller),
    socket buffers or a separate participant do not help: the time goes before any sample is sent,
    and the writer's participant is the one that stalls. Readers' histories allocate on
    demand (allocated_samples 1024), and the samples and estimates readers hold at most 1024
    batches: Fast DDS 2.9 looks up every arriving change with a linear search of the reader's
    history (History::get_change_nts), so a reader with a long backlog made each arrival dearer
    and fell further behind the more it lagged (30-40 % of the logger's CPU; on the 1 M-sample
    demo estimates were lost when the estimators gave up waiting for its acknowledgements). A
    reader 1024 batches behind rejects what comes next (counted; logged at debug level) without
    acknowledging it, so the writer keeps it and resends it later: the backlog stays in the
    writer's history, and a speed 0 source is paced by its slowest reader's acknowledgements.
    Measured on the 1 M-sample demo (five levels of 400 s): every sample and estimate stored,
    where before 2 of 5 runs lost 2-35 % of an estimator's estimates.
  - Samples and estimates travel in batches (ContactBatch_ up to 256 samples, EstimateBatch_),
    and every history above counts batches. Their types are bounded, and Fast DDS 2.9 turns
    PREALLOCATED_WITH_REALLOC of a bounded type into PREALLOCATED at the largest size
    (DataWriterImpl::get_payload_pool): 30720 batches of up to 16.5 KB would be 500 MB reserved
    at start. Their four profiles are DYNAMIC_REUSABLE instead: a payload is allocated at the size
    its batch needs and reused. What a history holds is then bounded by how full its batches are:
    - samples in real time (paced, live): a batch holds what queued while the previous write went
      out, at most 16 (grindid-acquisition batch_plan.hpp), usually 1: 30720 batches still hold
      at least 60 s, in a few MB (32 MB if every batch were full);
    - samples at speed 0: batches of 256 and a depth of history_samples / 256 batches (set in
      code), so the same samples fit in the same memory; the acknowledgement window counts
      batches, so no unacknowledged batch is overwritten however full the batches are;
    - estimates: an estimator answers at most service.estimate_batch samples per batch (16 by
      default, 256 in the demo; skipped runs aside) and sets its history to
      service.estimates_history (491520) estimates' worth of full batches in code (30720 of 16,
      1920 of 256), so it stays within about 50 MB however fast the samples come, and flat once
      full.
  - The other histories are small: PREALLOCATED_WITH_REALLOC (PREALLOCATED for these bounded
    types) at their largest size costs little.
  - Data sharing is OFF in every profile. The types are bounded (string<64> ids), so Fast DDS
    would otherwise deliver between processes of one host through its data-sharing segments in
    /dev/shm, whose interprocess mutexes a SIGKILLed process can leave locked: the next process
    then aborted ("Interprocess mutex timeout when locking"). Shared memory transport is off by
    default for the same kind of reason (see the participant profile).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- Shared memory between processes of one host, UDP for everything else (other hosts,
         other vendors). A SHM segment holds at most port_queue_capacity buffers (default 512,
         in 512 KB): a writer bursting at speed 0 runs out of them, Fast DDS then invalidates
         unread buffers ("Buffer is being invalidated, segment_size may be insufficient") and the
         reliable protocol has to resend. 4096 buffers in 8 MB hold a burst of several thousand
         samples (a few hundred bytes each). -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>grindid_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>grindid_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="grindid_participant">
      <rtps>
        <name>grindid</name>
        <userTransports>
          <transport_id>grindid_shm</transport_id>
          <transport_id>grindid_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <!-- Lease: the others drop a participant they have not heard from for this long, with
             its readers and writers. With the 20 s default a SIGKILLed reader kept the source's
             KEEP_ALL history filling for 20 s (the source then blocked); 1.5 s drops a dead
             peer within the 2 s the design allows.
             Announcement: how often a participant says it is alive. Six per lease, so five in a
             row (1.25 s of a starved or overloaded host) may be late or lost before a live peer
             is dropped. It also bounds how late a participant that missed the first replies of
             the others joins (the 3 s default let a late estimator join 2-3 s late).
             Sources that die are noticed sooner (<= 1 s) by their readers' own watchdog on the
             data (common/dds source_watchdog.hpp), not by this lease. -->
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>1</sec>
              <nanosec>500000000</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- rt/grindid/contact_samples: reliable, KEEP_LAST of the last 60 s, TRANSIENT_LOCAL, 10 ms
         heartbeat (depth, max_samples and allocated_samples, all equal: see above, set in code by
         grindid-acquisition).
         max_blocking_time bounds a write held up by the writer's lock (a KEEP_LAST write never
         waits for room). -->
    <data_writer profile_name="grindid_samples_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>30720</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>30720</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>30720</max_samples_per_instance>
          <allocated_samples>30720</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>10000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="grindid_samples_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>1024</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- rt/grindid/estimates: reliable, KEEP_ALL, TRANSIENT_LOCAL, one EstimateBatch_ per batch of
         samples per estimator (at most service.estimate_batch estimates: see above); 30720
         batches are 60 s at 512 Hz in real time. grindid-estimator sets the limits in code;
         these are for other programs. The writer's history is allocated whole (see above). -->
    <data_writer profile_name="grindid_estimates_writer">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>30720</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>30720</max_samples_per_instance>
          <allocated_samples>30720</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>10000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="grindid_estimates_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>1024</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- rt/grindid/estimator_status: reliable, KEEP_LAST 1, TRANSIENT_LOCAL, ~1 Hz + a final
         one. A 100 ms heartbeat, as the source status's: a lost status is repaired at the next
         heartbeat, with the 3 s default 3 s later, and an estimator's wait for its final
         status's acknowledgement before it exits could last as long. -->
    <data_writer profile_name="grindid_estimator_status_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- Several estimators share one (keyless) instance, so the reader keeps more than 1: with
         depth 1 two estimators' status at the same moment would overwrite each other. -->
    <data_reader profile_name="grindid_estimator_status_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>64</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- rt/grindid/source_status: reliable, KEEP_LAST 1, TRANSIENT_LOCAL, ~1 Hz + final FINISHED.
         A 100 ms heartbeat, as the truth's: a status lost on its way (UDP under load, the reader
         busy with a burst of samples) is repaired only after the next heartbeat; with the 3 s
         default a lost FINISHED reached the advisor 2.5 s after the logger had it (its silence
         rule advised the finished source as silent meanwhile), and the acquisition waited as
         long for that acknowledgement. -->
    <data_writer profile_name="grindid_source_status_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="grindid_source_status_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>64</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- rt/grindid/sim_truth: reliable, KEEP_ALL, TRANSIENT_LOCAL (one per contact segment) -->
    <data_writer profile_name="grindid_sim_truth_writer">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="grindid_sim_truth_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- rt/grindid/contact_model (grindid-advisor -> force controllers), at the sample rate.
         Made for control: a controller wants the latest model, never an old one, and never to
         slow the feed down. So KEEP_LAST 1 on both sides (a newer model replaces one not yet
         read), VOLATILE (a model from before the controller started is stale), and a deadline:
         the advisor promises one at least every 50 ms (at 512 Hz they are 2 ms apart: 50 ms
         without one means the estimator or the advisor stalled), and a controller's reader asks
         for one every 100 ms, so it hears on_requested_deadline_missed and falls back to its
         nominal model when the feed stops. The writer is reliable, so a controller may choose:
         grindid_contact_model_reader is best effort (the latest model, no repairs: what a
         control loop wants), grindid_contact_model_reliable_reader gets every model in order
         (a recorder). Out of contact the feed goes on with valid false. -->
    <data_writer profile_name="grindid_contact_model_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <deadline>
          <period>
            <sec>0</sec>
            <nanosec>50000000</nanosec>
          </period>
        </deadline>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>10000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="grindid_contact_model_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <deadline>
          <period>
            <sec>0</sec>
            <nanosec>100000000</nanosec>
          </period>
        </deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="grindid_contact_model_reliable_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4096</depth>
        </historyQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <deadline>
          <period>
            <sec>0</sec>
            <nanosec>100000000</nanosec>
          </period>
        </deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- rt/grindid/advisories (grindid-advisor -> logger, monitor, people): rare (one per
         episode), every one matters, and a monitor started later should see the recent ones:
         reliable, TRANSIENT_LOCAL, the last 256 kept. A 100 ms heartbeat, as the truth's: an
         advisory lost on its way (a logger seconds behind at speed 0 lets its shared-memory
         port overflow) is repaired only after the next heartbeat, and with the 3 s default the
         advisor was stopped, its writer and history gone, before the logger had any. -->
    <data_writer profile_name="grindid_advisories_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>256</depth>
        </historyQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="grindid_advisories_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>256</depth>
        </historyQos>
      </topic>
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
