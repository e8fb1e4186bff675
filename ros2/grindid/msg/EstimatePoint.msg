# One estimate inside an EstimateBatch (the fields of EstimateV2 after its ids).
# Wire type grindid::msg::dds_::EstimatePoint_ (idl/grindid.idl).
uint64 seq                  # the sample it answers, in the batch's stream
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
uint32 flags                # EstimateFlag bits
uint32 update_ns            # wall time the update took
