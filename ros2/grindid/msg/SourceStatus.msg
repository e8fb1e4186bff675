# About 1 Hz from every acquisition source, and once more when it finishes.
# Topic /grindid/source_status.
# state: the IDL enum SourceState_ (4 bytes on the wire, hence uint32), values in IDL order.
uint32 SOURCE_RUNNING=0
uint32 SOURCE_FINISHED=1
string source_id
string source_kind          # sim, replay
uint32 state                # SOURCE_RUNNING or SOURCE_FINISHED
uint64 samples_published    # when FINISHED: the total; last seq is total - 1
float64 rate_hz             # publication rate over the last second
bool in_contact
float64 power_setpoint_w
