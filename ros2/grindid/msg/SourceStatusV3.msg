# About 1 Hz from every acquisition source, and once more when it finishes.
# Topic /grindid/source_status.
# state: the IDL enum SourceState_ (4 bytes on the wire, hence uint32), values in IDL order.
uint32 SOURCE_RUNNING=0
uint32 SOURCE_FINISHED=1
string<=64 source_id
string<=64 source_kind      # sim, replay, netft, stream, live (several inputs)
uint64 epoch                # the stream this status is about
uint32 state                # SOURCE_RUNNING or SOURCE_FINISHED
uint64 samples_published    # when FINISHED: the total; last seq is total - 1
float64 rate_hz             # publication rate over the last second
bool in_contact
float64 power_setpoint_w
# Bad input, counted since the start (live sources); nothing counted here was published as data.
uint64 received             # datagrams / lines / records read from every input
uint64 lost                 # sequence gaps: records the sensor sent that never came
uint64 duplicated           # a sequence number already received
uint64 reordered            # a skipped sequence number that arrived late
uint64 malformed            # wrong-size datagram, unparsable or non-finite row
uint64 sensor_errors        # record whose status word flags an error
uint64 time_backwards       # time not after the previous record's
uint64 stale                # samples whose secondary inputs were older than allowed
uint64 silences             # an input silent for longer than its timeout
uint64 disconnects          # a stream peer that went away
uint64 queue_overflows      # samples the sensor loop produced that the DDS writer could not
                            # take in time: dropped, not published
