# Ground truth of a simulated contact segment, published when the segment starts.
# Topic /grindid/sim_truth.
string<=64 source_id
uint64 epoch
uint64 seq_begin            # first sample of the segment
float64 stamp_s
float64 power_setpoint_w
float64 stiffness
float64 damping
float64 exponent
