# The contact model a force controller reads, at the sample rate. Topic /grindid/contact_model.
string<=64 source_id        # the sample it refers to: (source_id, epoch, seq)
string<=64 estimator_id     # the estimator it comes from
uint64 epoch
uint64 seq
float64 stamp_s
float64 stiffness           # h, N/m^n
float64 damping             # b, N*s/m^(n+1)
float64 exponent            # n
float64 stiffness_sd
float64 damping_sd
float64 exponent_sd         # 0 when n is fixed
bool valid                  # false out of contact, while settling, or when too uncertain
string<=64 reason           # why not valid: out_of_contact, settling, uncertain ("" if valid)
