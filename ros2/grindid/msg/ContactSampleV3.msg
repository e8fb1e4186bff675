# One synchronised sensor reading from an acquisition source. SI units.
# Wire type grindid::msg::dds_::ContactSampleV3_ (idl/grindid.idl), topic /grindid/contact_samples.
string<=64 source_id        # with epoch names the stream; (source_id, epoch, seq) is unique
uint64 epoch                # the source's start (stream_epoch.hpp), < 2^63
uint64 seq                  # 0, 1, 2, ... per stream
float64 stamp_s             # sample time since the source started, s
float64 penetration_m       # x, > 0 in contact
float64 velocity_mps        # x-dot
float64 force_n             # normal contact force
float64 power_setpoint_w    # grinding power set point
bool in_contact             # the source's own contact detection
float64 utc_s               # absolute time, UTC seconds since 1970 (sensor clock, else arrival); NaN unknown
