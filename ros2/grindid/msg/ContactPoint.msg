# One reading inside a ContactBatch (the fields of ContactSampleV3 after its ids). SI units.
# Wire type grindid::msg::dds_::ContactPoint_ (idl/grindid.idl).
float64 stamp_s             # sample time since the source started, s
float64 penetration_m       # x, > 0 in contact
float64 velocity_mps        # x-dot
float64 force_n             # normal contact force
float64 power_setpoint_w    # grinding power set point
bool in_contact             # the source's own contact detection
float64 utc_s               # absolute time, UTC seconds since 1970 (sensor clock, else arrival); NaN unknown
