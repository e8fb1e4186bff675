# What one estimator concluded from one sample. Topic /grindid/estimates.
string<=64 estimator_id
string<=64 algorithm        # ukf, ukf-n, rls, rls-log
string<=64 source_id        # the sample this answers: (source_id, epoch, seq)
uint64 epoch
uint64 seq
float64 stamp_s
float64 stiffness           # h, N/m^n
float64 damping             # b, N*s/m^(n+1)
float64 exponent            # n
float64 stiffness_sd
float64 damping_sd
float64 exponent_sd         # 0 when n is fixed
float64 predicted_force_n
float64 innovation_n
float64 nis
uint32 flags                # grindid::estimation::EstimateFlag bits
uint32 update_ns            # wall time the update took
