# One piece of process advice from grindid-advisor. Topic /grindid/advisories.
string<=64 source_id        # the stream it is about: (source_id, epoch)
string<=64 estimator_id     # the estimator it is about; "" when about the source
string<=64 code             # power_above_limit, stiffness_drift, damping_drift, ...
uint64 epoch
float64 stamp_s             # the sample time it refers to
string<=16 severity         # info, warning, alarm
string<=256 message
float64 value               # what was seen
float64 reference           # what it was compared with
float64 limit               # the threshold of |value - reference| it crossed
